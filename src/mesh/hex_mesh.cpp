#include "hexdual/mesh/hex_mesh.h"

namespace hexdual {

std::array<Vec3, 8> HexMesh::hex_corners(HexHandle h) const {
  std::array<Vec3, 8> corners;
  const auto v = topology_.hex_vertices(h);
  for (int i = 0; i < 8; ++i) corners[i] = positions_[v[i].index()];
  return corners;
}

Vec3 HexMesh::centroid(EdgeHandle e) const {
  const auto v = topology_.edge_vertices(e);
  return 0.5 * (position(v[0]) + position(v[1]));
}

Vec3 HexMesh::centroid(QuadHandle q) const {
  Vec3 sum = Vec3::Zero();
  for (VertexHandle v : topology_.quad_vertices(q)) sum += position(v);
  return sum / 4.0;
}

Vec3 HexMesh::centroid(HexHandle h) const {
  Vec3 sum = Vec3::Zero();
  for (VertexHandle v : topology_.hex_vertices(h)) sum += position(v);
  return sum / 8.0;
}

namespace {

// Sets labels[index] = label, allocating the (all-zero) label array on the first label that is not 0.
void store_label(std::vector<int>& labels, std::size_t index, std::size_t capacity, int label) {
  if (labels.empty() && label == 0) return;
  if (labels.size() < capacity) labels.resize(capacity, 0);
  labels[index] = label;
}

}  // namespace

void HexMesh::set_vertex_label(VertexHandle v, int label) {
  store_label(vertex_labels_, v.index(), topology_.vertex_capacity(), label);
}

void HexMesh::set_hex_label(HexHandle h, int label) {
  store_label(hex_labels_, h.index(), topology_.hex_capacity(), label);
}

VertexHandle HexMesh::add_vertex(const Vec3& position, int label) {
  const VertexHandle v = topology_.add_vertex();
  positions_.push_back(position);
  if (!vertex_labels_.empty()) vertex_labels_.push_back(0);
  set_vertex_label(v, label);
  return v;
}

HexHandle HexMesh::add_hex(const std::array<VertexHandle, 8>& v, const std::array<QuadHandle, 6>& q, int label) {
  const HexHandle h = topology_.add_hex(v, q);
  if (!hex_labels_.empty()) hex_labels_.push_back(0);
  set_hex_label(h, label);
  return h;
}

void HexMesh::reserve(std::size_t vertices, std::size_t edges, std::size_t quads, std::size_t hexes) {
  topology_.reserve(vertices, edges, quads, hexes);
  positions_.reserve(vertices);
}

CompactionMap HexMesh::compact() {
  const std::vector<Vec3> old_positions = std::move(positions_);
  const std::vector<int> old_vertex_labels = std::move(vertex_labels_);
  const std::vector<int> old_hex_labels = std::move(hex_labels_);
  CompactionMap map = topology_.compact();
  positions_.assign(topology_.num_vertices(), Vec3::Zero());
  if (!old_vertex_labels.empty()) vertex_labels_.assign(topology_.num_vertices(), 0);
  if (!old_hex_labels.empty()) hex_labels_.assign(topology_.num_hexes(), 0);
  for (std::size_t i = 0; i < map.vertices.size(); ++i) {
    if (!map.vertices[i].is_valid()) continue;
    positions_[map.vertices[i].index()] = old_positions[i];
    if (!old_vertex_labels.empty()) vertex_labels_[map.vertices[i].index()] = old_vertex_labels[i];
  }
  for (std::size_t i = 0; i < map.hexes.size(); ++i)
    if (map.hexes[i].is_valid() && !old_hex_labels.empty()) hex_labels_[map.hexes[i].index()] = old_hex_labels[i];
  return map;
}

std::size_t HexMesh::memory_bytes() const {
  return topology_.memory_bytes() + positions_.capacity() * sizeof(Vec3) +
         (vertex_labels_.capacity() + hex_labels_.capacity()) * sizeof(int);
}

}  // namespace hexdual
