// Canonical form of a topology with some vertices labelled: equal forms exactly when isomorphic.
//
// canonical_form(t, labels) is a word (a vector of integers) such that canonical_form(a, la) ==
// canonical_form(b, lb) if and only if there is an isomorphism from a onto b in the sense of
// topology/isomorphism.h (vertices, edges, quads and hexes, hex corners up to the 48 cube symmetries) that
// sends every vertex to a vertex of the same label. Label 0 means "free"; giving each boundary vertex its
// own non-zero label (its partner in the other mesh getting the same one) is "isomorphic with the boundary
// fixed". It works on the explicit kernel, never on vertex sets, so pillows (two hexes sharing 5 quads), two
// quads on one vertex set and doubled edges are all told apart.
//
// How: a real canonical labelling, not a hash. From a start hex in a start frame (one of the 48 ways to
// lay the cube on it) a breadth-first walk through the quads numbers every entity in the order it meets
// them: each hex met across a quad gets the frame the quad's already numbered corners force, so the whole
// hex component follows from the start. The walk writes a word that lists, hex by hex, the numbers of its
// corners and quads, each new quad's edges and each new vertex's label; the word determines the topology.
// The canonical form is the least word over every start hex and frame (a start whose word already exceeds
// the best so far is dropped at the first larger letter; with labelled boundary vertices almost every start
// dies within its first few letters). When the walk ends with hexes left (several hex components), every
// unvisited hex in every frame is tried as the next start, so the form stays exact, at a cost exponential
// in the number of components.
//
// Scope: every live edge must lie on a quad, every quad on a hex and every vertex on an edge (the states of
// the dual operations, which refuse dangling entities); otherwise canonical_form throws
// std::invalid_argument naming the entity. Labels must be below 2^20.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hexdual/topology/hex_topology.h"

namespace hexdual {

struct CanonicalForm {
  std::vector<std::uint32_t> word;
  friend bool operator==(const CanonicalForm&, const CanonicalForm&) = default;
  friend auto operator<=>(const CanonicalForm&, const CanonicalForm&) = default;
};

/// The canonical form; `vertex_labels` is indexed by vertex handle index (missing or empty: 0, free).
/// Throws std::invalid_argument for a dangling or isolated entity, or a label of 2^20 or more.
[[nodiscard]] CanonicalForm canonical_form(const HexTopology& topology, std::span<const std::uint32_t> vertex_labels = {});

/// The same, reusing its scratch arrays between calls (for searches that canonise millions of states).
class CanonicalFormer {
 public:
  CanonicalForm operator()(const HexTopology& topology, std::span<const std::uint32_t> vertex_labels = {});
  /// Number of start frames the last call walked further than its first letter (a measure of its cost).
  [[nodiscard]] std::size_t last_starts_walked() const { return starts_walked_; }

 private:
  struct Walk;
  std::vector<std::uint32_t> vertex_number_, edge_number_, quad_number_, hex_frame_;
  std::vector<std::uint32_t> trail_;
  std::size_t starts_walked_ = 0;
};

}  // namespace hexdual
