// Conversions between the library's types and Python's: handles checked against the mesh, handle lists as
// numpy arrays of ids, positions as rows of a float64 array.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"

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

/// The ids of a range of handles as a 1-D uint32 array.
template <class Range>
py::array_t<std::uint32_t> id_array(const Range& handles) {
  std::vector<std::uint32_t> ids;
  for (const auto h : handles) ids.push_back(h.index());
  py::array_t<std::uint32_t> array(static_cast<py::ssize_t>(ids.size()));
  std::copy(ids.begin(), ids.end(), array.mutable_data());
  return array;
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
