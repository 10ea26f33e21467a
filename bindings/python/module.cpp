// The hexdual Python module's entry point: `import hexdual` loads this as hexdual._hexdual.
#include <pybind11/pybind11.h>

#include <string>

#include "bindings.h"

namespace {

namespace py = pybind11;

// Pickling (and copy.copy) of an instance of a bound class other than Mesh is a TypeError. Without this,
// pickle's protocols 0 and 1 call the pybind11 base class on the instance, which aborts the interpreter
// (pybind11 2.10: "instance allocation failed" thrown out of tp_new).
void refuse_pickling_of_classes_without_reduce(py::module_& m) {
  for (const auto& [name, value] : m.attr("__dict__").cast<py::dict>()) {
    if (!PyType_Check(value.ptr())) continue;
    auto* type = reinterpret_cast<PyTypeObject*>(value.ptr());
    if (py::detail::get_type_info(type) == nullptr ||
        py::reinterpret_borrow<py::dict>(type->tp_dict).contains("__reduce__"))
      continue;  // not a bound class, or one that pickles (Mesh)
    const std::string message = "cannot pickle 'hexdual." + name.cast<std::string>() + "' object";
    const auto refuse = [message](const py::handle&, const py::args&) -> py::object { throw py::type_error(message); };
    py::setattr(value, "__reduce__", py::cpp_function(refuse, py::is_method(value)));
    py::setattr(value, "__reduce_ex__", py::cpp_function(refuse, py::is_method(value)));
  }
}

}  // namespace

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
  refuse_pickling_of_classes_without_reduce(m);
}
