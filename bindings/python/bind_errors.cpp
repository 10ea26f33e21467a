// The library's exceptions as Python exceptions. ParseError, UnrepresentableError and OperationError are
// ValueErrors with the library's fields as attributes; a FileError is the OSError of its errno
// (FileNotFoundError, PermissionError...); the types live in the module, so nothing here is global state. Other standard exceptions map as pybind11 maps them (invalid_argument and logic errors to
// ValueError, out_of_range to IndexError, the rest to RuntimeError), their text decoded leniently.
#include <pybind11/pybind11.h>

#include <filesystem>

#include "bindings.h"
#include "convert.h"
#include "hexdual/io/file_error.h"
#include "hexdual/io/mesh_io.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/hex_topology.h"

namespace hexdual::python {

namespace {

void add_exception(py::module_& m, const char* name, const char* doc) {
  const std::string qualified = std::string("hexdual.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, PyExc_ValueError, nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::reinterpret_steal<py::object>(type));
}

// Raises the module's exception `name` with message `what` and the given attributes.
void raise(const char* name, const char* what, const std::vector<std::pair<const char*, py::object>>& attributes) {
  const py::object type = py::module_::import("hexdual._hexdual").attr(name);
  py::object error = type(text(what));
  for (const auto& [attribute, value] : attributes) error.attr(attribute) = value;
  PyErr_SetObject(type.ptr(), error.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  add_exception(m, "ParseError",
                "A file that cannot be read as what it claims to be. Attributes: source, line (1-based, 0 when "
                "unknown), message.");
  add_exception(m, "UnrepresentableError",
                "A mesh state the chosen file format cannot hold (e.g. an atomic pillow in a vertex-list "
                "format); the message names the entities and suggests .ovm.");
  add_exception(m, "OperationError",
                "A dual operation's precondition failed; the mesh is unchanged. Attributes: operation, "
                "precondition (a stable kebab-case name).");
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const ParseError& error) {
      raise("ParseError", error.what(),
            {{"source", text(error.source())}, {"line", py::int_(error.line())}, {"message", text(error.message())}});
    } catch (const UnrepresentableError& error) {
      raise("UnrepresentableError", error.what(), {});
    } catch (const OperationError& error) {
      raise("OperationError", error.what(),
            {{"operation", text(error.operation())}, {"precondition", text(error.precondition())}});
    } catch (const FileError& error) {
      // OSError(errno, message, file) is the subclass for the errno: FileNotFoundError, PermissionError...
      const py::object os_error = py::reinterpret_borrow<py::object>(PyExc_OSError);
      const py::object raised = error.error_number() != 0
                                    ? os_error(error.error_number(), text(error.what()), text(error.path().string()))
                                    : os_error(text(error.what()));
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(raised.ptr())), raised.ptr());
    } catch (const py::builtin_exception&) {
      throw;  // pybind11's own (value_error, index_error...): its translator sets them
    } catch (const std::filesystem::filesystem_error& error) {
      PyErr_SetObject(PyExc_OSError, text(error.what()).ptr());
    } catch (const std::out_of_range& error) {
      PyErr_SetObject(PyExc_IndexError, text(error.what()).ptr());
    } catch (const std::length_error& error) {
      // A limit reached (find_composition's max_states): neither the caller's mistake nor an answer.
      PyErr_SetObject(PyExc_RuntimeError, text(error.what()).ptr());
    } catch (const std::logic_error& error) {
      // std::invalid_argument (a bad option or script line), a kernel precondition (TopologyError): the
      // caller's mistake.
      PyErr_SetObject(PyExc_ValueError, text(error.what()).ptr());
    } catch (const std::runtime_error& error) {
      PyErr_SetObject(PyExc_RuntimeError, text(error.what()).ptr());
    }
  });
}

}  // namespace hexdual::python
