// HexMesh: a hex mesh with geometry, the topology kernel plus a position per vertex and integer labels.
//
// Every vertex has a position (created with it) and a label (MEDIT's "ref", a Gmsh physical tag), every
// hex a label; labels default to 0, cost nothing until one is not 0, and survive compaction. Edits go through HexMesh so that the per-vertex
// and per-hex data always line up with the kernel's handles; read-only topology is topology().
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hexdual/topology/hex_topology.h"

namespace hexdual {

using Vec3 = Eigen::Vector3d;

class HexMesh {
 public:
  [[nodiscard]] const HexTopology& topology() const { return topology_; }

  // ---- geometry and labels ----------------------------------------------------------------------------
  [[nodiscard]] const Vec3& position(VertexHandle v) const { return positions_[v.index()]; }
  void set_position(VertexHandle v, const Vec3& p) { positions_[v.index()] = p; }
  [[nodiscard]] int vertex_label(VertexHandle v) const { return vertex_labels_.empty() ? 0 : vertex_labels_[v.index()]; }
  void set_vertex_label(VertexHandle v, int label);
  [[nodiscard]] int hex_label(HexHandle h) const { return hex_labels_.empty() ? 0 : hex_labels_[h.index()]; }
  void set_hex_label(HexHandle h, int label);
  /// Whether some vertex (hex) has a label other than 0.
  [[nodiscard]] bool has_vertex_labels() const { return !vertex_labels_.empty(); }
  [[nodiscard]] bool has_hex_labels() const { return !hex_labels_.empty(); }

  /// The 8 corner positions of h in VTK order.
  [[nodiscard]] std::array<Vec3, 8> hex_corners(HexHandle h) const;
  /// Mean of the corners of an edge, quad or hex.
  [[nodiscard]] Vec3 centroid(EdgeHandle e) const;
  [[nodiscard]] Vec3 centroid(QuadHandle q) const;
  [[nodiscard]] Vec3 centroid(HexHandle h) const;

  // ---- edits (see HexTopology for preconditions) ------------------------------------------------------
  VertexHandle add_vertex(const Vec3& position, int label = 0);
  EdgeHandle add_edge(VertexHandle a, VertexHandle b) { return topology_.add_edge(a, b); }
  QuadHandle add_quad(const std::array<VertexHandle, 4>& v, const std::array<EdgeHandle, 4>& e) {
    return topology_.add_quad(v, e);
  }
  HexHandle add_hex(const std::array<VertexHandle, 8>& v, const std::array<QuadHandle, 6>& q, int label = 0);
  void replace_hex_quad(HexHandle h, int face, QuadHandle q) { topology_.replace_hex_quad(h, face, q); }
  void delete_vertex(VertexHandle v) { topology_.delete_vertex(v); }
  void delete_edge(EdgeHandle e) { topology_.delete_edge(e); }
  void delete_quad(QuadHandle q) { topology_.delete_quad(q); }
  void delete_hex(HexHandle h) { topology_.delete_hex(h); }
  void reserve(std::size_t vertices, std::size_t edges, std::size_t quads, std::size_t hexes);
  CompactionMap compact();

  /// Bytes held by the kernel, the positions and the labels (capacity): for memory benchmarks.
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  HexTopology topology_;
  std::vector<Vec3> positions_;
  // Labels are stored only once some label is not 0 (most meshes have none): empty means all 0.
  std::vector<int> vertex_labels_;
  std::vector<int> hex_labels_;
};

}  // namespace hexdual
