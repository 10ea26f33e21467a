// Refusing instances whose C++ object was never constructed. `hexdual.Mesh.__new__(hexdual.Mesh)` (or any
// bound class's __new__ without its __init__) gives an instance whose storage pybind11 allocated but did not
// initialise; a method called on it would read that garbage. The casters below make every bound method,
// property and argument of such an instance a TypeError instead.
//
// HEXDUAL_REFUSE_UNINITIALISED(T) must be seen before T is first cast in a translation unit: this header is
// included by python_mesh.h, which every part of the module includes, for the library's bound types; a type
// bound in one .cpp only (Dual) uses the macro there, right after its definition.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "hexdual/dual/hex_dual.h"
#include "hexdual/flip/apply_flip.h"
#include "hexdual/flip/flip_place.h"
#include "hexdual/mesh/finding.h"
#include "hexdual/topology/topology_change.h"
#include "hexdual/validate/validate.h"

namespace hexdual::python {

/// Throws a TypeError naming the class when `src` is an instance of T whose C++ object was not constructed.
template <class T>
void refuse_uninitialised(pybind11::handle src) {
  namespace detail = pybind11::detail;
  detail::type_info* type = detail::get_type_info(typeid(T));
  if (type == nullptr || !PyObject_TypeCheck(src.ptr(), type->type)) return;  // a conversion, not an instance
  auto* instance = reinterpret_cast<detail::instance*>(src.ptr());
  const detail::value_and_holder held = instance->get_value_and_holder(type, /*throw_if_missing=*/false);
  // An instance that owns its object has its holder made with it; one that refers to another's object (a
  // member returned by reference) has none. pybind11 allocates an unconstructed instance's storage at its
  // first cast, so the value pointer says nothing.
  if (held.inst != nullptr && instance->owned && !held.holder_constructed())
    throw pybind11::type_error(std::string("this ") + type->type->tp_name +
                               " was made by __new__ without __init__: it holds nothing to use");
}

/// pybind11's caster for T, checking first that an instance of T was constructed.
template <class T>
class InitialisedCaster : public pybind11::detail::type_caster_base<T> {
 public:
  bool load(pybind11::handle src, bool convert) {
    if (src) refuse_uninitialised<T>(src);
    return pybind11::detail::type_caster_base<T>::load(src, convert);
  }
};

}  // namespace hexdual::python

#define HEXDUAL_REFUSE_UNINITIALISED(T)                                        \
  namespace pybind11::detail {                                                 \
  template <>                                                                  \
  class type_caster<T> : public ::hexdual::python::InitialisedCaster<T> {};    \
  }

HEXDUAL_REFUSE_UNINITIALISED(hexdual::Sheet)
HEXDUAL_REFUSE_UNINITIALISED(hexdual::Chord)
HEXDUAL_REFUSE_UNINITIALISED(hexdual::FlipPlace)
HEXDUAL_REFUSE_UNINITIALISED(hexdual::FlipResult)
HEXDUAL_REFUSE_UNINITIALISED(hexdual::Finding)
HEXDUAL_REFUSE_UNINITIALISED(hexdual::TopologyChange)
HEXDUAL_REFUSE_UNINITIALISED(hexdual::ValidationReport)
