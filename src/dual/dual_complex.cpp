#include "hexdual/dual/dual_complex.h"

#include <algorithm>

namespace hexdual {

namespace {

constexpr std::uint32_t none = Handle<VertexTag>::invalid_index;

template <class H>
H at(const std::vector<std::uint32_t>& map, std::uint32_t index) {
  return index < map.size() && map[index] != none ? H(map[index]) : H();
}

}  // namespace

DualComplex DualComplex::build(const HexTopology& t) {
  DualComplex d;
  d.hex_vertex_.assign(t.hex_capacity(), none);
  for (HexHandle h : t.hexes()) {
    d.hex_vertex_[h.index()] = static_cast<std::uint32_t>(d.vertex_hex_.size());
    d.vertex_hex_.push_back(h);
  }
  d.quad_vertex_.assign(t.quad_capacity(), none);
  d.quad_edge_.assign(t.quad_capacity(), none);
  for (QuadHandle q : t.quads()) {
    const auto hexes = t.quad_hexes(q);
    if (!hexes[0].is_valid()) continue;
    if (!hexes[1].is_valid()) {
      d.quad_vertex_[q.index()] = static_cast<std::uint32_t>(d.vertex_hex_.size() + d.vertex_quad_.size());
      d.vertex_quad_.push_back(q);
    }
    d.quad_edge_[q.index()] = static_cast<std::uint32_t>(d.edge_quad_.size());
    d.edge_quad_.push_back(q);
    const DualVertexId first(d.hex_vertex_[hexes[0].index()]);
    const DualVertexId second(hexes[1].is_valid() ? d.hex_vertex_[hexes[1].index()] : d.quad_vertex_[q.index()]);
    d.edge_ends_.push_back({first, second});
  }
  d.edge_face_.assign(t.edge_capacity(), none);
  d.face_start_.push_back(0);
  for (EdgeHandle e : t.edges()) {
    const EdgeStar star = t.edge_star(e);
    if (star.quads.empty()) continue;
    d.edge_face_[e.index()] = static_cast<std::uint32_t>(d.face_edge_.size());
    d.face_edge_.push_back(e);
    for (QuadHandle q : star.quads) d.face_edges_.push_back(DualEdgeId(d.quad_edge_[q.index()]));
    d.face_closed_.push_back(star.closed ? 1 : 0);
    d.face_start_.push_back(d.face_edges_.size());
  }
  d.vertex_cell_.assign(t.vertex_capacity(), none);
  d.cell_start_.push_back(0);
  for (VertexHandle v : t.vertices()) {
    std::vector<DualFaceId> faces;
    for (EdgeHandle e : t.edges_at_vertex(v))
      if (d.edge_face_[e.index()] != none) faces.push_back(DualFaceId(d.edge_face_[e.index()]));
    if (faces.empty()) continue;
    std::sort(faces.begin(), faces.end());
    d.vertex_cell_[v.index()] = static_cast<std::uint32_t>(d.cell_vertex_.size());
    d.cell_vertex_.push_back(v);
    d.cell_faces_.insert(d.cell_faces_.end(), faces.begin(), faces.end());
    d.cell_start_.push_back(d.cell_faces_.size());
  }
  return d;
}

DualVertexId DualComplex::vertex_of(HexHandle h) const { return at<DualVertexId>(hex_vertex_, h.index()); }
DualVertexId DualComplex::vertex_of_boundary_quad(QuadHandle q) const { return at<DualVertexId>(quad_vertex_, q.index()); }
DualEdgeId DualComplex::edge_of(QuadHandle q) const { return at<DualEdgeId>(quad_edge_, q.index()); }
DualFaceId DualComplex::face_of(EdgeHandle e) const { return at<DualFaceId>(edge_face_, e.index()); }
DualCellId DualComplex::cell_of(VertexHandle v) const { return at<DualCellId>(vertex_cell_, v.index()); }

HexHandle DualComplex::hex_of(DualVertexId v) const {
  return v.index() < vertex_hex_.size() ? vertex_hex_[v.index()] : HexHandle();
}

QuadHandle DualComplex::boundary_quad_of(DualVertexId v) const {
  return v.index() < vertex_hex_.size() ? QuadHandle() : vertex_quad_[v.index() - vertex_hex_.size()];
}

}  // namespace hexdual
