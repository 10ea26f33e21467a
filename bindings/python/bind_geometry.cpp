// Hex quality (Verdict's measures) and smoothing: untangling, then raising the worst scaled Jacobian.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "bindings.h"
#include "convert.h"
#include "hexdual/flip/apply_flip.h"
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
  d["max_off_surface"] = r.max_off_surface;
  d["max_left_off_surface"] = r.max_left_off_surface;
  return d;
}

// Adds the seeds one item of `around` names: what a Change or FlipResult touched, or the hexes a hex id or
// selector names.
void add_seeds(const PythonMesh& mesh, const py::handle& item, std::vector<HexHandle>& seeds) {
  const auto add_touched = [&](const TopologyChange& change) {
    for (HexHandle h : touched_hexes(mesh.mesh().topology(), change)) seeds.push_back(h);
  };
  if (py::isinstance<TopologyChange>(item) || py::isinstance<FlipResult>(item)) check_made_by(mesh, item, "smooth");
  if (py::isinstance<TopologyChange>(item)) return add_touched(item.cast<const TopologyChange&>());
  if (py::isinstance<FlipResult>(item)) return add_touched(item.cast<const FlipResult&>().change);
  if (!py::isinstance<py::str>(item) && PyIndex_Check(item.ptr()) == 0)
    throw py::type_error("smooth: `around` takes a Change, a FlipResult, hex ids or selectors (\"hex@x,y,z\"), or a "
                         "list of these");
  for (HexHandle h : hexes_named(mesh, item, "smooth")) seeds.push_back(h);
}

// The seeds of the region to smooth: none for every hex (None), else what `around` names (one item or a
// sequence of them: the Changes a script returns, hex ids, selectors...).
std::optional<std::vector<HexHandle>> seeds_of(const PythonMesh& mesh, const py::object& around) {
  if (around.is_none()) return std::nullopt;
  std::vector<HexHandle> seeds;
  if (is_bytes_like(around))  // iterated, bytes would give numbers: hex ids nobody meant
    throw py::type_error("smooth: `around` takes a Change, a FlipResult, hex ids or selectors, not bytes");
  if (py::isinstance<py::str>(around) || !py::isinstance<py::iterable>(around)) {
    add_seeds(mesh, around, seeds);
  } else {
    for (const py::handle item : around) add_seeds(mesh, item, seeds);
  }
  return seeds;
}

// Thrown out of an edit that changed nothing, so that it is rolled back and not recorded as a step.
struct NothingChanged {
  SmoothResult result;
};

py::dict smooth(PythonMesh& self, const py::object& around, int rings, bool slide_boundary, int max_passes,
                double target, double max_stretch, double shape_weight, const std::function<void(double)>& progress) {
  // The CLI's bounds (cli/smooth_support.cpp).
  if (rings < 0) throw py::value_error("smooth: rings must be >= 0, not " + std::to_string(rings));
  if (max_passes < 1 || max_passes > 1000)
    throw py::value_error("smooth: max_passes must be in 1..1000, not " + std::to_string(max_passes));
  if (!std::isfinite(shape_weight) || shape_weight <= 0)
    throw py::value_error("smooth: shape_weight must be finite and > 0");
  if (!std::isfinite(target)) throw py::value_error("smooth: target must be finite");
  RegionOptions region_options;
  region_options.rings = rings;
  region_options.slide_boundary = slide_boundary;
  const std::optional<std::vector<HexHandle>> seeds = seeds_of(self, around);
  const SmoothingRegion region = seeds ? make_region(self.mesh(), *seeds, region_options)
                                       : whole_mesh_region(self.mesh(), region_options);
  SmoothOptions options;
  options.max_passes = max_passes;
  options.target = target;
  options.max_stretch = max_stretch;
  options.shape_weight = shape_weight;
  options.progress = interruptible(progress);
  try {
    const SmoothResult result = self.edit("smooth", [&](HexMesh& mesh) {
      SmoothResult smoothed = smooth_region(mesh, region, options);
      if (smoothed.outcome != SmoothOutcome::smoothed) throw NothingChanged{std::move(smoothed)};
      return smoothed;
    });
    return result_dict(result);
  } catch (const NothingChanged& unchanged) {
    return result_dict(unchanged.result);
  }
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
           py::arg("shape_weight") = 3.0, py::arg("progress") = nullptr,
           R"doc(Untangles, then raises the worst scaled Jacobian of a region, as `hexdual smooth` does (the
options are its --rings, --slide-boundary, --passes, --max-stretch, --shape-weight; target is the minimum
scaled Jacobian after which no further pass runs). around: None
(every hex; the boundary stays put), or what an edit returned (a Change, a FlipResult, the list of Changes of
a script), hex ids or selectors ("hex@x,y,z", "hex#1017"), grown by `rings` vertex rings. One step of the history when the geometry changed (the
outcome "smoothed"); none when it was left as it was ("unchanged", "kept_input"). Returns the result as a
dict (outcome, before, after, untangled, step_two_stretch, passes...).)doc");
}

}  // namespace hexdual::python
