#include "convert.h"

#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_warnings.h"

namespace hexdual::python {

namespace {

// Which mesh and numbering an edit's result names ids of: the mesh's address (for its lifetime) and how
// often it was compacted.
py::tuple origin_of(const PythonMesh& mesh) {
  return py::make_tuple(reinterpret_cast<std::uintptr_t>(&mesh), mesh.numbering());
}

}  // namespace

py::object made_by(const PythonMesh& mesh, py::object result) {
  result.attr("_made_by") = origin_of(mesh);
  return result;
}

void check_made_by(const PythonMesh& mesh, const py::handle& item, const std::string& where) {
  if (!py::hasattr(item, "_made_by")) return;
  const py::object marked = item.attr("_made_by");
  if (!marked.equal(origin_of(mesh)))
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
