#include "convert.h"

#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_warnings.h"

namespace hexdual::python {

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
