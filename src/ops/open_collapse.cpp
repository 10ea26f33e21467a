// Open-Collapse: plan the whole new local configuration, check it, then apply it (see open_collapse.h).
//
// Entities of the new configuration are named by tokens (old handle, copy): copy 1 is the duplicate that
// the open makes on side 1 of a split entity (a vertex or edge inside the patch, a patch quad, or anything
// that contains one and lies on side 1); copy 0 is everything else. The collapse then renames a token of
// the merged group B to the token of its reflection in A, keeping the copy. An old entity survives with its
// handle when its copy-0 token is in the new configuration with the same incidences.
#include "hexdual/ops/open_collapse.h"

#include "hexdual/ops/all_or_nothing.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <string>

#include "hexdual/ops/operation_error.h"
#include "flat_hash_map.h"
#include "hexdual/topology/hex_reference_element.h"
#include "../validate/union_find.h"

namespace hexdual {
namespace {

constexpr double split_displacement = 0.25;

[[noreturn]] void refuse(const std::string& precondition, const std::string& message) {
  throw OperationError("open-collapse", precondition, message);
}

std::string name(VertexHandle v) { return "vertex " + std::to_string(v.index()); }
std::string name(EdgeHandle e) { return "edge " + std::to_string(e.index()); }
std::string name(QuadHandle q) { return "quad " + std::to_string(q.index()); }
std::string name(HexHandle h) { return "hex " + std::to_string(h.index()); }

using Key = std::uint64_t;
Key key(std::uint32_t index, int copy) { return (Key{index} << 1) | static_cast<Key>(copy); }
std::uint32_t key_index(Key k) { return static_cast<std::uint32_t>(k >> 1); }
int key_copy(Key k) { return static_cast<int>(k & 1U); }

using validation::UnionFind;
using ops_detail::FlatHashMap;
using ops_detail::FlatHashSet;

template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// True when the n values are pairwise distinct.
template <class T, std::size_t N>
bool all_distinct(std::array<T, N> values) {
  std::sort(values.begin(), values.end());
  return std::adjacent_find(values.begin(), values.end()) == values.end();
}

bool is_boundary_edge(const HexTopology& t, EdgeHandle e) {
  for (QuadHandle q : t.quads_at_edge(e))
    if (t.is_boundary(q)) return true;
  return false;
}

bool is_boundary_vertex(const HexTopology& t, VertexHandle v) {
  for (EdgeHandle e : t.edges_at_vertex(v))
    if (is_boundary_edge(t, e)) return true;
  return false;
}

bool has_vertex(const HexTopology& t, QuadHandle q, VertexHandle v) {
  const auto cycle = t.quad_vertices(q);
  return std::find(cycle.begin(), cycle.end(), v) != cycle.end();
}

bool has_edge(const HexTopology& t, QuadHandle q, EdgeHandle e) { return t.local_edge(q, e) >= 0; }

// ---- the shape of a set of quads: discs -----------------------------------------------------------------

struct QuadSetShape {
  std::map<EdgeHandle, std::vector<QuadHandle>> quads_at_edge;
  std::map<VertexHandle, std::vector<QuadHandle>> quads_at_vertex;
};

QuadSetShape shape_of(const HexTopology& t, std::span<const QuadHandle> quads) {
  QuadSetShape shape;
  for (QuadHandle q : quads) {
    for (EdgeHandle e : t.quad_edges(q)) shape.quads_at_edge[e].push_back(q);
    for (VertexHandle v : t.quad_vertices(q)) shape.quads_at_vertex[v].push_back(q);
  }
  return shape;
}

bool quads_connected_around(const HexTopology& t, const std::vector<QuadHandle>& quads, VertexHandle at) {
  // Quads are joined when they share an edge that has `at` as an end (at invalid: any edge).
  UnionFind uf(quads.size());
  for (std::size_t i = 0; i < quads.size(); ++i)
    for (std::size_t j = i + 1; j < quads.size(); ++j)
      for (EdgeHandle e : t.quad_edges(quads[i])) {
        const auto ends = t.edge_vertices(e);
        const bool near = !at.is_valid() || ends[0] == at || ends[1] == at;
        if (near && has_edge(t, quads[j], e)) uf.unite(i, j);
      }
  for (std::size_t i = 1; i < quads.size(); ++i)
    if (uf.find(i) != uf.find(0)) return false;
  return true;
}

bool rim_is_one_cycle(const HexTopology& t, const QuadSetShape& shape) {
  std::map<VertexHandle, std::vector<VertexHandle>> neighbours;
  std::size_t rim_edges = 0;
  for (const auto& [e, qs] : shape.quads_at_edge) {
    if (qs.size() != 1) continue;
    const auto ends = t.edge_vertices(e);
    neighbours[ends[0]].push_back(ends[1]);
    neighbours[ends[1]].push_back(ends[0]);
    ++rim_edges;
  }
  if (neighbours.empty()) return false;
  for (const auto& [v, ns] : neighbours)
    if (ns.size() != 2) return false;
  std::set<VertexHandle> seen{neighbours.begin()->first};
  std::vector<VertexHandle> stack{neighbours.begin()->first};
  while (!stack.empty()) {
    const VertexHandle v = stack.back();
    stack.pop_back();
    for (VertexHandle n : neighbours[v])
      if (seen.insert(n).second) stack.push_back(n);
  }
  return seen.size() == neighbours.size() && rim_edges == neighbours.size();
}

// Why the quads do not form a disc (open-collapse.md, rule 2), or "" when they do.
std::string why_not_a_disc(const HexTopology& t, const std::vector<QuadHandle>& quads) {
  const QuadSetShape shape = shape_of(t, quads);
  for (const auto& [e, qs] : shape.quads_at_edge)
    if (qs.size() > 2) return name(e) + " lies on " + std::to_string(qs.size()) + " of them";
  if (!quads_connected_around(t, quads, VertexHandle())) return "they are not connected through shared edges";
  if (!rim_is_one_cycle(t, shape)) return "the edges on one of them (the rim) are not one cycle";
  for (const auto& [v, qs] : shape.quads_at_vertex)
    if (!quads_connected_around(t, qs, v)) return "the quads at " + name(v) + " form more than one fan";
  const auto chi = static_cast<long>(shape.quads_at_vertex.size()) - static_cast<long>(shape.quads_at_edge.size()) +
                   static_cast<long>(quads.size());
  if (chi != 1) return "V - E + F is " + std::to_string(chi) + ", not 1";
  return "";
}


// ---- the new configuration ------------------------------------------------------------------------------

struct NewEdge {
  Key a, b;  // vertex tokens
};
struct NewQuad {
  std::array<Key, 4> vertices;
  std::array<Key, 4> edges;
};
struct NewHex {
  HexHandle old;
  std::array<Key, 8> vertices;
  std::array<Key, 6> quads;
};

// A position map between two quads: corner i of the first goes to corner map[i] of the second.
using CornerMap = std::array<int, 4>;

class OpenCollapsePlan {
 public:
  OpenCollapsePlan(const HexMesh& mesh, const OpenCollapsePatch& patch) : mesh_(mesh), t_(mesh.topology()), patch_(patch) {
    check_handles();
    check_shapes();
    find_path();
    find_split_entities();
    find_reflection();
    gather_region();
    assign_sides();
    check_merges();
    build_new_configuration();
    decide_survivors();
    place_vertices();
  }

  TopologyChange apply(HexMesh& mesh) const;

 private:
  void check_handles();
  void check_shapes();
  void find_path();
  void check_path_is_simple();
  void find_split_entities();
  void find_reflection();
  void map_quad(QuadHandle b, QuadHandle a, const CornerMap& map, std::vector<std::pair<QuadHandle, QuadHandle>>& todo);
  CornerMap corner_map_fixing(QuadHandle b, int b_edge, QuadHandle a) const;
  QuadHandle neighbour_in_group(QuadHandle q, EdgeHandle e, int group) const;
  void gather_region();
  void assign_sides();
  std::size_t node_of(HexHandle h) const { return hex_index_.at(h); }
  std::array<std::size_t, 2> patch_quad_nodes(QuadHandle q) const;
  void check_merges();
  void build_new_configuration();
  Key define_edge(EdgeHandle e, int side);
  Key define_quad(QuadHandle q, int side);
  void check_hex_faces(const NewHex& hex) const;
  void decide_survivors();
  void check_nothing_dangles() const;
  void place_vertices();
  Vec3 split_offset(VertexHandle v) const;

  [[nodiscard]] bool split(VertexHandle v) const { return split_vertices_.contains(v); }
  /// is_boundary_vertex, remembered (each vertex is asked about several times).
  bool on_boundary(VertexHandle v) {
    const auto [known, fresh] = boundary_vertex_.try_emplace(v, 0);
    if (fresh) *known = is_boundary_vertex(t_, v) ? 1 : 0;
    return *known != 0;
  }
  [[nodiscard]] bool touched(EdgeHandle e) const {
    const auto ends = t_.edge_vertices(e);
    return split_edges_.contains(e) || split(ends[0]) || split(ends[1]);
  }
  [[nodiscard]] bool touched(QuadHandle q) const {
    return std::any_of(t_.quad_edges(q).begin(), t_.quad_edges(q).end(), [&](EdgeHandle e) { return touched(e); });
  }
  [[nodiscard]] bool in_patch(QuadHandle q) const { return group_.contains(q); }
  template <class H, class Map>
  static H image(H x, const Map& sigma) {
    const auto it = sigma.find(x);
    return it == sigma.end() ? x : it->second;
  }
  template <class H>
  static H image(H x, const FlatHashMap<H, H>& sigma) {
    const H* y = sigma.find(x);
    return y == nullptr ? x : *y;
  }
  [[nodiscard]] Key vertex_token(VertexHandle v, int side) const { return key(image(v, sigma_v_hashed_).index(), split(v) ? side : 0); }
  [[nodiscard]] Key edge_token(EdgeHandle e, int side) const { return key(image(e, sigma_e_hashed_).index(), touched(e) ? side : 0); }
  [[nodiscard]] Key quad_token(QuadHandle q, int side) const { return key(image(q, sigma_q_hashed_).index(), touched(q) ? side : 0); }

  const HexMesh& mesh_;
  const HexTopology& t_;
  const OpenCollapsePatch& patch_;

  FlatHashMap<QuadHandle, int> group_;  // 0: kept (A), 1: merged (B)
  std::vector<QuadHandle> all_quads_;
  QuadSetShape shape_;
  std::set<EdgeHandle> path_;
  FlatHashSet<VertexHandle> split_vertices_;  // (both inserted in handle order)
  FlatHashSet<EdgeHandle> split_edges_;
  std::map<VertexHandle, VertexHandle> sigma_v_, sigma_v_inverse_;
  std::map<EdgeHandle, EdgeHandle> sigma_e_;
  std::map<QuadHandle, QuadHandle> sigma_q_;
  // The reflection once found, for the many lookups that follow.
  FlatHashMap<VertexHandle, VertexHandle> sigma_v_hashed_;
  FlatHashMap<EdgeHandle, EdgeHandle> sigma_e_hashed_;
  FlatHashMap<QuadHandle, QuadHandle> sigma_q_hashed_;

  std::vector<HexHandle> region_hexes_;  // every hex that is re-created
  FlatHashMap<HexHandle, std::size_t> hex_index_;
  std::set<HexHandle> touched_hexes_;
  FlatHashMap<HexHandle, int> side_;
  std::map<QuadHandle, std::array<HexHandle, 2>> patch_quad_side_hex_;  // invalid: the outside

  FlatHashMap<Key, NewEdge> new_edges_;
  FlatHashMap<Key, NewQuad> new_quads_;
  std::vector<NewHex> new_hexes_;
  FlatHashSet<Key> new_vertices_;
  std::set<VertexHandle> deleted_vertices_;
  std::set<EdgeHandle> deleted_edges_;
  std::set<QuadHandle> deleted_quads_;
  FlatHashSet<Key> surviving_edges_, surviving_quads_;
  FlatHashMap<Key, Vec3> positions_;
  FlatHashMap<VertexHandle, char> boundary_vertex_;
};

// ---- the patch ------------------------------------------------------------------------------------------

void OpenCollapsePlan::check_handles() {
  if (patch_.kept.empty() || patch_.merged.empty()) refuse("empty-group", "both groups of the patch need a quad");
  for (int g = 0; g < 2; ++g)
    for (QuadHandle q : g == 0 ? patch_.kept : patch_.merged) {
      if (!t_.is_alive(q)) refuse("quad-exists", name(q) + " does not exist");
      if (!group_.try_emplace(q, g).second) refuse("quad-repeated", name(q) + " is listed twice in the patch");
      all_quads_.push_back(q);
      if (t_.num_quad_hexes(q) == 0) refuse("quad-on-no-hex", name(q) + " bounds no hex");
    }
  for (EdgeHandle e : patch_.path)
    if (!t_.is_alive(e)) refuse("edge-exists", name(e) + " does not exist");
  if (patch_.keep_side.is_valid() && !t_.is_alive(patch_.keep_side))
    refuse("hex-exists", name(patch_.keep_side) + " (keep_side) does not exist");
}

void OpenCollapsePlan::check_shapes() {
  if (const std::string why = why_not_a_disc(t_, all_quads_); !why.empty())
    refuse("patch-not-a-disc", "the patch's quads do not form a disc: " + why);
  if (const std::string why = why_not_a_disc(t_, patch_.kept); !why.empty())
    refuse("group-not-a-disc", "the kept quads do not form a disc: " + why);
  if (const std::string why = why_not_a_disc(t_, patch_.merged); !why.empty())
    refuse("group-not-a-disc", "the merged quads do not form a disc: " + why);
  if (patch_.kept.size() != patch_.merged.size())
    refuse("groups-not-equivalent", "the kept group has " + std::to_string(patch_.kept.size()) +
                                        " quads and the merged group " + std::to_string(patch_.merged.size()) +
                                        ": equivalent groups have as many");
  shape_ = shape_of(t_, all_quads_);
}

void OpenCollapsePlan::find_path() {
  for (const auto& [e, qs] : shape_.quads_at_edge)
    if (qs.size() == 2 && group_.at(qs[0]) != group_.at(qs[1])) path_.insert(e);
  if (path_.empty()) refuse("path-mismatch", "the two groups share no edge");
  if (!patch_.path.empty() && std::set<EdgeHandle>(patch_.path.begin(), patch_.path.end()) != path_)
    refuse("path-mismatch", "the given path is not the set of edges the two groups share");
  check_path_is_simple();
}

void OpenCollapsePlan::check_path_is_simple() {
  std::map<VertexHandle, int> degree;
  for (EdgeHandle e : path_)
    for (VertexHandle v : t_.edge_vertices(e)) ++degree[v];
  std::set<VertexHandle> rim;
  for (const auto& [e, qs] : shape_.quads_at_edge)
    if (qs.size() == 1)
      for (VertexHandle v : t_.edge_vertices(e)) rim.insert(v);
  int ends = 0;
  for (const auto& [v, d] : degree) {
    if (d > 2) refuse("path-not-rim-to-rim", "the path branches at " + name(v));
    const bool on_rim = rim.contains(v);
    if ((d == 1) != on_rim) refuse("path-not-rim-to-rim", name(v) + " is an end of the path off the rim or a rim vertex inside it");
    ends += d == 1;
  }
  if (ends != 2 || degree.size() != path_.size() + 1) refuse("path-not-rim-to-rim", "the path is not one simple path");
}

void OpenCollapsePlan::find_split_entities() {
  for (const auto& [e, qs] : shape_.quads_at_edge)
    if (qs.size() == 2) split_edges_.insert(e);
  std::set<VertexHandle> rim;
  for (const auto& [e, qs] : shape_.quads_at_edge)
    if (qs.size() == 1)
      for (VertexHandle v : t_.edge_vertices(e)) rim.insert(v);
  for (const auto& [v, qs] : shape_.quads_at_vertex)
    if (!rim.contains(v)) split_vertices_.insert(v);
}

// ---- the reflection across the path, found by walking from a path edge ---------------------------------

QuadHandle OpenCollapsePlan::neighbour_in_group(QuadHandle q, EdgeHandle e, int group) const {
  for (QuadHandle other : shape_.quads_at_edge.at(e))
    if (other != q && group_.at(other) == group) return other;
  return QuadHandle();
}

// The corner map from b to a that sends the ends of b's edge b_edge to the images already known in a.
CornerMap OpenCollapsePlan::corner_map_fixing(QuadHandle b, int b_edge, QuadHandle a) const {
  const auto bv = t_.quad_vertices(b);
  const auto av = t_.quad_vertices(a);
  auto position_in_a = [&](VertexHandle v) {
    const VertexHandle target = image(v, sigma_v_);
    for (int i = 0; i < 4; ++i)
      if (av[i] == target) return i;
    return -1;
  };
  const int p = position_in_a(bv[b_edge]);
  const int q = position_in_a(bv[(b_edge + 1) % 4]);
  const int direction = (q - p + 4) % 4;
  if (p < 0 || q < 0 || (direction != 1 && direction != 3))
    refuse("groups-not-equivalent", "the reflection does not carry " + name(b) + " onto " + name(a));
  CornerMap map;
  for (int k = 0; k < 4; ++k) map[(b_edge + k) % 4] = (p + k * direction) % 4;
  return map;
}

void OpenCollapsePlan::map_quad(QuadHandle b, QuadHandle a, const CornerMap& map,
                                std::vector<std::pair<QuadHandle, QuadHandle>>& todo) {
  const auto [it, fresh] = sigma_q_.emplace(b, a);
  if (!fresh) {
    if (it->second != a) refuse("groups-not-equivalent", name(b) + " would merge with two quads");
    return;
  }
  const auto bv = t_.quad_vertices(b);
  const auto av = t_.quad_vertices(a);
  for (int i = 0; i < 4; ++i) {
    const auto [vit, vfresh] = sigma_v_.emplace(bv[i], av[map[i]]);
    if (!vfresh && vit->second != av[map[i]]) refuse("groups-not-equivalent", name(bv[i]) + " would merge twice");
  }
  for (int i = 0; i < 4; ++i) {
    const int from = map[i], to = map[(i + 1) % 4];
    const int a_edge = (to == (from + 1) % 4) ? from : to;
    const EdgeHandle eb = t_.quad_edges(b)[i];
    const EdgeHandle ea = t_.quad_edges(a)[a_edge];
    const auto [eit, efresh] = sigma_e_.emplace(eb, ea);
    if (!efresh && eit->second != ea) refuse("groups-not-equivalent", name(eb) + " would merge twice");
    const QuadHandle nb = neighbour_in_group(b, eb, 1);
    const QuadHandle na = neighbour_in_group(a, ea, 0);
    if (nb.is_valid() != na.is_valid())
      refuse("groups-not-equivalent", "the reflection of " + name(b) + " across " + name(eb) + " leaves the kept group");
    if (nb.is_valid()) todo.emplace_back(nb, na);
  }
}

void OpenCollapsePlan::find_reflection() {
  const EdgeHandle start = *path_.begin();
  const auto& qs = shape_.quads_at_edge.at(start);
  const QuadHandle b0 = group_.at(qs[0]) == 1 ? qs[0] : qs[1];
  const QuadHandle a0 = group_.at(qs[0]) == 1 ? qs[1] : qs[0];
  for (VertexHandle v : t_.edge_vertices(start)) sigma_v_[v] = v;
  std::vector<std::pair<QuadHandle, QuadHandle>> todo;
  map_quad(b0, a0, corner_map_fixing(b0, t_.local_edge(b0, start), a0), todo);
  while (!todo.empty()) {
    const auto [b, a] = todo.back();
    todo.pop_back();
    if (sigma_q_.contains(b)) {
      if (sigma_q_.at(b) != a) refuse("groups-not-equivalent", name(b) + " would merge with two quads");
      continue;
    }
    int shared = -1;  // an edge of b whose image is an edge of a
    for (int i = 0; i < 4 && shared < 0; ++i) {
      const auto it = sigma_e_.find(t_.quad_edges(b)[i]);
      if (it != sigma_e_.end() && has_edge(t_, a, it->second)) shared = i;
    }
    map_quad(b, a, corner_map_fixing(b, shared, a), todo);
  }
  std::set<QuadHandle> images;
  for (const auto& [b, a] : sigma_q_) images.insert(a);
  if (sigma_q_.size() != patch_.merged.size() || images.size() != patch_.kept.size())
    refuse("groups-not-equivalent", "the reflection is not a one-to-one map of the merged group onto the kept group");
  std::set<VertexHandle> vertex_images;
  for (auto it = sigma_v_.begin(); it != sigma_v_.end();) {
    if (it->first == it->second) {
      it = sigma_v_.erase(it);
      continue;
    }
    if (!vertex_images.insert(it->second).second || shape_.quads_at_vertex.count(it->second) == 0)
      refuse("groups-not-equivalent", "two vertices would merge into " + name(it->second));
    sigma_v_inverse_[it->second] = it->first;
    ++it;
  }
  for (auto it = sigma_e_.begin(); it != sigma_e_.end();) it = it->first == it->second ? sigma_e_.erase(it) : std::next(it);
  for (EdgeHandle e : path_)
    for (VertexHandle v : t_.edge_vertices(e))
      if (sigma_v_.contains(v)) refuse("groups-not-equivalent", "the reflection moves the path's " + name(v));
  for (const auto& [b, a] : sigma_e_)
    if (path_.contains(b)) refuse("groups-not-equivalent", "the reflection moves the path's " + name(b));
  for (const auto& [b, a] : sigma_v_) sigma_v_hashed_.try_emplace(b, a);
  for (const auto& [b, a] : sigma_e_) sigma_e_hashed_.try_emplace(b, a);
  for (const auto& [b, a] : sigma_q_) sigma_q_hashed_.try_emplace(b, a);
}

// ---- the region and its two sides -------------------------------------------------------------------------

void OpenCollapsePlan::gather_region() {
  std::set<HexHandle> hexes;
  auto add_vertex_star = [&](VertexHandle v) {
    for (HexHandle h : t_.hexes_at_vertex(v)) hexes.insert(h);
  };
  auto add_edge_star = [&](EdgeHandle e) {
    for (QuadHandle q : t_.quads_at_edge(e))
      for (HexHandle h : t_.quad_hexes(q))
        if (h.is_valid()) hexes.insert(h);
  };
  for (VertexHandle v : split_vertices_) add_vertex_star(v);
  for (EdgeHandle e : split_edges_) add_edge_star(e);
  touched_hexes_ = hexes;
  for (const auto& [v, image_v] : sigma_v_) add_vertex_star(v);
  for (const auto& [e, image_e] : sigma_e_) add_edge_star(e);
  region_hexes_.assign(hexes.begin(), hexes.end());
  for (std::size_t i = 0; i < region_hexes_.size(); ++i) hex_index_[region_hexes_[i]] = i;
}

std::array<std::size_t, 2> OpenCollapsePlan::patch_quad_nodes(QuadHandle q) const {
  const std::size_t outside = region_hexes_.size();
  const auto hexes = t_.quad_hexes(q);
  return {node_of(hexes[0]), hexes[1].is_valid() ? node_of(hexes[1]) : outside};
}

void OpenCollapsePlan::assign_sides() {
  const std::size_t outside = region_hexes_.size();
  UnionFind uf(outside + 1);
  auto node_of_quad = [&](QuadHandle q, int i) {
    const HexHandle h = t_.quad_hexes(q)[i];
    return h.is_valid() ? node_of(h) : outside;
  };
  auto join_quads_at = [&](EdgeHandle e) {  // everything at an edge that is not split is on one side
    std::vector<QuadHandle> quads = t_.quads_at_edge(e).to_vector();
    if (quads.empty()) refuse("dangling-entity", name(e) + " at a split vertex bounds no quad");
    for (QuadHandle q : quads) {
      if (t_.num_quad_hexes(q) == 0) refuse("dangling-entity", name(q) + " at a split entity bounds no hex");
      uf.unite(node_of_quad(q, 0), node_of_quad(q, 1));
      uf.unite(node_of_quad(q, 0), node_of_quad(quads[0], 0));
    }
  };
  for (EdgeHandle e : split_edges_)
    for (QuadHandle q : t_.quads_at_edge(e))
      if (!in_patch(q)) {
        if (t_.num_quad_hexes(q) == 0) refuse("dangling-entity", name(q) + " at a split edge bounds no hex");
        uf.unite(node_of_quad(q, 0), node_of_quad(q, 1));
      }
  for (VertexHandle v : split_vertices_)
    for (EdgeHandle e : t_.edges_at_vertex(v))
      if (!shape_.quads_at_edge.contains(e)) join_quads_at(e);
  std::set<std::size_t> components;
  for (QuadHandle q : all_quads_) {
    const auto nodes = patch_quad_nodes(q);
    if (uf.find(nodes[0]) == uf.find(nodes[1]))
      refuse("cut-not-two-sided", "both sides of " + name(q) + " are connected around the patch");
    components.insert(uf.find(nodes[0]));
    components.insert(uf.find(nodes[1]));
  }
  if (components.size() != 2) refuse("cut-not-two-sided", "the patch does not cut its neighbourhood into two sides");
  for (HexHandle h : touched_hexes_)
    if (!components.contains(uf.find(node_of(h))))
      refuse("cut-not-two-sided", name(h) + " at a split entity is on neither side of the patch");
  // Side 0 keeps the original entities: the side of the outside, if the patch touches it.
  std::size_t side0 = uf.find(node_of(t_.quad_hexes(patch_.kept.front())[0]));
  if (patch_.keep_side.is_valid() && hex_index_.contains(patch_.keep_side)) side0 = uf.find(node_of(patch_.keep_side));
  if (components.contains(uf.find(outside))) side0 = uf.find(outside);
  for (HexHandle h : region_hexes_)
    side_[h] = touched_hexes_.contains(h) && uf.find(node_of(h)) != side0 ? 1 : 0;
  for (QuadHandle q : all_quads_) {
    const auto nodes = patch_quad_nodes(q);
    std::array<HexHandle, 2> by_side;
    for (std::size_t n : nodes)
      by_side[uf.find(n) == side0 ? 0 : 1] = n == outside ? HexHandle() : region_hexes_[n];
    if (!by_side[1].is_valid()) refuse("cut-not-two-sided", "the outside is on both sides of the patch");
    patch_quad_side_hex_[q] = by_side;
  }
}

void OpenCollapsePlan::check_merges() {
  for (const auto& [b, a] : sigma_q_) {
    const auto& hb = patch_quad_side_hex_.at(b);
    const auto& ha = patch_quad_side_hex_.at(a);
    if (t_.is_boundary(a) && t_.is_boundary(b))
      refuse("both-on-boundary", name(b) + " and " + name(a) + " are both on the boundary");
    for (int s = 0; s < 2; ++s)
      if (hb[s].is_valid() && hb[s] == ha[s])
        refuse("quads-share-a-hex", name(b) + " and " + name(a) + " are both faces of " + name(hb[s]));
  }
  for (const auto& [u, v] : sigma_v_)
    if (on_boundary(u) && on_boundary(v))
      refuse("boundary-merge", name(u) + " and " + name(v) + " are both on the boundary");
  for (const auto& [d, e] : sigma_e_)
    if (is_boundary_edge(t_, d) && is_boundary_edge(t_, e))
      refuse("boundary-merge", name(d) + " and " + name(e) + " are both on the boundary");
}

// ---- the new configuration, as tokens -----------------------------------------------------------------

Key OpenCollapsePlan::define_edge(EdgeHandle e, int side) {
  const Key token = edge_token(e, side);
  if (new_edges_.contains(token)) return token;
  const EdgeHandle rep(key_index(token));
  const auto ends = t_.edge_vertices(rep);
  const NewEdge edge{vertex_token(ends[0], key_copy(token)), vertex_token(ends[1], key_copy(token))};
  if (edge.a == edge.b) refuse("degenerate-result", "merging would collapse " + name(rep) + " to a point");
  new_edges_[token] = edge;
  new_vertices_.insert(edge.a);
  new_vertices_.insert(edge.b);
  return token;
}

Key OpenCollapsePlan::define_quad(QuadHandle q, int side) {
  const Key token = quad_token(q, side);
  if (new_quads_.contains(token)) return token;
  const QuadHandle rep(key_index(token));
  const int copy = key_copy(token);
  NewQuad quad;
  for (int i = 0; i < 4; ++i) {
    quad.vertices[i] = vertex_token(t_.quad_vertex(rep, i), copy);
    quad.edges[i] = define_edge(t_.quad_edges(rep)[i], copy);
  }
  if (!all_distinct(quad.vertices)) refuse("degenerate-result", "merging would give " + name(rep) + " a repeated vertex");
  new_quads_[token] = quad;
  return token;
}

void OpenCollapsePlan::check_hex_faces(const NewHex& hex) const {
  if (!all_distinct(hex.vertices) || !all_distinct(hex.quads))
    refuse("degenerate-result", "merging would give " + name(hex.old) + " a repeated vertex or quad");
  for (int f = 0; f < 6; ++f) {
    std::array<Key, 4> face;
    for (int i = 0; i < 4; ++i) face[i] = hex.vertices[reference_hex::face_corners[f][i]];
    const auto& cycle = new_quads_.at(hex.quads[f]).vertices;
    bool same = false;
    for (int r = 0; r < 4 && !same; ++r) {
      bool forward = true, backward = true;
      for (int i = 0; i < 4; ++i) {
        forward = forward && cycle[(r + i) % 4] == face[i];
        backward = backward && cycle[(r + 4 - i) % 4] == face[i];
      }
      same = forward || backward;
    }
    if (!same) refuse("groups-not-equivalent", "the merged face " + std::to_string(f) + " of " + name(hex.old) + " does not fit");
  }
}

void OpenCollapsePlan::build_new_configuration() {
  for (HexHandle h : region_hexes_) {
    const int side = side_.at(h);
    NewHex hex{h, {}, {}};
    for (int i = 0; i < 8; ++i) hex.vertices[i] = vertex_token(t_.hex_vertices(h)[i], side);
    for (int f = 0; f < 6; ++f) hex.quads[f] = define_quad(t_.hex_quads(h)[f], side);
    for (Key v : hex.vertices) new_vertices_.insert(v);
    check_hex_faces(hex);
    new_hexes_.push_back(hex);
  }
}

void OpenCollapsePlan::decide_survivors() {
  std::vector<QuadHandle> old_quads;
  std::vector<EdgeHandle> old_edges;
  for (HexHandle h : region_hexes_)
    for (QuadHandle q : t_.hex_quads(h)) {
      old_quads.push_back(q);
      for (EdgeHandle e : t_.quad_edges(q)) old_edges.push_back(e);
    }
  sort_unique(old_quads);
  sort_unique(old_edges);
  for (EdgeHandle e : old_edges) {
    const NewEdge* edge = new_edges_.find(key(e.index(), 0));
    const auto ends = t_.edge_vertices(e);
    const bool same = edge != nullptr && !sigma_e_hashed_.contains(e) && edge->a == key(ends[0].index(), 0) &&
                      edge->b == key(ends[1].index(), 0);
    if (same) surviving_edges_.insert(key(e.index(), 0));
    else deleted_edges_.insert(e);
  }
  for (QuadHandle q : old_quads) {
    const NewQuad* quad = new_quads_.find(key(q.index(), 0));
    bool same = quad != nullptr && !sigma_q_hashed_.contains(q);
    for (int i = 0; i < 4 && same; ++i)
      same = quad->edges[i] == key(t_.quad_edges(q)[i].index(), 0) && surviving_edges_.contains(quad->edges[i]);
    if (same) surviving_quads_.insert(key(q.index(), 0));
    else deleted_quads_.insert(q);
  }
  for (const auto& [u, v] : sigma_v_) deleted_vertices_.insert(u);
  check_nothing_dangles();
  FlatHashMap<Key, int> hexes_on;
  for (Key q : surviving_quads_)
    for (HexHandle h : t_.quad_hexes(QuadHandle(key_index(q))))
      if (h.is_valid() && !hex_index_.contains(h)) ++hexes_on[q];
  for (const NewHex& hex : new_hexes_)
    for (Key q : hex.quads)
      if (++hexes_on[q] > 2) refuse("degenerate-result", "a merged quad would bound three hexes");
}

void OpenCollapsePlan::check_nothing_dangles() const {
  for (QuadHandle q : deleted_quads_)
    for (HexHandle h : t_.quad_hexes(q))
      if (h.is_valid() && !hex_index_.contains(h)) refuse("dangling-entity", name(q) + " is also on " + name(h));
  for (EdgeHandle e : deleted_edges_)
    for (QuadHandle q : t_.quads_at_edge(e))
      if (!deleted_quads_.contains(q)) refuse("dangling-entity", name(q) + " hangs on the changed " + name(e));
  for (VertexHandle v : deleted_vertices_)
    for (EdgeHandle e : t_.edges_at_vertex(v))
      if (!deleted_edges_.contains(e)) refuse("dangling-entity", name(e) + " hangs on the merged " + name(v));
}

// ---- geometry -------------------------------------------------------------------------------------------

Vec3 OpenCollapsePlan::split_offset(VertexHandle v) const {
  const VertexHandle preimage = image(v, sigma_v_inverse_);
  Vec3 sum = Vec3::Zero();
  int count = 0;
  for (QuadHandle q : all_quads_) {
    if (!has_vertex(t_, q, v) && !has_vertex(t_, q, preimage)) continue;
    sum += mesh_.centroid(patch_quad_side_hex_.at(q)[1]) - mesh_.centroid(q);
    ++count;
  }
  return count > 0 ? Vec3(sum / count) : Vec3::Zero();
}

void OpenCollapsePlan::place_vertices() {
  for (Key token : new_vertices_) {
    const VertexHandle v(key_index(token));
    const auto inverse = sigma_v_inverse_.find(v);
    const bool boundary = on_boundary(v);
    Vec3 base = mesh_.position(v);
    bool fixed = boundary;
    if (inverse != sigma_v_inverse_.end() && !boundary) {
      const VertexHandle u = inverse->second;
      fixed = on_boundary(u);
      base = fixed ? mesh_.position(u) : Vec3(0.5 * (mesh_.position(u) + mesh_.position(v)));
    }
    if (split(v)) {
      const Vec3 offset = split_displacement * split_offset(v);
      if (key_copy(token) == 1) base += offset;
      else if (!fixed) base -= offset;
    }
    positions_.try_emplace(token, base);
  }
}

// ---- applying the plan ----------------------------------------------------------------------------------

TopologyChange OpenCollapsePlan::apply(HexMesh& mesh) const {
  TopologyChange change;
  std::vector<int> labels;
  for (HexHandle h : region_hexes_) labels.push_back(mesh.hex_label(h));
  for (HexHandle h : region_hexes_) mesh.delete_hex(h);
  for (QuadHandle q : deleted_quads_) mesh.delete_quad(q);
  for (EdgeHandle e : deleted_edges_) mesh.delete_edge(e);
  for (VertexHandle v : deleted_vertices_) mesh.delete_vertex(v);
  change.deleted_hexes = region_hexes_;
  change.deleted_quads.assign(deleted_quads_.begin(), deleted_quads_.end());
  change.deleted_edges.assign(deleted_edges_.begin(), deleted_edges_.end());
  change.deleted_vertices.assign(deleted_vertices_.begin(), deleted_vertices_.end());

  FlatHashMap<Key, VertexHandle> vertices;
  for (Key token : new_vertices_.sorted_keys()) {
    const VertexHandle old(key_index(token));
    if (key_copy(token) == 0) {
      vertices[token] = old;
      mesh.set_position(old, positions_.at(token));
    } else {
      vertices[token] = mesh.add_vertex(positions_.at(token), mesh.vertex_label(old));
      change.created_vertices.push_back(vertices[token]);
    }
  }
  FlatHashMap<Key, EdgeHandle> edges;
  for (Key token : new_edges_.sorted_keys()) {
    const NewEdge& edge = new_edges_.at(token);
    if (surviving_edges_.contains(token)) {
      edges[token] = EdgeHandle(key_index(token));
      continue;
    }
    edges[token] = mesh.add_edge(vertices.at(edge.a), vertices.at(edge.b));
    change.created_edges.push_back(edges[token]);
  }
  FlatHashMap<Key, QuadHandle> quads;
  for (Key token : new_quads_.sorted_keys()) {
    const NewQuad& quad = new_quads_.at(token);
    if (surviving_quads_.contains(token)) {
      quads[token] = QuadHandle(key_index(token));
      continue;
    }
    std::array<VertexHandle, 4> cycle;
    std::array<EdgeHandle, 4> sides;
    for (int i = 0; i < 4; ++i) {
      cycle[i] = vertices.at(quad.vertices[i]);
      sides[i] = edges.at(quad.edges[i]);
    }
    quads[token] = mesh.add_quad(cycle, sides);
    change.created_quads.push_back(quads[token]);
  }
  for (std::size_t i = 0; i < new_hexes_.size(); ++i) {
    std::array<VertexHandle, 8> corners;
    std::array<QuadHandle, 6> faces;
    for (int c = 0; c < 8; ++c) corners[c] = vertices.at(new_hexes_[i].vertices[c]);
    for (int f = 0; f < 6; ++f) faces[f] = quads.at(new_hexes_[i].quads[f]);
    change.created_hexes.push_back(mesh.add_hex(corners, faces, labels[i]));
    change.replaced_hexes.emplace_back(region_hexes_[i], change.created_hexes.back());
  }
  return change;
}

// ---- the two-quad form ------------------------------------------------------------------------------------

std::vector<EdgeHandle> consecutive_shared_edges(const HexTopology& t, QuadHandle q1, QuadHandle q2) {
  std::array<bool, 4> shared{};
  int k = 0;
  for (int i = 0; i < 4; ++i) k += shared[i] = has_edge(t, q2, t.quad_edges(q1)[i]);
  if (k == 0) refuse("no-shared-edge", name(q1) + " and " + name(q2) + " share no edge");
  if (k == 4) refuse("quads-share-all-edges", name(q1) + " and " + name(q2) + " share all four edges");
  int runs = 0;
  for (int i = 0; i < 4; ++i) runs += shared[i] && !shared[(i + 3) % 4];
  if (runs != 1) refuse("shared-edges-not-consecutive", name(q1) + " and " + name(q2) + " share edges that are not consecutive");
  std::vector<EdgeHandle> path;
  for (int i = 0; i < 4; ++i)
    if (shared[i]) path.push_back(t.quad_edges(q1)[i]);
  return path;
}

}  // namespace

OpenCollapsePatch open_collapse_two_quad_patch(const HexMesh& mesh, QuadHandle q1, QuadHandle q2) {
  const HexTopology& t = mesh.topology();
  for (QuadHandle q : {q1, q2})
    if (!t.is_alive(q)) refuse("quad-exists", name(q) + " does not exist");
  if (q1 == q2) refuse("same-quad", name(q1) + " is given twice");
  std::vector<EdgeHandle> path = consecutive_shared_edges(t, q1, q2);
  for (HexHandle h : t.quad_hexes(q1))
    if (h.is_valid() && t.local_face(h, q2) >= 0)
      refuse("quads-share-a-hex", name(q1) + " and " + name(q2) + " are both faces of " + name(h));
  if (t.is_boundary(q1) && t.is_boundary(q2))
    refuse("both-on-boundary", name(q1) + " and " + name(q2) + " are both on the boundary");
  return OpenCollapsePatch{{q1}, {q2}, std::move(path), HexHandle()};
}

void check_open_collapse_patch(const HexMesh& mesh, const OpenCollapsePatch& patch) {
  const OpenCollapsePlan plan(mesh, patch);
}

TopologyChange open_collapse_patch(HexMesh& mesh, const OpenCollapsePatch& patch) {
  const OpenCollapsePlan plan(mesh, patch);
  return all_or_nothing(mesh, [&] { return plan.apply(mesh); });
}

void check_open_collapse(const HexMesh& mesh, QuadHandle q1, QuadHandle q2) {
  check_open_collapse_patch(mesh, open_collapse_two_quad_patch(mesh, q1, q2));
}

TopologyChange open_collapse(HexMesh& mesh, QuadHandle q1, QuadHandle q2) {
  return open_collapse_patch(mesh, open_collapse_two_quad_patch(mesh, q1, q2));
}

}  // namespace hexdual
