// DualComplex: the dual cell complex of a hex mesh, built on demand, with maps both ways.
//
// Dual vertices: one per live hex (numbered first, in hex handle order), then one per boundary quad (in
// quad handle order). Dual edges: one per live quad on at least one hex, in quad handle order, joining its
// two hexes' dual vertices, or for a boundary quad its hex's and its own. Dual 2-cells: one per live edge
// on at least one quad, in edge handle order: its dual edges in the cyclic order of HexTopology::edge_star
// (a cycle for an interior edge; a fan, open at the two boundary quads' dual vertices, for a boundary edge).
// Dual 3-cells: one per live vertex on at least one edge, in vertex handle order: its dual 2-cells, those of
// the edges at the vertex, sorted. Built in time linear in the mesh; holds flat arrays only.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hexdual/topology/hex_topology.h"

namespace hexdual {

struct DualVertexTag {};
struct DualEdgeTag {};
struct DualFaceTag {};
struct DualCellTag {};
using DualVertexId = Handle<DualVertexTag>;
using DualEdgeId = Handle<DualEdgeTag>;
using DualFaceId = Handle<DualFaceTag>;  ///< a dual 2-cell
using DualCellId = Handle<DualCellTag>;  ///< a dual 3-cell

class DualComplex {
 public:
  [[nodiscard]] static DualComplex build(const HexTopology& topology);

  [[nodiscard]] std::size_t num_vertices() const { return vertex_hex_.size() + vertex_quad_.size(); }
  [[nodiscard]] std::size_t num_edges() const { return edge_quad_.size(); }
  [[nodiscard]] std::size_t num_faces() const { return face_edge_.size(); }
  [[nodiscard]] std::size_t num_cells() const { return cell_vertex_.size(); }

  // ---- primal -> dual (invalid for a dead entity or one with no dual cell) -------------------------------
  [[nodiscard]] DualVertexId vertex_of(HexHandle h) const;
  [[nodiscard]] DualVertexId vertex_of_boundary_quad(QuadHandle q) const;
  [[nodiscard]] DualEdgeId edge_of(QuadHandle q) const;
  [[nodiscard]] DualFaceId face_of(EdgeHandle e) const;
  [[nodiscard]] DualCellId cell_of(VertexHandle v) const;

  // ---- dual -> primal -----------------------------------------------------------------------------------
  /// The hex of a hex's dual vertex; invalid for a boundary quad's.
  [[nodiscard]] HexHandle hex_of(DualVertexId v) const;
  /// The boundary quad of a boundary quad's dual vertex; invalid for a hex's.
  [[nodiscard]] QuadHandle boundary_quad_of(DualVertexId v) const;
  [[nodiscard]] QuadHandle quad_of(DualEdgeId d) const { return edge_quad_[d.index()]; }
  [[nodiscard]] EdgeHandle edge_of(DualFaceId f) const { return face_edge_[f.index()]; }
  [[nodiscard]] VertexHandle vertex_of(DualCellId c) const { return cell_vertex_[c.index()]; }

  // ---- incidences ---------------------------------------------------------------------------------------
  /// The two ends of a dual edge: the first hex's dual vertex, then the second hex's or the boundary quad's.
  [[nodiscard]] std::array<DualVertexId, 2> edge_vertices(DualEdgeId d) const { return edge_ends_[d.index()]; }
  /// The dual edges around a dual 2-cell, in cyclic order.
  [[nodiscard]] std::span<const DualEdgeId> face_edges(DualFaceId f) const {
    return {face_edges_.data() + face_start_[f.index()], face_start_[f.index() + 1] - face_start_[f.index()]};
  }
  /// A cycle (interior edge) or a fan (boundary edge).
  [[nodiscard]] bool face_closed(DualFaceId f) const { return face_closed_[f.index()] != 0; }
  /// The dual 2-cells of a dual 3-cell, sorted.
  [[nodiscard]] std::span<const DualFaceId> cell_faces(DualCellId c) const {
    return {cell_faces_.data() + cell_start_[c.index()], cell_start_[c.index() + 1] - cell_start_[c.index()]};
  }

 private:
  std::vector<HexHandle> vertex_hex_;
  std::vector<QuadHandle> vertex_quad_;
  std::vector<std::uint32_t> hex_vertex_;       // by hex index
  std::vector<std::uint32_t> quad_vertex_;      // by quad index: boundary quad's dual vertex
  std::vector<QuadHandle> edge_quad_;
  std::vector<std::array<DualVertexId, 2>> edge_ends_;
  std::vector<std::uint32_t> quad_edge_;        // by quad index
  std::vector<EdgeHandle> face_edge_;
  std::vector<std::uint32_t> edge_face_;        // by edge index
  std::vector<std::size_t> face_start_;
  std::vector<DualEdgeId> face_edges_;
  std::vector<std::uint8_t> face_closed_;
  std::vector<VertexHandle> cell_vertex_;
  std::vector<std::uint32_t> vertex_cell_;      // by vertex index
  std::vector<std::size_t> cell_start_;
  std::vector<DualFaceId> cell_faces_;
};

}  // namespace hexdual
