// The hexdual Python module's entry point: `import hexdual` loads this as hexdual._hexdual.
#include <pybind11/pybind11.h>

#include "bindings.h"

PYBIND11_MODULE(_hexdual, m) {
  m.doc() = "hexdual: local topological modification of all-hexahedral meshes through their dual";
  using namespace hexdual::python;
  bind_errors(m);
  MeshClass mesh = bind_mesh(m);
  bind_validate(m, mesh);
  bind_geometry(m, mesh);
  bind_dual(m, mesh);
  bind_operations(m, mesh);
  bind_flips(m, mesh);
  bind_search(m);
}
