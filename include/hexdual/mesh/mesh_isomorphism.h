// Isomorphism of two meshes with their common boundary fixed: the boundary vertices are paired by position.
//
// Two meshes "have the same boundary" when the vertices of their boundary quads (quads on exactly one hex)
// sit at the same positions, one to one. find_isomorphism_fixing_boundary pairs them so and asks for a
// topological isomorphism (topology/isomorphism.h) that sends each boundary vertex of a to its partner in b:
// the test that a flip's result is the other side of the flip, not merely a complex of the same shape.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hexdual/mesh/hex_mesh.h"
#include "hexdual/topology/isomorphism.h"

namespace hexdual {

/// The boundary vertices of a paired with those of b at the same position (Euclidean distance <= tolerance),
/// or nullopt unless every boundary vertex of a has exactly one such partner and the pairing is one to one
/// and onto b's boundary vertices.
[[nodiscard]] std::optional<std::vector<std::pair<VertexHandle, VertexHandle>>> pair_boundary_vertices(
    const HexMesh& a, const HexMesh& b, double tolerance);

/// Why pair_boundary_vertices finds no pairing, naming the first vertex that fails and where it is ("" when
/// the boundaries pair), e.g. "boundary vertex 5 of A, at (1, 0, 2), has no boundary vertex of B within
/// 1e-09". `a_name` and `b_name` name the meshes.
[[nodiscard]] std::string boundary_pairing_problem(const HexMesh& a, const HexMesh& b, double tolerance,
                                                   const std::string& a_name = "A", const std::string& b_name = "B");

/// An isomorphism from a's topology onto b's that fixes the boundary as paired above (in addition to
/// options.fixed_vertices), or nullopt when the boundaries do not pair or no such isomorphism exists.
/// Exact in the sense of find_isomorphism.
[[nodiscard]] std::optional<IsomorphismMap> find_isomorphism_fixing_boundary(const HexMesh& a, const HexMesh& b,
                                                                             double tolerance,
                                                                             IsomorphismOptions options = {});

}  // namespace hexdual
