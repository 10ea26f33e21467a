#include "convert.h"

#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_warnings.h"

namespace hexdual::python {

namespace {

// The Python object of `mesh` (pybind keeps one per C++ mesh it made or took).
py::object object_of(const PythonMesh& mesh) { return py::cast(&mesh, py::return_value_policy::reference); }

}  // namespace

// Which mesh and numbering an edit's result names ids of: a weak reference to the mesh (an address could be
// a later mesh's once this one is freed) and how often it was compacted.
py::object made_by(const PythonMesh& mesh, py::object result) {
  result.attr("_made_by") = py::make_tuple(py::weakref(object_of(mesh)), mesh.numbering());
  return result;
}

void check_made_by(const PythonMesh& mesh, const py::handle& item, const std::string& where) {
  if (!py::hasattr(item, "_made_by")) return;
  const py::object marked = item.attr("_made_by");
  bool same = false;
  if (py::isinstance<py::tuple>(marked) && py::len(marked) == 2) {
    const py::object ref = marked.cast<py::tuple>()[0];
    const py::object numbering = marked.cast<py::tuple>()[1];
    same = py::isinstance<py::weakref>(ref) && ref().is(object_of(mesh)) && numbering.equal(py::int_(mesh.numbering()));
  }
  if (!same)
    throw py::value_error(where + ": this " + py::str(py::type::of(item).attr("__name__")).cast<std::string>() +
                          " names ids of another mesh, or of this one before compact(); its ids would name other hexes");
}

std::vector<HexHandle> hexes_named(const PythonMesh& mesh, const py::handle& item, const std::string& where) {
  if (!py::isinstance<py::str>(item)) return {live<HexHandle>(mesh.mesh(), entity_id(item, "hex"))};
  const std::string written = item.cast<std::string>();
  EntitySelector selector = parse_selector(written);
  if (selector.kind != EntityKind::hex)
    throw py::value_error(where + ": '" + written + "' is not a hex (hex:ID, hex@x,y,z or hex#NUMBER)");
  selector = resolve_file_number(mesh.mesh(), selector, mesh.vertex_numbers(), mesh.hex_numbers());
  if (const std::optional<std::string> far = far_point_warning(mesh.mesh(), selector)) warn(where + ": " + *far);
  std::vector<HexHandle> hexes;
  for (std::uint32_t id : select_entities(mesh.mesh(), selector)) hexes.emplace_back(id);
  return hexes;
}

}  // namespace hexdual::python
