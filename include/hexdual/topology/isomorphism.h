// Exact isomorphism test between two topologies, returning the map: free, or with some vertices fixed.
//
// An isomorphism is a bijection of the live vertices, edges, quads and hexes of `a` onto those of `b` that
// preserves every stored incidence: the two ends of an edge; the cyclic (vertex, edge) sequence of a quad up
// to rotation and reversal; the corners and local faces of a hex up to one of the 48 symmetries of the cube
// (24 rotations with preserve_orientation). Upward incidences (quads of an edge, hexes of a quad) follow.
// Entities are compared as the explicit kernel holds them, never by vertex sets, so states that are not cell
// complexes (two quads on the same 4 vertices and edges, two hexes sharing 5 quads, doubled edges) are
// told apart exactly. Tombstones are ignored: only live entities count.
//
// With fixed_vertices the map must send each given vertex of `a` to the given vertex of `b`; fixing every
// boundary vertex is what "isomorphic with the boundary fixed" means (see mesh/mesh_isomorphism.h for the
// pairing by position). The two sides of a Bern 4-4 flip are isomorphic free but not with the boundary fixed.
//
// Guarantees. The answer is exact: a returned map has been verified incidence by incidence after the search,
// and nullopt means no isomorphism exists, because the search is exhaustive: it rejects on invariants
// (counts, degree sequences, hex signatures), then for each hex component maps one seed hex to every
// candidate hex under every allowed symmetry, propagates through the quads (which forces the rest of the
// component), and backtracks over components and over dangling quads and edges. Isomorphic meshes in which
// every component has a hex of rare local signature compare in time linear in their size; the worst case
// (highly symmetric, disconnected or dangling-heavy inputs that are not isomorphic) can take much longer.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "hexdual/topology/hex_topology.h"

namespace hexdual {

/// A symmetry of the reference cube: corner c goes to corner[c], local face f to face[f].
struct CubeSymmetry {
  std::array<std::int8_t, 8> corner{};
  std::array<std::int8_t, 6> face{};
  bool proper = true;  ///< a rotation (keeps orientation) rather than a reflection
};

/// The 48 symmetries of the cube: the 24 rotations first (the identity at index 0), then the reflections.
[[nodiscard]] std::span<const CubeSymmetry, 48> cube_symmetries();

struct IsomorphismOptions {
  /// Pairs (vertex of a, vertex of b) the map must respect. Handles must be live; a vertex of a (or of b)
  /// paired twice with different partners makes the answer nullopt.
  std::vector<std::pair<VertexHandle, VertexHandle>> fixed_vertices;
  /// Allow only the 24 rotations of the cube between each hex and its image (no reflections).
  bool preserve_orientation = false;
};

/// The four maps, indexed by the handle index of `a`'s entities; invalid entries for dead entities of a.
struct IsomorphismMap {
  std::vector<VertexHandle> vertices;
  std::vector<EdgeHandle> edges;
  std::vector<QuadHandle> quads;
  std::vector<HexHandle> hexes;

  [[nodiscard]] VertexHandle operator()(VertexHandle v) const { return vertices[v.index()]; }
  [[nodiscard]] EdgeHandle operator()(EdgeHandle e) const { return edges[e.index()]; }
  [[nodiscard]] QuadHandle operator()(QuadHandle q) const { return quads[q.index()]; }
  [[nodiscard]] HexHandle operator()(HexHandle h) const { return hexes[h.index()]; }
};

/// An isomorphism from `a` onto `b` respecting `options`, or nullopt when there is none.
/// Throws std::invalid_argument when a fixed vertex is not a live vertex of its topology.
[[nodiscard]] std::optional<IsomorphismMap> find_isomorphism(const HexTopology& a, const HexTopology& b,
                                                             const IsomorphismOptions& options = {});

/// Whether `map` is an isomorphism from `a` onto `b` (with options' fixed vertices and orientation rule):
/// the independent check find_isomorphism applies to its own answer before returning it.
[[nodiscard]] bool is_isomorphism(const HexTopology& a, const HexTopology& b, const IsomorphismMap& map,
                                  const IsomorphismOptions& options = {});

}  // namespace hexdual
