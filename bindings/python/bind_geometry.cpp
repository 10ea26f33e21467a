// Hex quality (Verdict's measures) and smoothing: untangling, then raising the worst scaled Jacobian.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "bindings.h"
#include "convert.h"
#include "hexdual/geometry/quality_summary.h"
#include "hexdual/geometry/region.h"
#include "hexdual/geometry/smooth.h"

namespace hexdual::python {

namespace {

HexMeasure measure_named(const std::string& name) {
  if (const std::optional<HexMeasure> measure = measure_from_name(name)) return *measure;
  std::string names;
  for (HexMeasure m : all_hex_measures) {
    if (!names.empty()) names += ", ";
    names += measure_name(m);
  }
  throw py::value_error("unknown quality measure \"" + name + "\"; the measures are " + names);
}

py::array_t<double> quality(const PythonMesh& self, const std::string& name) {
  const std::vector<QualityValue> values = measure_values(self.mesh(), measure_named(name));
  py::array_t<double> array(static_cast<py::ssize_t>(values.size()));
  double* out = array.mutable_data();
  for (const QualityValue& v : values) *out++ = v.degenerate ? std::numeric_limits<double>::quiet_NaN() : v.value;
  return array;
}

py::dict region_dict(const RegionQuality& q) {
  py::dict d;
  d["hexes"] = q.num_hexes;
  d["invalid_hexes"] = q.num_invalid;
  d["min_scaled_jacobian"] = q.min_scaled_jacobian;
  d["max_edge_ratio"] = q.max_edge_ratio;
  return d;
}

py::dict result_dict(const SmoothResult& r) {
  py::dict d;
  d["outcome"] = to_string(r.outcome);
  d["before"] = region_dict(r.before);
  d["after"] = region_dict(r.after);
  d["attempted"] = region_dict(r.attempted);
  d["untangled"] = r.untangle.untangled;
  d["step_two_stretch"] = to_string(r.stretch);
  d["passes"] = r.passes;
  d["movable_vertices"] = r.num_movable;
  d["stuck_hexes"] = r.num_stuck_hexes;
  d["evaluations"] = r.evaluations;
  d["projected_vertices"] = r.num_projected;
  d["max_left_off_surface"] = r.max_left_off_surface;
  return d;
}

// The seeds of the region to smooth: every hex (None), a change's touched hexes, or hex ids.
std::optional<std::vector<HexHandle>> seeds_of(const HexMesh& mesh, const py::object& around) {
  if (around.is_none()) return std::nullopt;
  if (py::isinstance<TopologyChange>(around)) return touched_hexes(mesh.topology(), around.cast<const TopologyChange&>());
  std::vector<HexHandle> seeds;
  for (const py::handle id : around) seeds.push_back(live<HexHandle>(mesh, id.cast<std::int64_t>()));
  return seeds;
}

py::dict smooth(PythonMesh& self, const py::object& around, int rings, bool slide_boundary, int max_passes,
                double target, double max_stretch, const std::function<void(double)>& progress) {
  if (rings < 0) throw py::value_error("smooth: rings must be >= 0, not " + std::to_string(rings));
  RegionOptions region_options;
  region_options.rings = rings;
  region_options.slide_boundary = slide_boundary;
  const std::optional<std::vector<HexHandle>> seeds = seeds_of(self.mesh(), around);
  const SmoothingRegion region = seeds ? make_region(self.mesh(), *seeds, region_options)
                                       : whole_mesh_region(self.mesh(), region_options);
  SmoothOptions options;
  options.max_passes = max_passes;
  options.target = target;
  options.max_stretch = max_stretch;
  options.progress = interruptible(progress);
  const SmoothResult result = self.edit("smooth", [&](HexMesh& mesh) { return smooth_region(mesh, region, options); });
  return result_dict(result);
}

}  // namespace

void bind_geometry(py::module_& m, MeshClass& mesh) {
  std::vector<std::string> names;
  for (HexMeasure measure : all_hex_measures) names.emplace_back(measure_name(measure));
  m.attr("quality_measures") = names;
  mesh.def("quality", &quality, py::arg("measure") = "scaled_jacobian",
           "One of quality_measures for each live hex, in the order of hex_ids() (Verdict's definitions); NaN "
           "where the measure is undefined (a degenerate hex).");
  mesh.def("smooth", &smooth, py::arg("around") = py::none(), py::arg("rings") = 2, py::arg("slide_boundary") = false,
           py::arg("max_passes") = 1, py::arg("target") = 0.3, py::arg("max_stretch") = 3.0,
           py::arg("progress") = nullptr,
           R"doc(Untangles, then raises the worst scaled Jacobian of a region, as `hexdual smooth` does; one step
of the history. around: None (every hex; the boundary stays put), a Change (what an operation made, grown
by `rings` vertex rings) or hex ids. slide_boundary lets boundary vertices move on the boundary surface.
Returns the result as a dict (outcome, before, after, untangled, step_two_stretch, passes...).)doc");
}

}  // namespace hexdual::python
