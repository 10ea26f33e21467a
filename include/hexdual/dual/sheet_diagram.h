// SheetDiagram: one sheet of a hex mesh's dual drawn as a planar cell complex (paper, section 2.1, Figure 2).
//
// A sheet's diagram has a vertex per (hex, direction) the sheet crosses and per (boundary quad, edge pair)
// it meets, an edge per (quad, edge pair) it crosses, joining the diagram vertices on either side of the
// quad and labelled by the other sheet through that quad (the one the chord there also lies on), a boundary
// segment per boundary edge it contains, and a 2-cell per edge it contains, whose sides follow the edge's
// star. A hex the sheet crosses in two directions (a self-intersection) gives two vertices.
//
// build_sheet_diagram also lays the diagram out in the unit disk:
//   disk (1 boundary loop, Euler characteristic 1): the loop on the unit circle in its own order, the other
//       vertices by Tutte's barycentric embedding (each at the mean of its neighbours); planar for a
//       3-connected diagram.
//   closed (no boundary): the 2-cell with the most distinct vertices (the first such) on the circle, Tutte
//       for the rest; planar for a sphere whose diagram is 3-connected (the pillow sheet's octahedron).
//   annulus (2 boundary loops, Euler characteristic 0, orientable): the longer loop on the unit circle, the
//       other on a concentric inner circle (radius 1/4 to 1/2, by its share of the boundary vertices),
//       directed and turned so that the fewest 2-cells fold, then the least stretched. A vertex in between
//       takes its angle from Tutte's embedding and its radius from the harmonic function that is 0 on the
//       outer loop and 1 on the inner (Tutte alone pulls a narrow annulus's rings inside the hole). Where
//       that still folds a 2-cell (flaps along the outer loop), a periodic Tutte embedding replaces it if it
//       folds fewer: the angle harmonic on the annulus cut open from loop to loop, jumping one turn across
//       the cut (Gortler, Gotsman, Thurston 2006), the inner loop turned for the least shear, the radius
//       by the square root of that harmonic function. Marked layout_may_overlap if a 2-cell still comes
//       out folded or two edges cross.
//   several boundary loops otherwise: the longest loop (the first such) on the circle, Tutte for the rest.
// Anything else but a disk or a sphere cannot be drawn in the plane without crossings; such layouts are
// marked layout_may_overlap, and so is any layout in which two edges cross (has_crossing_edges: Tutte's
// embedding of a disk or sphere whose graph is not 3-connected can fold). If Tutte then puts two vertices on one point (the crossing vertices of a quarter-twisted
// ring's Moebius sheet all land at the centre), the vertices off the circle go evenly on the circle of radius
// 1/2 instead, in depth-first order along the edges between them (spread_inner_ring). Vertices Tutte cannot reach from the circle (never in a connected sheet) go to the
// centre. tutte_embedding is public for other graphs.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hexdual/dual/hex_dual.h"

namespace hexdual {

using Vec2 = Eigen::Vector2d;

enum class DiagramVertexKind : std::uint8_t { hex, boundary_quad };

struct DiagramVertex {
  DiagramVertexKind kind = DiagramVertexKind::hex;
  HexHandle hex;        ///< hex vertices: the hex crossed
  int direction = -1;   ///< hex vertices: the hex's edge direction crossed, 0 x (corners 0-1), 1 y (1-2), 2 z (0-4)
  QuadHandle quad;      ///< boundary vertices: the boundary quad met
  int edge_pair = -1;   ///< boundary vertices: 0 for the quad's edges {0, 2}, 1 for {1, 3}
};

/// Where the sheet crosses a quad: the chord through it, shared with the quad's other sheet.
struct DiagramEdge {
  int a = -1;              ///< diagram vertex on one side
  int b = -1;              ///< diagram vertex on the other side (a boundary vertex for a boundary quad)
  QuadHandle quad;
  int edge_pair = -1;      ///< 0 for the quad's edges {0, 2}, 1 for {1, 3}: the pair in this sheet
  SheetId crossing_sheet;  ///< the sheet of the quad's other edge pair (this sheet at a self-intersection)
  ChordId chord;
};

/// A boundary edge of the sheet: joins the two boundary vertices of the boundary quads at the edge.
struct BoundarySegment {
  int a = -1;
  int b = -1;
  EdgeHandle edge;
};

/// The 2-cell of one edge of the sheet: its sides in cyclic order (from HexTopology::edge_star).
struct DiagramFace {
  EdgeHandle edge;
  std::vector<int> vertices;  ///< cyclic
  std::vector<int> edges;     ///< diagram edges: edges[i] joins vertices[i] and vertices[i+1] (for a closed star)
  int boundary_segment = -1;  ///< for a boundary edge: the segment closing the cycle (last vertex to first)
};

enum class DiagramLayoutKind : std::uint8_t { disk, closed_outer_face, annulus, longest_boundary_loop };

struct SheetDiagram {
  SheetId sheet;
  std::vector<DiagramVertex> vertices;
  std::vector<DiagramEdge> edges;
  std::vector<BoundarySegment> boundary;
  std::vector<DiagramFace> faces;
  std::vector<std::vector<int>> boundary_loops;  ///< vertex cycles along the boundary segments
  bool orientable = true;          ///< as HexDual found it
  bool self_intersecting = false;  ///< as HexDual found it

  std::vector<Vec2> positions;     ///< by vertex, in the unit disk
  DiagramLayoutKind layout = DiagramLayoutKind::disk;
  std::vector<int> outer_cycle;    ///< the vertices placed on the circle, in order
  std::vector<int> inner_cycle;    ///< an annulus's other loop, placed on the inner circle (empty otherwise)
  double inner_radius = 0;         ///< the inner circle's radius (annulus)
  bool layout_may_overlap = false;
  bool spread_inner_ring = false;  ///< Tutte collapsed vertices; the free ones were put on a ring of radius 1/2

  [[nodiscard]] long long euler_characteristic() const {
    return static_cast<long long>(vertices.size()) - static_cast<long long>(edges.size() + boundary.size()) +
           static_cast<long long>(faces.size());
  }
  [[nodiscard]] std::size_t num_hex_vertices() const;
  [[nodiscard]] std::size_t num_boundary_vertices() const { return vertices.size() - num_hex_vertices(); }
  /// "disk", "sphere", "annulus", "Moebius band", "torus", ... or "surface (euler X, N loops)".
  [[nodiscard]] std::string topology_name() const;
};

/// The diagram of sheet `sheet` of `dual` (built from `topology`), laid out as described above. Throws
/// std::invalid_argument when the sheet names entities the topology does not have (require_sheet_of: a dual
/// not updated after an edit).
[[nodiscard]] SheetDiagram build_sheet_diagram(const HexTopology& topology, const HexDual& dual, SheetId sheet);

/// The diagrams of every sheet, by sheet id.
[[nodiscard]] std::vector<SheetDiagram> build_sheet_diagrams(const HexTopology& topology, const HexDual& dual);

/// Recomputes positions, layout, outer_cycle and layout_may_overlap from the diagram's cells.
void lay_out_sheet_diagram(SheetDiagram& diagram);

/// Whether two of the diagram's edges or boundary segments cross in its layout: properly, at a point inside
/// both (segments that share a vertex, or only touch, do not count). Expected O(E) with a grid of buckets.
[[nodiscard]] bool has_crossing_edges(const SheetDiagram& diagram);

struct GraphEdge {
  int a = -1;
  int b = -1;
};

/// Tutte's barycentric embedding: vertices with a fixed position keep it; every other vertex lands at the
/// mean of its neighbours (counted with multiplicity; loops ignored), solved as one sparse SPD system
/// (Eigen::SimplicialLDLT). A free component with no fixed vertex is pinned at the origin.
[[nodiscard]] std::vector<Vec2> tutte_embedding(int num_vertices, std::span<const GraphEdge> edges,
                                                std::span<const std::optional<Vec2>> fixed);

/// Positions on the unit circle for a cycle of n vertices, counter-clockwise from angle pi/2.
[[nodiscard]] std::vector<Vec2> points_on_unit_circle(std::size_t n);

/// The hex's 4 edges of local direction `direction` (0 x, 1 y, 2 z), in cyclic order around that axis:
/// reference edges 0, 2, 6, 4 for x; 1, 3, 7, 5 for y; 8, 9, 10, 11 for z.
[[nodiscard]] std::array<int, 4> reference_edges_in_direction(int direction);

/// The hex's 12 edges in reference order (hex_reference_element.h), read from its quads.
[[nodiscard]] std::array<EdgeHandle, 12> hex_edges(const HexTopology& topology, HexHandle h);

/// The local direction (0 x, 1 y, 2 z) of edge e in hex h, or -1 when e is not an edge of h.
[[nodiscard]] int direction_in_hex(const HexTopology& topology, HexHandle h, EdgeHandle e);

}  // namespace hexdual
