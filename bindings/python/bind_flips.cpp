// Bern's flips: where a side occurs in a mesh (and where it occurs but may not be flipped, and why), and the
// flip itself, run as the library's recipe of dual operations.
#include <pybind11/stl.h>

#include "bindings.h"
#include "convert.h"
#include "hexdual/flip/flip_place.h"

namespace hexdual::python {

namespace {

// The hexes `containing` names, each item an id or a selector that names one hex.
std::vector<HexHandle> hexes_of(const PythonMesh& mesh, const std::vector<py::object>& containing) {
  std::vector<HexHandle> hexes;
  for (const py::object& item : containing) {
    const std::vector<HexHandle> named = hexes_named(mesh, item, "flip");
    if (named.size() != 1) {
      std::string list;
      for (HexHandle h : named) list += " " + std::to_string(h.index());
      throw py::value_error("flip: " + py::str(item).cast<std::string>() + " names " + std::to_string(named.size()) +
                            " hexes equally near (" + list.substr(1) + "): name one by id");
    }
    hexes.push_back(named.front());
  }
  return hexes;
}

std::string place_text(const FlipPlace& place) {
  std::string text = place.side + " at hexes";
  for (HexHandle h : place.hexes) text += " " + std::to_string(h.index());
  return text;
}

// The one place of `side` containing `containing`; ValueError naming what there is otherwise.
FlipPlace only_place(const HexMesh& mesh, const std::string& side, const std::vector<HexHandle>& containing) {
  const FlipPlaces found = find_flip_places_and_refusals(mesh, side, containing);
  if (found.places.size() == 1) return found.places.front();
  std::string message;
  if (found.places.empty()) {
    message = "flip: side " + side + " occurs nowhere in the mesh" + (containing.empty() ? "" : " with the hexes given");
    if (!found.refused.empty())
      message += "; it occurs at " + std::to_string(found.refused.size()) + " place(s) that cannot be flipped, e.g. " +
                 place_text(found.refused.front().place) + ": " + found.refused.front().reason;
  } else {
    message = "flip: side " + side + " occurs at " + std::to_string(found.places.size()) + " places (";
    for (std::size_t i = 0; i < found.places.size() && i < 3; ++i) message += (i == 0 ? "" : "; ") + place_text(found.places[i]);
    message += found.places.size() > 3 ? "; ...)" : ")";
    message += "; name hexes with `containing` or pass one of flip_places()";
  }
  throw py::value_error(message);
}

}  // namespace

void bind_flips(py::module_& m, MeshClass& mesh) {
  py::class_<FlipPlace>(m, "FlipPlace", "Where a side of a flip occurs: the mesh hex and vertex of each of the side's.")
      .def_readonly("side", &FlipPlace::side)
      .def_property_readonly("hexes", [](const FlipPlace& p) { return id_list(p.hexes); },
                             "hexes[k]: the mesh hex playing hex k of the side.")
      .def_property_readonly("vertices", [](const FlipPlace& p) { return id_list(p.vertices); },
                             "vertices[i]: the mesh vertex playing vertex i of the side.")
      .def("__repr__", [](const FlipPlace& p) { return "<hexdual.FlipPlace " + place_text(p) + ">"; });
  py::class_<FlipResult>(m, "FlipResult", py::dynamic_attr())
      .def_property_readonly("change", [](const py::object& self) {
        // A view of the result's change, marked as the result is (check_made_by).
        py::object change = py::cast(&self.cast<const FlipResult&>().change, py::return_value_policy::reference_internal, self);
        if (py::hasattr(self, "_made_by")) change.attr("_made_by") = self.attr("_made_by");
        return change;
      }, "The net change.")
      .def_property_readonly("hexes", [](const FlipResult& r) { return id_list(r.hexes); },
                             "The hexes of the other side, where the place was.")
      .def_readonly("steps", &FlipResult::steps, "Each dual operation as run, with its ids.")
      .def("__repr__", [](const FlipResult& r) {
        const auto counted = [](std::size_t n, const char* one, const char* many) { return std::to_string(n) + (n == 1 ? one : many); };
        return "<hexdual.FlipResult: " + counted(r.change.deleted_hexes.size(), " hex", " hexes") + " replaced by " +
               std::to_string(r.hexes.size()) + " in " + counted(r.steps.size(), " step", " steps") + ">";
      });

  mesh.def("flip_places", [](const PythonMesh& s, const std::string& side, const std::vector<py::object>& containing) {
             return find_flip_places(s.mesh(), side, hexes_of(s, containing));
           }, py::arg("side"), py::arg("containing") = std::vector<py::object>{},
           "Every place where `side` can be flipped, whose hexes include all of `containing` (hex ids or selectors "
           "such as \"hex@x,y,z\" or \"hex#1017\", each naming one hex).");
  mesh.def("refused_flip_places", [](const PythonMesh& s, const std::string& side, const std::vector<py::object>& containing) {
             py::list refused;
             for (const RefusedFlipPlace& r : find_flip_places_and_refusals(s.mesh(), side, hexes_of(s, containing)).refused)
               refused.append(py::make_tuple(r.place, r.reason));
             return refused;
           }, py::arg("side"), py::arg("containing") = std::vector<py::object>{},
           "Where `side`'s hexes occur but their surroundings forbid the flip: (place, reason) pairs.");
  mesh.def("flip", [](PythonMesh& s, const py::object& where, const std::vector<py::object>& containing) {
             FlipPlace place;
             if (py::isinstance<FlipPlace>(where)) {
               if (!containing.empty()) throw py::value_error("flip: `containing` is for a side name, not a FlipPlace");
               place = where.cast<FlipPlace>();  // apply_flip refuses one that is no place of this mesh now
             } else if (py::isinstance<py::str>(where)) {
               place = only_place(s.mesh(), where.cast<std::string>(), hexes_of(s, containing));
             } else {
               throw py::type_error("flip: give a FlipPlace (from flip_places) or a side name such as \"30\"");
             }
             FlipResult result = s.edit("flip " + place_text(place), [&](HexMesh& mesh) { return apply_flip(mesh, place); });
             warn_lost_labels(s, result.change.lost_quad_labels, "flip " + place.side);
             return made_by(s, py::cast(std::move(result)));
           }, py::arg("place"), py::arg("containing") = std::vector<py::object>{},
           R"doc(Replaces a place by the other side of its flip, through the library's recipe of dual operations;
one step of the history. place: a FlipPlace, or a side name whose place (among those containing the hexes
`containing`, ids or selectors) must be unique.)doc");
}

}  // namespace hexdual::python
