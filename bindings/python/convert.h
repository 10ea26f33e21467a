// Conversions between the library's types and Python's: handles checked against the mesh, handle lists as
// numpy arrays of ids, positions as rows of a float64 array.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"
#include "python_mesh.h"

namespace hexdual::python {

namespace py = pybind11;

template <class H>
constexpr const char* noun_of() {
  if constexpr (std::is_same_v<H, VertexHandle>) return "vertex";
  else if constexpr (std::is_same_v<H, EdgeHandle>) return "edge";
  else if constexpr (std::is_same_v<H, QuadHandle>) return "quad";
  else return "hex";
}

/// The live entity with this id; raises IndexError ("quad 12 does not exist") otherwise.
template <class H>
H live(const HexMesh& mesh, std::int64_t id) {
  if (id >= 0 && id <= std::int64_t{UINT32_MAX - 1}) {
    const H handle(static_cast<std::uint32_t>(id));
    if (mesh.topology().is_alive(handle)) return handle;
  }
  throw py::index_error(std::string(noun_of<H>()) + " " + std::to_string(id) + " does not exist");
}

/// The hexes one item names: a hex id (an int), or a selector string as the CLI takes it ("hex:12",
/// "hex@x,y,z", "hex#1017" for the file's element 1017); a point names every hex equally near it. A point far
/// outside the hex it names is a warning, as in the CLI. Raises ValueError for a selector of another kind,
/// OperationError when no hex is named.
[[nodiscard]] std::vector<HexHandle> hexes_named(const PythonMesh& mesh, const py::handle& item, const std::string& where);

/// `result` (a Change or a FlipResult) marked as naming the ids of `mesh` as they are numbered now, so that
/// a use on another mesh or after compact() can be refused (check_made_by).
[[nodiscard]] py::object made_by(const PythonMesh& mesh, py::object result);

/// Raises ValueError, naming `where`, when `item` was marked by made_by for another mesh or numbering.
void check_made_by(const PythonMesh& mesh, const py::handle& item, const std::string& where);

/// Library text as a Python str. Names from files (set names, element types) need not be UTF-8; bytes that
/// are not become U+FFFD rather than an exception.
[[nodiscard]] inline py::str text(std::string_view s) {
  PyObject* decoded = PyUnicode_DecodeUTF8(s.data(), static_cast<py::ssize_t>(s.size()), "replace");
  if (decoded == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(decoded);
}

/// Whether `object` is bytes, a bytearray or a memoryview: iterable, but as numbers no caller means as ids.
[[nodiscard]] inline bool is_bytes_like(const py::handle& object) {
  return PyBytes_Check(object.ptr()) != 0 || PyByteArray_Check(object.ptr()) != 0 || PyMemoryView_Check(object.ptr()) != 0;
}

/// An entity id given from Python: an int or anything with __index__ (numpy's integers, as the module's own
/// arrays hold them); not a bool. Raises TypeError for other objects and IndexError for ids no entity can
/// have (negative, or past 32 bits).
[[nodiscard]] inline std::uint32_t entity_id(const py::handle& object, const char* noun) {
  if (py::isinstance<py::bool_>(object) || PyIndex_Check(object.ptr()) == 0)
    throw py::type_error(std::string("a ") + noun + " is named by its id (an int) or a selector string such as \"" + noun +
                         "@0.5,0.5,1\"");
  const auto value = py::reinterpret_steal<py::object>(PyNumber_Index(object.ptr()));
  if (!value) throw py::error_already_set();
  int overflow = 0;
  const long long id = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
  if (overflow != 0 || id < 0 || id >= std::int64_t{UINT32_MAX})
    throw py::index_error(std::string(noun) + " " + py::str(value).cast<std::string>() + " does not exist");
  return static_cast<std::uint32_t>(id);
}

/// An id where no selector is taken (accessors, sheets, chords): entity_id's checks, with a message that
/// offers no selector.
[[nodiscard]] inline std::uint32_t plain_id(const py::handle& id, const char* noun) {
  if (py::isinstance<py::bool_>(id) || PyIndex_Check(id.ptr()) == 0)
    throw py::type_error(std::string("a ") + noun + " id is an int (or a numpy integer), not " +
                         py::str(py::type::of(id).attr("__name__")).cast<std::string>());
  return entity_id(id, noun);
}

/// The live entity a Python id names: entity_id's checks first (TypeError for a bool or what is no integer,
/// IndexError for an id no entity can have), then live's (IndexError for one that is not live).
template <class H>
H live(const HexMesh& mesh, const py::handle& id) {
  return live<H>(mesh, std::int64_t{plain_id(id, noun_of<H>())});
}

/// Issues a UserWarning (which may raise, when warnings are errors).
// The module's functions have no Python frame of their own: stacklevel 1 is the line that called them.
inline void warn(const std::string& message, int stacklevel = 1) {
  py::module_::import("warnings").attr("warn")(text(message), py::module_::import("builtins").attr("UserWarning"),
                                               stacklevel);
}

/// Warns about the quad labels (boundary conditions) the mesh's newest step could not carry to a successor
/// quad. A warning raised as an error takes that step back, so the call changes nothing.
inline void warn_lost_labels(PythonMesh& mesh, const std::vector<int>& lost, const std::string& where) {
  if (lost.empty()) return;
  std::string labels;
  for (int label : lost) {
    if (!labels.empty()) labels += ", ";
    labels += std::to_string(label);
  }
  try {
    warn(where + ": " + std::to_string(lost.size()) + " labelled quad(s) lost their label (" + labels +
             "): no successor quad on the same 4 vertices or points");
  } catch (...) {
    mesh.take_back();
    throw;
  }
}

/// The ids of a range of handles as a 1-D uint32 array.
template <class Range>
py::array_t<std::uint32_t> id_array(const Range& handles) {
  std::vector<std::uint32_t> ids;
  for (const auto h : handles) ids.push_back(h.index());
  py::array_t<std::uint32_t> array(static_cast<py::ssize_t>(ids.size()));
  std::copy(ids.begin(), ids.end(), array.mutable_data());
  return array;
}

/// A map from old ids to new ones (CompactionMap, IsomorphismMap: one handle list per kind) as a dict of
/// int64 arrays, "vertices", "edges", "quads", "hexes", with -1 where the old id maps to nothing.
template <class Map>
py::dict id_maps(const Map& map) {
  const auto array = [](const auto& handles) {
    py::array_t<std::int64_t> ids(static_cast<py::ssize_t>(handles.size()));
    std::int64_t* out = ids.mutable_data();
    for (const auto h : handles) *out++ = h.is_valid() ? std::int64_t{h.index()} : -1;
    return ids;
  };
  py::dict d;
  d["vertices"] = array(map.vertices);
  d["edges"] = array(map.edges);
  d["quads"] = array(map.quads);
  d["hexes"] = array(map.hexes);
  return d;
}

/// The ids of a range of handles as a Python list of ints.
template <class Range>
py::list id_list(const Range& handles) {
  py::list list;
  for (const auto h : handles) list.append(h.index());
  return list;
}

/// A progress callback for long work (reading, smoothing, a search) that lets Ctrl-C through: a pending
/// signal raises its Python exception (KeyboardInterrupt) from inside the work, which the library then
/// unwinds all or nothing. Calls `user`, if given, with the fraction done.
[[nodiscard]] inline std::function<void(double)> interruptible(std::function<void(double)> user) {
  return [user = std::move(user)](double fraction) {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (user) user(fraction);
  };
}

[[nodiscard]] inline py::tuple to_tuple(const Vec3& p) { return py::make_tuple(p.x(), p.y(), p.z()); }

}  // namespace hexdual::python
