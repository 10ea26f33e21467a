// The three dual operations and their inverses (Atomic Pillow, Face Shrink, Open-Collapse in its two-quad
// and patch forms) and the pillow of a set of hexes, by id or by a selector that survives renumbering,
// singly or as a script; each all or nothing and one step of the mesh's history.
#include <pybind11/stl.h>

#include <charconv>

#include <cmath>
#include <map>
#include <optional>

#include "bindings.h"
#include "convert.h"
#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/ops/operation_warnings.h"

namespace hexdual::python {

namespace {

// A feature angle is read only with curved=True (as the CLI's --feature-angle needs --curved), and must be
// a number: NaN or infinity is a ValueError here, an angle outside (0, 180) the operation's
// feature-angle-in-range.
// The shortest text that reads back as x, as scripts write numbers ("45", "22.5").
std::string shortest(double x) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof text, x);
  return error == std::errc() ? std::string(text, end) : std::to_string(x);
}

void check_feature_angle_argument(const char* where, bool curved, const std::optional<double>& feature_angle) {
  if (!feature_angle) return;
  if (!curved) throw py::value_error(std::string(where) + ": feature_angle needs curved=True");
  if (!std::isfinite(*feature_angle)) throw py::value_error(std::string(where) + ": feature_angle must be a finite number");
}

// The operations of a script, run as one step: each one's change, and the labels the whole run lost.
struct ScriptResult {
  std::vector<TopologyChange> changes;
  std::vector<int> lost_quad_labels;
};

// The hex numbers of a script step: each chain of replacements within it as one pair, first to last.
std::vector<std::pair<HexHandle, HexHandle>> replaced_hexes_of(const ScriptResult& result) {
  std::map<std::uint32_t, HexHandle> origin;  // a successor made in this step -> the hex before the step
  for (const TopologyChange& change : result.changes)
    for (const auto& [old, now] : change.replaced_hexes) {
      const auto earlier = origin.find(old.index());
      const HexHandle first = earlier == origin.end() ? old : earlier->second;
      if (earlier != origin.end()) origin.erase(earlier);
      origin[now.index()] = first;
    }
  std::vector<std::pair<HexHandle, HexHandle>> pairs;
  for (const auto& [now, first] : origin) pairs.emplace_back(first, HexHandle(now));
  return pairs;
}

// A selector as text: an id as "quad:12", a string as given ("quad@0.5,0.5,1", "hex#1017").
std::string selector_text(const py::handle& entity, const char* kind) {
  if (py::isinstance<py::str>(entity)) return entity.cast<std::string>();
  return std::string(kind) + ":" + std::to_string(entity_id(entity, kind));
}

// The call with the file's numbers ("hex#1017") turned into ids.
OperationCall with_file_numbers_resolved(const PythonMesh& self, OperationCall call) {
  for (EntitySelector& argument : call.arguments)
    argument = resolve_file_number(self.mesh(), argument, self.vertex_numbers(), self.hex_numbers());
  return call;
}

OperationCall resolved_call(const PythonMesh& self, const OperationCall& call) {
  return resolve_operation(self.mesh(), with_file_numbers_resolved(self, call));
}

// The CLI's warnings before an operation (a far point, a face shrink no geometry can make valid), as Python
// warnings; one raised as an error stops the call before it changes anything.
void warn_before(const PythonMesh& self, const OperationCall& call, const std::string& prefix = "") {
  for (const std::string& warning : operation_warnings(self.mesh(), with_file_numbers_resolved(self, call)))
    warn(prefix + warning);
}

py::object run(PythonMesh& self, const std::string& text) {
  const OperationCall parsed = parse_operation(text);
  warn_before(self, parsed);
  const OperationCall call = resolved_call(self, parsed);
  TopologyChange change = self.edit(call.text, [&](HexMesh& mesh) { return apply_operation(mesh, call); });
  warn_lost_labels(self, change.lost_quad_labels, call.text);
  return made_by(self, py::cast(std::move(change)));
}

// "NAME ARG ARG ...", each argument an id of `kind` or a selector.
py::object run_named(PythonMesh& self, const std::string& name, const char* kind, const std::vector<py::object>& entities) {
  std::string text = name;
  for (const py::object& entity : entities) text += " " + selector_text(entity, kind);
  return run(self, text);
}

// An operation of a script refused at one line: the library's OperationError, with the line and the call.
OperationError at_line(const OperationError& error, std::size_t line, const std::string& call) {
  std::string message = error.what();
  message.erase(0, error.operation().size() + 2 + error.precondition().size() + 2);  // "OPERATION: PRECONDITION: "
  return OperationError(error.operation(), error.precondition(),
                        message + " (line " + std::to_string(line) + ": " + call + ")");
}

// The lines of a script, each an operation that carries its quad labels at its end (the run is in steps).
// The labels a line loses are the script's, warned of once at its end: each Change lists none.
ScriptResult run_lines(const PythonMesh& self, HexMesh& mesh, const std::vector<OperationCall>& calls) {
  ScriptResult run_result;
  for (const OperationCall& call : calls) {
    try {
      warn_before(self, call, "line " + std::to_string(call.line) + ": ");
      run_result.changes.push_back(apply_operation(mesh, with_file_numbers_resolved(self, call)));
      std::vector<int>& lost = run_result.changes.back().lost_quad_labels;
      run_result.lost_quad_labels.insert(run_result.lost_quad_labels.end(), lost.begin(), lost.end());
      lost.clear();
    } catch (const OperationError& error) {
      throw at_line(error, call.line, call.text);
    }
  }
  return run_result;
}

// The one operation of `line` (comments dropped); ValueError, naming `where`, for none or several.
std::string one_operation(const std::string& line, const char* where) {
  const std::vector<OperationCall> calls = parse_script(line);
  if (calls.size() != 1 || line.find('\n') != std::string::npos)
    throw py::value_error(std::string(where) + " takes one operation, e.g. \"fs quad@0.5,0.5,1\"; apply_script takes several");
  return calls.front().text;
}

py::list run_script(PythonMesh& self, const std::string& script) {
  const std::vector<OperationCall> calls = parse_script(script);
  if (calls.empty()) throw py::value_error("apply_script: the script holds no operation");
  // In steps, so that the script gives what its lines give one by one.
  ScriptResult result = self.edit("script of " + std::to_string(calls.size()) + " operations", [&](HexMesh& mesh) {
    return all_or_nothing_in_steps(mesh, [&] { return run_lines(self, mesh, calls); });
  });
  warn_lost_labels(self, result.lost_quad_labels, "script");
  py::list changes;
  for (TopologyChange& change : result.changes) changes.append(made_by(self, py::cast(std::move(change))));
  return changes;
}

}  // namespace

void bind_operations(py::module_& m, MeshClass& mesh) {
  py::class_<TopologyChange>(m, "Change", py::dynamic_attr(), "What an edit created and deleted, by id.")
      .def_property_readonly("created_vertices", [](const TopologyChange& c) { return id_list(c.created_vertices); })
      .def_property_readonly("deleted_vertices", [](const TopologyChange& c) { return id_list(c.deleted_vertices); })
      .def_property_readonly("created_edges", [](const TopologyChange& c) { return id_list(c.created_edges); })
      .def_property_readonly("deleted_edges", [](const TopologyChange& c) { return id_list(c.deleted_edges); })
      .def_property_readonly("created_quads", [](const TopologyChange& c) { return id_list(c.created_quads); })
      .def_property_readonly("deleted_quads", [](const TopologyChange& c) { return id_list(c.deleted_quads); })
      .def_property_readonly("created_hexes", [](const TopologyChange& c) { return id_list(c.created_hexes); })
      .def_property_readonly("deleted_hexes", [](const TopologyChange& c) { return id_list(c.deleted_hexes); })
      .def_property_readonly("modified_hexes", [](const TopologyChange& c) { return id_list(c.modified_hexes); })
      .def_property_readonly("replaced_hexes", [](const TopologyChange& c) {
        py::list pairs;
        for (const auto& [old, now] : c.replaced_hexes) pairs.append(py::make_tuple(old.index(), now.index()));
        return pairs;
      }, "(deleted, created) pairs: the created hex is the deleted one changed (it keeps its file number).")
      .def_property_readonly("replaced_quads", [](const TopologyChange& c) {
        py::list pairs;
        for (const auto& [old, now] : c.replaced_quads) pairs.append(py::make_tuple(old.index(), now.index()));
        return pairs;
      }, "(deleted, created) pairs: a face rebuilt on new vertices (a pillow's), with the deleted one's label.")
      .def_readonly("lost_quad_labels", &TopologyChange::lost_quad_labels)
      .def("__repr__", [](const TopologyChange& c) {
        const auto delta = [](std::size_t plus, std::size_t minus, const char* what) {
          return "+" + std::to_string(plus) + " -" + std::to_string(minus) + " " + what;
        };
        return "<hexdual.Change " + delta(c.created_vertices.size(), c.deleted_vertices.size(), "vertices, ") +
               delta(c.created_edges.size(), c.deleted_edges.size(), "edges, ") +
               delta(c.created_quads.size(), c.deleted_quads.size(), "quads, ") +
               delta(c.created_hexes.size(), c.deleted_hexes.size(), "hexes>");
      });

  m.attr("operation_names") = operation_names();
  mesh.def("atomic_pillow", [](PythonMesh& s, const py::object& quad) { return run_named(s, "ap", "quad", {quad}); },
           py::arg("quad"),
           "Atomic Pillow: a new sheet, a pillow of two hexes on the quad (interior or boundary). +4 vertices, "
           "+8 edges, +6 quads, +2 hexes. Raises OperationError, the mesh unchanged, when it does not apply.");
  mesh.def("atomic_pillow_inverse", [](PythonMesh& s, const py::object& hex) { return run_named(s, "ap-inverse", "hex", {hex}); },
           py::arg("hex"), "Removes the pillow (two hexes sharing 5 quads) the hex belongs to.");
  mesh.def("face_shrink", [](PythonMesh& s, const py::object& quad) { return run_named(s, "fs", "quad", {quad}); },
           py::arg("quad"),
           "Face Shrink on an interior quad: +4 vertices, +12 edges, +12 quads, +4 hexes, no new sheet.");
  mesh.def("face_shrink_inverse", [](PythonMesh& s, const py::object& quad) { return run_named(s, "fs-inverse", "quad", {quad}); },
           py::arg("quad"), "Undoes a face shrink whose inner quad is `quad`.");
  mesh.def("open_collapse", [](PythonMesh& s, const py::object& q1, const py::object& q2) { return run_named(s, "oc", "quad", {q1, q2}); },
           py::arg("kept"), py::arg("merged"),
           "Open-Collapse, two-quad form: quads sharing 1, 2 or 3 edges; `merged` merges into `kept` (docs/open-collapse.md).");
  mesh.def("open_collapse_inverse", [](PythonMesh& s, const py::object& q1, const py::object& q2) { return run_named(s, "oc-inverse", "quad", {q1, q2}); },
           py::arg("kept"), py::arg("merged"), "The open-collapse that undoes an OC1 (the two-quad form on 3 shared edges).");
  mesh.def("open_collapse_patch", [](PythonMesh& s, const std::vector<py::object>& kept, const std::vector<py::object>& merged) {
             std::string text = "oc-patch";
             for (const py::object& q : kept) text += " " + selector_text(q, "quad");
             text += " /";
             for (const py::object& q : merged) text += " " + selector_text(q, "quad");
             return run(s, text);
           }, py::arg("kept"), py::arg("merged"),
           "Open-Collapse, patch form (paper, section 4.3): the merged group merges into the kept group.");
  mesh.def("pillow", [](PythonMesh& s, const py::object& hexes, bool boundary) {
             std::string text = boundary ? "pillow-boundary" : "pillow";
             if (py::isinstance<py::str>(hexes)) text += " " + hexes.cast<std::string>();
             else if (is_bytes_like(hexes))  // iterated, bytes would give numbers: hex ids nobody meant
               throw py::type_error("pillow: hexes are a list of ids or selectors, or a string; not bytes");
             else
               for (const py::handle& hex : hexes) text += " " + selector_text(hex, "hex");
             return run(s, text);
           }, py::arg("hexes"), py::arg("boundary") = false,
           R"doc(The traditional pillow: a new sheet around a set of hexes, along its faces toward the other hexes
(and, with boundary=True, along its faces on the mesh boundary too, so that none of them keeps a face there).
`hexes` is a list of ids or selectors ("hex@x,y,z", "hex#1017"), or a string of selectors and sets:
"label=7" (every hex labelled 7) and "box=X0,Y0,Z0,X1,Y1,Z1" (every hex whose centroid is in the box).
Raises OperationError, the mesh unchanged, where the new sheet would pinch (ops/pillow.h).)doc");
  mesh.def("extract_sheet", [](PythonMesh& s, const py::object& edge) { return run_named(s, "extract-sheet", "edge", {edge}); },
           py::arg("edge"),
           "Removes the sheet through the edge by collapsing its edges (the inverse of a pillow or an atomic "
           "pillow; docs/pillow.md). Raises OperationError, the mesh unchanged, when it does not apply.");
  mesh.def("dice_sheet", [](PythonMesh& s, const py::object& edge, const py::object& parts, const py::object& from_vertex,
                            bool curved, std::optional<double> feature_angle) {
             check_feature_angle_argument("dice_sheet", curved, feature_angle);
             // A whole number (an int, numpy's integers) is a number of sheets; a sequence of numbers their
             // thicknesses (one of them is one sheet: refused as such).
             // A numpy array of one or more dimensions is taken as its list (it would pass as an index).
             const py::object given = py::hasattr(parts, "ndim") && py::hasattr(parts, "tolist") &&
                                              parts.attr("ndim").cast<int>() > 0
                                          ? parts.attr("tolist")()
                                          : parts;
             std::string sizes;
             if (PyIndex_Check(given.ptr()) != 0) {
               const auto index = py::reinterpret_steal<py::object>(PyNumber_Index(given.ptr()));
               if (!index) throw py::error_already_set();
               sizes = py::str(index).cast<std::string>();
             } else if (py::isinstance<py::str>(given) || py::isinstance<py::bytes>(given) || !py::isinstance<py::sequence>(given)) {
               throw py::type_error("dice_sheet: parts is a whole number of sheets or a list of their thicknesses");
             } else {
               const auto thicknesses = given.cast<py::sequence>();
               if (thicknesses.size() < 2) sizes = std::to_string(thicknesses.size());
               for (std::size_t i = 0; thicknesses.size() >= 2 && i < thicknesses.size(); ++i)
                 sizes += (i ? "," : "") + py::repr(py::float_(thicknesses[i])).cast<std::string>();
             }
             std::string text = "dice-sheet " + selector_text(edge, "edge") + " " + sizes;
             if (!from_vertex.is_none()) text += " from=" + selector_text(from_vertex, "vertex");
             if (curved) text += " curved";
             if (feature_angle) text += "=" + shortest(*feature_angle);
             return run(s, text);
           }, py::arg("edge"), py::arg("parts"), py::arg("from_vertex") = py::none(), py::kw_only(),
           py::arg("curved") = false, py::arg("feature_angle") = py::none(),
           R"doc(Splits the sheet through the edge into parallel sheets (ops/dice_sheet.h): `parts` is their number
(even thicknesses) or a list of their relative thicknesses, the first at `from_vertex`, an end of the edge
(needed unless the list is symmetric). Each sheet edge is cut accordingly, each hex the sheet passes once
into as many hexes (more where it crosses itself). curved: the new boundary vertices on curves through the
boundary, as refine(curved=True) puts them (feature_angle, 30 degrees unless given, only with curved; a NaN
or infinite one is a ValueError, one outside (0, 180) an OperationError).
Raises OperationError, the mesh unchanged, when it does not apply.)doc");
  mesh.def("refine", [](PythonMesh& s, int parts, bool curved, std::optional<double> feature_angle) {
             check_feature_angle_argument("refine", curved, feature_angle);
             // The script line, which is the history's: "refine 2", "refine 2 curved", "refine 2 curved=45".
             return run(s, "refine " + std::to_string(parts) + (curved ? " curved" : "") +
                               (feature_angle ? "=" + shortest(*feature_angle) : ""));
           }, py::arg("parts") = 2, py::kw_only(), py::arg("curved") = false, py::arg("feature_angle") = py::none(),
           "Uniform refinement: every hex into parts^3 hexes (2 <= parts <= 10), every sheet diced into parts "
           "(ops/refine_uniformly.h); labels kept, one step of the history. curved: the new boundary vertices "
           "on curves through the boundary (creases where the faces' normals differ by more than feature_angle "
           "degrees, 30 unless given; only with curved; a NaN or infinite one is a ValueError, one outside (0, 180) "
           "an OperationError) rather than on the straight edges.");
  mesh.def("apply", [](PythonMesh& s, const std::string& line) { return run(s, one_operation(line, "apply")); },
           py::arg("operation"),
           R"doc(Applies one operation as `hexdual apply --op` takes it, e.g. "fs quad@0.5,0.5,1" or "oc quad:3
quad:17"; returns its Change. Names: ap, ap-inverse, fs, fs-inverse, oc, oc-inverse, oc-patch, pillow,
pillow-boundary, extract-sheet, dice-sheet ("dice-sheet edge:12 3"), refine ("refine 2 curved").
The history names each operation it applied by such a line.)doc");
  mesh.def("apply_script", &run_script, py::arg("script"),
           R"doc(Applies a script as `hexdual apply --script` takes it (one operation a line, '#' comments), all or
nothing as one step of the history; returns the Change of each operation. A refused operation raises
OperationError naming its line, and the mesh is as it was.)doc");
  mesh.def("resolve", [](const PythonMesh& s, const std::string& text) {
             return resolved_call(s, parse_operation(one_operation(text, "resolve"))).text;
           },
           py::arg("operation"),
           "The operation with its entities named by id, as apply would pick them (\"fs quad@0.5,0.5,1\" -> "
           "\"fs quad:93\"); raises OperationError as apply would.");
}

}  // namespace hexdual::python
