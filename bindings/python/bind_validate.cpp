// Findings, validation, statistics (the numbers `hexdual info --json` gives) and isomorphism.
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.h"
#include "convert.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/validate/validate.h"
#include "python_mesh.h"

namespace hexdual::python {

namespace {

py::dict statistics_dict(const MeshStatistics& s) {
  py::dict d;
  d["vertices"] = s.num_vertices;
  d["edges"] = s.num_edges;
  d["quads"] = s.num_quads;
  d["hexes"] = s.num_hexes;
  d["boundary_quads"] = s.num_boundary_quads;
  d["interior_vertices"] = s.num_interior_vertices;
  d["components"] = s.num_components;
  d["euler_characteristic"] = s.euler_characteristic;
  d["parity"] = s.hex_parity;
  py::list boundary;
  for (const BoundaryComponentStatistics& b : s.boundary_components) {
    py::dict c;
    c["vertices"] = b.num_vertices;
    c["edges"] = b.num_edges;
    c["quads"] = b.num_quads;
    c["euler_characteristic"] = b.euler_characteristic;
    boundary.append(c);
  }
  d["boundary_components"] = boundary;
  py::dict quality;
  quality["min"] = s.quality.min_scaled_jacobian;
  quality["mean"] = s.quality.mean_scaled_jacobian;
  quality["inverted"] = s.quality.num_inverted;
  quality["degenerate"] = s.quality.num_degenerate;
  d["scaled_jacobian"] = quality;
  return d;
}

py::object map_dict(const std::optional<IsomorphismMap>& map) {
  if (!map) return py::none();
  return id_maps(*map);
}

std::optional<IsomorphismMap> find_map(const PythonMesh& a, const PythonMesh& b, bool fix_boundary, double tolerance,
                                       bool preserve_orientation) {
  if (!std::isfinite(tolerance) || tolerance < 0) throw py::value_error("isomorphism: tolerance must be finite and >= 0");
  IsomorphismOptions options;
  options.preserve_orientation = preserve_orientation;
  if (fix_boundary) return find_isomorphism_fixing_boundary(a.mesh(), b.mesh(), tolerance, options);
  return find_isomorphism(a.mesh().topology(), b.mesh().topology(), options);
}

}  // namespace

void bind_validate(py::module_& m, MeshClass& mesh) {
  py::class_<Finding>(m, "Finding", "One thing wrong with (or worth knowing about) a mesh, with the entities involved.")
      .def_property_readonly("severity", [](const Finding& f) { return std::string(to_string(f.severity)); },
                             "\"info\", \"warning\" or \"error\".")
      .def_property_readonly("code", [](const Finding& f) { return text(f.code); },
                             "A stable kebab-case identifier, e.g. \"inverted-hex\".")
      .def_property_readonly("message", [](const Finding& f) { return text(f.message); })
      .def_property_readonly("vertices", [](const Finding& f) { return id_list(f.vertices); })
      .def_property_readonly("edges", [](const Finding& f) { return id_list(f.edges); })
      .def_property_readonly("quads", [](const Finding& f) { return id_list(f.quads); })
      .def_property_readonly("hexes", [](const Finding& f) { return id_list(f.hexes); })
      .def_readonly("file_elements", &Finding::file_elements, "The input file's numbers of the elements involved.")
      .def("__repr__", [](const Finding& f) { return text("<hexdual.Finding " + std::string(to_string(f.severity)) + " " + f.code + ": " + f.message + ">"); });

  py::class_<ValidationReport>(m, "ValidationReport")
      .def_readonly("valid", &ValidationReport::valid,
                    "No error: a conformal, manifold cell complex with every corner Jacobian positive.")
      .def_readonly("findings", &ValidationReport::findings, "At most max_findings_per_code per code.")
      .def_property_readonly("counts", [](const ValidationReport& r) {
        py::dict d;
        for (const CodeCount& c : r.counts) d[text(c.code)] = c.count;
        return d;
      }, "The exact number of findings of each code found.")
      .def_property_readonly("statistics", [](const ValidationReport& r) { return statistics_dict(r.statistics); })
      .def("count", &ValidationReport::count, py::arg("code"))
      .def("__bool__", [](const ValidationReport& r) { return r.valid; })
      .def("__repr__", [](const ValidationReport& r) {
        return std::string("<hexdual.ValidationReport ") + (r.valid ? "valid" : "invalid") + ", " +
               std::to_string(r.findings.size()) + " findings>";
      });

  mesh.def(
      "validate",
      [](const PythonMesh& self, bool check_geometry, std::size_t max_findings_per_code) {
        ValidateOptions options;
        options.check_geometry = check_geometry;
        options.max_findings_per_code = max_findings_per_code;
        return validate(self.mesh(), options, self.source_findings());
      },
      py::arg("check_geometry") = true, py::arg("max_findings_per_code") = 1000,
      "Everything that keeps the mesh from being a valid, conformal, positively oriented cell complex, as "
      "findings (the reader's included, until the first edit), with its statistics.");
  mesh.def("statistics", [](const PythonMesh& self) {
        const ValidationReport report = validate(self.mesh(), {}, self.source_findings());
        py::dict d = statistics_dict(report.statistics);
        d["valid"] = report.valid;
        return d;
      },
      "Counts and invariants: vertices, edges, quads, hexes, boundary_quads, interior_vertices, components, "
      "euler_characteristic, parity, boundary_components, scaled_jacobian {min, mean, inverted, degenerate}, valid.");
  m.def("isomorphism", [](const PythonMesh& a, const PythonMesh& b, bool fix_boundary, double tolerance, bool preserve_orientation) {
        return map_dict(find_map(a, b, fix_boundary, tolerance, preserve_orientation));
      }, py::arg("a"), py::arg("b"), py::arg("fix_boundary") = false, py::arg("tolerance") = 1e-9,
      py::arg("preserve_orientation") = false,
      "An isomorphism from a's topology onto b's as arrays a id -> b id (-1 for dead ids of a), or None. With "
      "fix_boundary, each boundary vertex of a must go to b's boundary vertex at the same position (within "
      "tolerance).");
  m.def("isomorphic", [](const PythonMesh& a, const PythonMesh& b, bool fix_boundary, double tolerance, bool preserve_orientation) {
        return find_map(a, b, fix_boundary, tolerance, preserve_orientation).has_value();
      }, py::arg("a"), py::arg("b"), py::arg("fix_boundary") = false, py::arg("tolerance") = 1e-9,
      py::arg("preserve_orientation") = false, "Whether isomorphism(a, b, ...) finds a map.");
}

}  // namespace hexdual::python
