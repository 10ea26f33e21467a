// Typed handles for the four kinds of mesh entity: vertices, edges, quads and hexes.
//
// A handle is a 32-bit index wrapped in a type of its own, so that a quad index can never be passed where a
// hex is expected. Handles stay valid across edits until HexTopology::compact() renumbers the entities.
#pragma once

// Most of hexdual's headers include this one: one clear message instead of errors deep in <compare>.
#if __cplusplus < 202002L
#error "hexdual needs C++20: compile with -std=c++20 (CMake's hexdual::hexdual target asks for it)"
#endif

#include <compare>
#include <cstdint>
#include <functional>
#include <limits>

namespace hexdual {

template <class Tag>
class Handle {
 public:
  using index_type = std::uint32_t;
  static constexpr index_type invalid_index = std::numeric_limits<index_type>::max();

  constexpr Handle() = default;
  constexpr explicit Handle(index_type index) : index_(index) {}

  [[nodiscard]] constexpr index_type index() const { return index_; }
  [[nodiscard]] constexpr bool is_valid() const { return index_ != invalid_index; }
  constexpr explicit operator bool() const { return is_valid(); }

  friend constexpr auto operator<=>(Handle, Handle) = default;

 private:
  index_type index_ = invalid_index;
};

struct VertexTag {};
struct EdgeTag {};
struct QuadTag {};
struct HexTag {};

using VertexHandle = Handle<VertexTag>;
using EdgeHandle = Handle<EdgeTag>;
using QuadHandle = Handle<QuadTag>;
using HexHandle = Handle<HexTag>;

}  // namespace hexdual

template <class Tag>
struct std::hash<hexdual::Handle<Tag>> {
  std::size_t operator()(hexdual::Handle<Tag> h) const noexcept { return std::hash<std::uint32_t>{}(h.index()); }
};
