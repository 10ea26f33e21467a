#include "hexdual/topology/hex_topology.h"

#include <algorithm>
#include <string>

#include "hexdual/topology/hex_reference_element.h"
#include "hexdual/topology/huge_pages.h"
#include "hexdual/topology/make_room.h"

namespace hexdual {

namespace {

std::string name(VertexHandle v) { return "vertex " + std::to_string(v.index()); }
std::string name(EdgeHandle e) { return "edge " + std::to_string(e.index()); }
std::string name(QuadHandle q) { return "quad " + std::to_string(q.index()); }
std::string name(HexHandle h) { return "hex " + std::to_string(h.index()); }

template <class H>
void require_alive(const HexTopology& t, H h, const char* what) {
  if (!t.is_alive(h)) throw TopologyError(std::string(what) + ": " + name(h) + " does not exist");
}

}  // namespace

bool same_cycle(std::span<const VertexHandle, 4> quad, const std::array<VertexHandle, 4>& cycle) {
  for (int shift = 0; shift < 4; ++shift) {
    bool forward = true;
    bool backward = true;
    for (int i = 0; i < 4; ++i) {
      forward = forward && quad[(shift + i) % 4] == cycle[i];
      backward = backward && quad[(shift + 4 - i) % 4] == cycle[i];
    }
    if (forward || backward) return true;
  }
  return false;
}

std::array<VertexHandle, 4> hex_face_vertices(const HexTopology& topology, HexHandle h, int face) {
  const auto corners = topology.hex_vertices(h);
  std::array<VertexHandle, 4> result;
  for (int i = 0; i < 4; ++i) result[i] = corners[reference_hex::face_corners[face][i]];
  return result;
}

namespace {

// +1 when h's outward cycle of face q runs the same way as q's own vertex cycle, -1 when it runs back, 0
// when they are not on the same vertices.
int direction_in(const HexTopology& t, HexHandle h, QuadHandle q) {
  const std::array<VertexHandle, 4> outward = hex_face_vertices(t, h, t.local_face(h, q));
  const auto cycle = t.quad_vertices(q);
  for (int i = 0; i < 4; ++i)
    if (cycle[i] == outward[0]) return cycle[(i + 1) % 4] == outward[1] ? 1 : -1;
  return 0;
}

}  // namespace

bool hexes_oriented_alike(const HexTopology& topology, QuadHandle q) {
  const auto hexes = topology.quad_hexes(q);
  if (!hexes[0].is_valid() || !hexes[1].is_valid()) return true;
  const int first = direction_in(topology, hexes[0], q);
  const int second = direction_in(topology, hexes[1], q);
  return first == 0 || second == 0 || first != second;
}

void HexTopology::reserve(std::size_t vertices, std::size_t edges, std::size_t quads, std::size_t hexes) {
  reserve_with_huge_pages(vertex_alive_, vertices);
  reserve_with_huge_pages(vertex_first_edge_slot_, vertices);
  reserve_with_huge_pages(edge_vertices_, 2 * edges);
  reserve_with_huge_pages(edge_next_slot_, 2 * edges);
  reserve_with_huge_pages(edge_first_quad_slot_, edges);
  reserve_with_huge_pages(quad_reversed_, quads);
  reserve_with_huge_pages(quad_edges_, 4 * quads);
  reserve_with_huge_pages(quad_next_slot_, 4 * quads);
  reserve_with_huge_pages(quad_hexes_, 2 * quads);
  reserve_with_huge_pages(hex_vertices_, 8 * hexes);
  reserve_with_huge_pages(hex_quads_, 6 * hexes);
}

void HexTopology::release_deleted_tail(const Capacities& floor) {
  std::uint32_t v = vertex_capacity();
  while (v > floor.vertices && !is_alive(VertexHandle(v - 1))) --v;
  vertex_alive_.resize(v);
  vertex_first_edge_slot_.resize(v);
  std::uint32_t e = edge_capacity();
  while (e > floor.edges && !is_alive(EdgeHandle(e - 1))) --e;
  edge_vertices_.resize(2 * std::size_t{e});
  edge_next_slot_.resize(2 * std::size_t{e});
  edge_first_quad_slot_.resize(e);
  std::uint32_t q = quad_capacity();
  while (q > floor.quads && !is_alive(QuadHandle(q - 1))) --q;
  quad_reversed_.resize(q);
  quad_edges_.resize(4 * std::size_t{q});
  quad_next_slot_.resize(4 * std::size_t{q});
  quad_hexes_.resize(2 * std::size_t{q});
  std::uint32_t h = hex_capacity();
  while (h > floor.hexes && !is_alive(HexHandle(h - 1))) --h;
  hex_vertices_.resize(8 * std::size_t{h});
  hex_quads_.resize(6 * std::size_t{h});
}

// A quad's hexes are kept sorted by handle, so that its state depends only on which hexes it has (an undo
// that brings hexes back in another order restores it exactly).
void HexTopology::attach_hex_to_quad(QuadHandle q, HexHandle h) {
  HexHandle* slots = &quad_hexes_[2 * std::size_t{q.index()}];
  (slots[0].is_valid() ? slots[1] : slots[0]) = h;
  if (slots[1].is_valid() && slots[1] < slots[0]) std::swap(slots[0], slots[1]);
}

// ---- intrusive lists ----------------------------------------------------------------------------------

void HexTopology::link_edge_to_vertex(EdgeHandle e, int end) {
  const std::uint32_t slot = 2 * e.index() + end;
  const VertexHandle v = edge_vertices_[slot];
  edge_next_slot_[slot] = vertex_first_edge_slot_[v.index()];
  vertex_first_edge_slot_[v.index()] = slot;
}

void HexTopology::unlink_edge_from_vertex(EdgeHandle e, int end) {
  const std::uint32_t slot = 2 * e.index() + end;
  std::uint32_t* link = &vertex_first_edge_slot_[edge_vertices_[slot].index()];
  while (*link != slot) link = &edge_next_slot_[*link];
  *link = edge_next_slot_[slot];
}

void HexTopology::link_quad_to_edge(QuadHandle q, int side) {
  const std::uint32_t slot = 4 * q.index() + side;
  const EdgeHandle e = quad_edges_[slot];
  quad_next_slot_[slot] = edge_first_quad_slot_[e.index()];
  edge_first_quad_slot_[e.index()] = slot;
}

void HexTopology::unlink_quad_from_edge(QuadHandle q, int side) {
  const std::uint32_t slot = 4 * q.index() + side;
  std::uint32_t* link = &edge_first_quad_slot_[quad_edges_[slot].index()];
  while (*link != slot) link = &quad_next_slot_[*link];
  *link = quad_next_slot_[slot];
}

// ---- creation -----------------------------------------------------------------------------------------

// Each creation is: check the arguments, make room for the entity at the end (add) or find its tombstone
// (revive), then fill the slot and link it into the upward lists.

void HexTopology::check_new_edge(VertexHandle a, VertexHandle b, const char* what) const {
  require_alive(*this, a, what);
  require_alive(*this, b, what);
  if (a == b) throw TopologyError(std::string(what) + ": both ends are " + name(a));
}

void HexTopology::check_new_quad(const std::array<VertexHandle, 4>& vertices, const std::array<EdgeHandle, 4>& edges,
                                 const char* what) const {
  for (int i = 0; i < 4; ++i) {
    require_alive(*this, vertices[i], what);
    require_alive(*this, edges[i], what);
    for (int j = 0; j < i; ++j)
      if (vertices[i] == vertices[j]) throw TopologyError(std::string(what) + ": " + name(vertices[i]) + " is repeated");
    const auto ends = edge_vertices(edges[i]);
    const VertexHandle a = vertices[i];
    const VertexHandle b = vertices[(i + 1) % 4];
    if (!((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a)))
      throw TopologyError(std::string(what) + ": " + name(edges[i]) + " does not join " + name(a) + " and " + name(b));
  }
}

void HexTopology::check_new_hex(const std::array<VertexHandle, 8>& vertices, const std::array<QuadHandle, 6>& quads,
                                const char* what) const {
  for (int i = 0; i < 8; ++i) {
    require_alive(*this, vertices[i], what);
    for (int j = 0; j < i; ++j)
      if (vertices[i] == vertices[j]) throw TopologyError(std::string(what) + ": " + name(vertices[i]) + " is repeated");
  }
  for (int f = 0; f < 6; ++f) {
    require_alive(*this, quads[f], what);
    for (int g = 0; g < f; ++g)
      if (quads[f] == quads[g]) throw TopologyError(std::string(what) + ": " + name(quads[f]) + " is on two faces");
    if (num_quad_hexes(quads[f]) == 2)
      throw TopologyError(std::string(what) + ": " + name(quads[f]) + " already has 2 hexes");
    std::array<VertexHandle, 4> face;
    for (int i = 0; i < 4; ++i) face[i] = vertices[reference_hex::face_corners[f][i]];
    if (!same_cycle(quad_vertices(quads[f]), face))
      throw TopologyError(std::string(what) + ": " + name(quads[f]) + " does not match local face " + std::to_string(f));
  }
}

template <class H>
void HexTopology::check_revivable(H h, const char* what) const {
  if (!h.is_valid() || is_alive(h) || h.index() >= capacity_of(h))
    throw TopologyError(std::string(what) + ": " + name(h) + " is not a deleted entity");
}

std::uint32_t HexTopology::capacity_of(VertexHandle) const { return vertex_capacity(); }
std::uint32_t HexTopology::capacity_of(EdgeHandle) const { return edge_capacity(); }
std::uint32_t HexTopology::capacity_of(QuadHandle) const { return quad_capacity(); }
std::uint32_t HexTopology::capacity_of(HexHandle) const { return hex_capacity(); }

void HexTopology::fill_edge(EdgeHandle e, VertexHandle a, VertexHandle b) {
  edge_vertices_[2 * std::size_t{e.index()}] = a;
  edge_vertices_[2 * std::size_t{e.index()} + 1] = b;
  edge_first_quad_slot_[e.index()] = no_slot;
  link_edge_to_vertex(e, 0);
  link_edge_to_vertex(e, 1);
  ++live_edges_;
}

void HexTopology::fill_quad(QuadHandle q, const std::array<VertexHandle, 4>& vertices,
                            const std::array<EdgeHandle, 4>& edges) {
  std::uint8_t reversed = 0;
  for (int i = 0; i < 4; ++i) {
    quad_edges_[4 * std::size_t{q.index()} + static_cast<std::size_t>(i)] = edges[i];
    if (edge_vertices(edges[i])[0] != vertices[i]) reversed |= static_cast<std::uint8_t>(1U << i);
  }
  quad_reversed_[q.index()] = reversed;
  quad_hexes_[2 * std::size_t{q.index()}] = HexHandle();
  quad_hexes_[2 * std::size_t{q.index()} + 1] = HexHandle();
  for (int i = 0; i < 4; ++i) link_quad_to_edge(q, i);
  ++live_quads_;
}

void HexTopology::fill_hex(HexHandle h, const std::array<VertexHandle, 8>& vertices,
                           const std::array<QuadHandle, 6>& quads) {
  std::copy(vertices.begin(), vertices.end(), hex_vertices_.begin() + 8 * std::ptrdiff_t{h.index()});
  std::copy(quads.begin(), quads.end(), hex_quads_.begin() + 6 * std::ptrdiff_t{h.index()});
  for (QuadHandle q : quads) attach_hex_to_quad(q, h);
  ++live_hexes_;
}

VertexHandle HexTopology::add_vertex() {
  make_room(vertex_alive_, 1);  // every allocation before the first change: all-or-nothing
  make_room(vertex_first_edge_slot_, 1);
  vertex_alive_.push_back(1);
  vertex_first_edge_slot_.push_back(no_slot);
  ++live_vertices_;
  return VertexHandle(vertex_capacity() - 1);
}

EdgeHandle HexTopology::add_edge(VertexHandle a, VertexHandle b) {
  check_new_edge(a, b, "add_edge");
  return add_edge_unchecked(a, b);
}

QuadHandle HexTopology::add_quad(const std::array<VertexHandle, 4>& vertices, const std::array<EdgeHandle, 4>& edges) {
  check_new_quad(vertices, edges, "add_quad");
  return add_quad_unchecked(vertices, edges);
}

HexHandle HexTopology::add_hex(const std::array<VertexHandle, 8>& vertices, const std::array<QuadHandle, 6>& quads) {
  check_new_hex(vertices, quads, "add_hex");
  return add_hex_unchecked(vertices, quads);
}

EdgeHandle HexTopology::add_edge_unchecked(VertexHandle a, VertexHandle b) {
  const EdgeHandle e(edge_capacity());
  make_room(edge_vertices_, 2);
  make_room(edge_next_slot_, 2);
  make_room(edge_first_quad_slot_, 1);
  edge_vertices_.resize(edge_vertices_.size() + 2);
  edge_next_slot_.resize(edge_next_slot_.size() + 2, no_slot);
  edge_first_quad_slot_.push_back(no_slot);
  fill_edge(e, a, b);
  return e;
}

QuadHandle HexTopology::add_quad_unchecked(const std::array<VertexHandle, 4>& vertices,
                                           const std::array<EdgeHandle, 4>& edges) {
  const QuadHandle q(quad_capacity());
  make_room(quad_edges_, 4);
  make_room(quad_next_slot_, 4);
  make_room(quad_reversed_, 1);
  make_room(quad_hexes_, 2);
  quad_edges_.resize(quad_edges_.size() + 4);
  quad_next_slot_.resize(quad_next_slot_.size() + 4, no_slot);
  quad_reversed_.push_back(0);
  quad_hexes_.resize(quad_hexes_.size() + 2);
  fill_quad(q, vertices, edges);
  return q;
}

HexHandle HexTopology::add_hex_unchecked(const std::array<VertexHandle, 8>& vertices,
                                         const std::array<QuadHandle, 6>& quads) {
  const HexHandle h(hex_capacity());
  make_room(hex_vertices_, 8);
  make_room(hex_quads_, 6);
  hex_vertices_.resize(hex_vertices_.size() + 8);
  hex_quads_.resize(hex_quads_.size() + 6);
  fill_hex(h, vertices, quads);
  return h;
}

void HexTopology::revive_vertex(VertexHandle v) {
  check_revivable(v, "revive_vertex");
  vertex_alive_[v.index()] = 1;
  vertex_first_edge_slot_[v.index()] = no_slot;
  ++live_vertices_;
}

void HexTopology::revive_edge(EdgeHandle e, VertexHandle a, VertexHandle b) {
  check_revivable(e, "revive_edge");
  check_new_edge(a, b, "revive_edge");
  fill_edge(e, a, b);
}

void HexTopology::revive_quad(QuadHandle q, const std::array<VertexHandle, 4>& vertices,
                              const std::array<EdgeHandle, 4>& edges) {
  check_revivable(q, "revive_quad");
  check_new_quad(vertices, edges, "revive_quad");
  fill_quad(q, vertices, edges);
}

void HexTopology::revive_hex(HexHandle h, const std::array<VertexHandle, 8>& vertices,
                             const std::array<QuadHandle, 6>& quads) {
  check_revivable(h, "revive_hex");
  check_new_hex(vertices, quads, "revive_hex");
  fill_hex(h, vertices, quads);
}

void HexTopology::replace_hex_quad(HexHandle h, int face, QuadHandle q) {
  require_alive(*this, h, "replace_hex_quad");
  require_alive(*this, q, "replace_hex_quad");
  if (face < 0 || face >= 6) throw TopologyError("replace_hex_quad: local face " + std::to_string(face) + " does not exist");
  const QuadHandle old = hex_quads(h)[face];
  if (old == q) return;
  if (local_face(h, q) >= 0) throw TopologyError("replace_hex_quad: " + name(q) + " is already a face of " + name(h));
  if (num_quad_hexes(q) == 2) throw TopologyError("replace_hex_quad: " + name(q) + " already has 2 hexes");
  if (!same_cycle(quad_vertices(q), hex_face_vertices(*this, h, face)))
    throw TopologyError("replace_hex_quad: " + name(q) + " does not match local face " + std::to_string(face) +
                        " of " + name(h));
  HexHandle* old_slots = &quad_hexes_[2 * std::size_t{old.index()}];
  if (old_slots[0] == h) old_slots[0] = old_slots[1];
  old_slots[1] = HexHandle();
  attach_hex_to_quad(q, h);
  hex_quads_[6 * std::size_t{h.index()} + static_cast<std::size_t>(face)] = q;
}

// ---- deletion -----------------------------------------------------------------------------------------

void HexTopology::delete_hex(HexHandle h) {
  require_alive(*this, h, "delete_hex");
  for (QuadHandle q : hex_quads(h)) {
    HexHandle* slots = &quad_hexes_[2 * std::size_t{q.index()}];
    if (slots[0] == h) slots[0] = slots[1];
    slots[1] = HexHandle();
  }
  std::fill_n(hex_vertices_.begin() + 8 * std::ptrdiff_t{h.index()}, 8, VertexHandle());
  std::fill_n(hex_quads_.begin() + 6 * std::ptrdiff_t{h.index()}, 6, QuadHandle());
  --live_hexes_;
}

void HexTopology::delete_quad(QuadHandle q) {
  require_alive(*this, q, "delete_quad");
  if (num_quad_hexes(q) > 0)
    throw TopologyError("delete_quad: " + name(q) + " is still a face of " + name(quad_hexes(q)[0]));
  for (int i = 0; i < 4; ++i) unlink_quad_from_edge(q, i);
  quad_reversed_[q.index()] = 0;
  std::fill_n(quad_edges_.begin() + 4 * std::ptrdiff_t{q.index()}, 4, EdgeHandle());
  --live_quads_;
}

void HexTopology::delete_edge(EdgeHandle e) {
  require_alive(*this, e, "delete_edge");
  if (edge_first_quad_slot_[e.index()] != no_slot)
    throw TopologyError("delete_edge: " + name(e) + " is still a side of " +
                        name(QuadHandle(edge_first_quad_slot_[e.index()] / 4)));
  unlink_edge_from_vertex(e, 0);
  unlink_edge_from_vertex(e, 1);
  edge_vertices_[2 * std::size_t{e.index()}] = VertexHandle();
  edge_vertices_[2 * std::size_t{e.index()} + 1] = VertexHandle();
  --live_edges_;
}

void HexTopology::delete_vertex(VertexHandle v) {
  require_alive(*this, v, "delete_vertex");
  if (vertex_first_edge_slot_[v.index()] != no_slot)
    throw TopologyError("delete_vertex: " + name(v) + " is still an end of " +
                        name(EdgeHandle(vertex_first_edge_slot_[v.index()] / 2)));
  vertex_alive_[v.index()] = 0;
  --live_vertices_;
}

// ---- compaction ---------------------------------------------------------------------------------------

namespace {

template <class H, class Range>
std::vector<H> dense_numbering(const Range& live, std::uint32_t capacity) {
  std::vector<H> map(capacity);
  std::uint32_t next = 0;
  for (H h : live) map[h.index()] = H(next++);
  return map;
}

}  // namespace

CompactionMap HexTopology::compact() {
  CompactionMap map;
  map.vertices = dense_numbering<VertexHandle>(vertices(), vertex_capacity());
  map.edges = dense_numbering<EdgeHandle>(edges(), edge_capacity());
  map.quads = dense_numbering<QuadHandle>(quads(), quad_capacity());
  map.hexes = dense_numbering<HexHandle>(hexes(), hex_capacity());

  HexTopology dense;
  dense.reserve(num_vertices(), num_edges(), num_quads(), num_hexes());
  for ([[maybe_unused]] VertexHandle v : vertices()) dense.add_vertex();
  for (EdgeHandle e : edges()) {
    const auto ends = edge_vertices(e);
    dense.add_edge(map.vertices[ends[0].index()], map.vertices[ends[1].index()]);
  }
  for (QuadHandle q : quads()) {
    std::array<VertexHandle, 4> qv;
    std::array<EdgeHandle, 4> qe;
    for (int i = 0; i < 4; ++i) {
      qv[i] = map.vertices[quad_vertices(q)[i].index()];
      qe[i] = map.edges[quad_edges(q)[i].index()];
    }
    dense.add_quad(qv, qe);
  }
  for (HexHandle h : hexes()) {
    std::array<VertexHandle, 8> hv;
    std::array<QuadHandle, 6> hq;
    for (int i = 0; i < 8; ++i) hv[i] = map.vertices[hex_vertices(h)[i].index()];
    for (int f = 0; f < 6; ++f) hq[f] = map.quads[hex_quads(h)[f].index()];
    dense.add_hex(hv, hq);
  }
  *this = std::move(dense);
  return map;
}

// ---- incidences ---------------------------------------------------------------------------------------

std::size_t HexTopology::edge_valence(EdgeHandle e) const {
  std::size_t count = 0;
  for (std::uint32_t slot = edge_first_quad_slot_[e.index()]; slot != no_slot; slot = quad_next_slot_[slot]) ++count;
  return count;
}

std::vector<HexHandle> HexTopology::hexes_at_vertex(VertexHandle v) const {
  std::vector<HexHandle> result;
  for (EdgeHandle e : edges_at_vertex(v))
    for (std::uint32_t slot = edge_first_quad_slot_[e.index()]; slot != no_slot; slot = quad_next_slot_[slot])
      for (HexHandle h : quad_hexes(QuadHandle(slot / 4)))
        if (h.is_valid()) result.push_back(h);
  std::sort(result.begin(), result.end());
  result.erase(std::unique(result.begin(), result.end()), result.end());
  return result;
}

HexHandle HexTopology::other_hex(QuadHandle q, HexHandle h) const {
  const auto hexes = quad_hexes(q);
  if (hexes[0] == h) return hexes[1];
  if (hexes[1] == h) return hexes[0];
  return HexHandle();
}

int HexTopology::local_face(HexHandle h, QuadHandle q) const {
  const auto faces = hex_quads(h);
  for (int f = 0; f < 6; ++f)
    if (faces[f] == q) return f;
  return -1;
}

int HexTopology::local_edge(QuadHandle q, EdgeHandle e) const {
  const auto sides = quad_edges(q);
  for (int i = 0; i < 4; ++i)
    if (sides[i] == e) return i;
  return -1;
}

EdgeHandle HexTopology::opposite_edge(QuadHandle q, EdgeHandle e) const {
  const int i = local_edge(q, e);
  return i < 0 ? EdgeHandle() : quad_edges(q)[(i + 2) % 4];
}

QuadHandle HexTopology::opposite_quad(HexHandle h, QuadHandle q) const {
  const int f = local_face(h, q);
  return f < 0 ? QuadHandle() : hex_quads(h)[reference_hex::opposite_face(f)];
}

QuadHandle HexTopology::other_quad_at_edge(HexHandle h, QuadHandle q, EdgeHandle e) const {
  for (QuadHandle face : hex_quads(h))
    if (face != q && local_edge(face, e) >= 0) return face;
  return QuadHandle();
}

EdgeStar HexTopology::edge_star(EdgeHandle e) const {
  EdgeStar star;
  edge_star(e, star);
  return star;
}

void HexTopology::edge_star(EdgeHandle e, EdgeStar& star) const {
  star.quads.clear();
  star.hexes.clear();
  star.closed = false;
  star.complete = true;
  const QuadsAtEdge all = quads_at_edge(e);
  if (all.empty()) return;
  // Start a fan at one of its ends, so that a boundary edge is walked from boundary quad to boundary quad.
  QuadHandle start = *all.begin();
  bool at_an_end = false;
  std::size_t count = 0;
  for (QuadHandle q : all) {
    ++count;
    if (!at_an_end && num_quad_hexes(q) < 2) {
      start = q;
      at_an_end = true;
    }
  }
  QuadHandle current = start;
  HexHandle came_through;
  while (true) {
    star.quads.push_back(current);
    const auto hexes = quad_hexes(current);
    const HexHandle next_hex = hexes[0] != came_through ? hexes[0] : hexes[1];
    if (!next_hex.is_valid()) break;
    const QuadHandle next = other_quad_at_edge(next_hex, current, e);
    if (!next.is_valid()) break;
    star.hexes.push_back(next_hex);
    if (next == start) {
      star.closed = true;
      break;
    }
    if (std::find(star.quads.begin(), star.quads.end(), next) != star.quads.end()) break;
    came_through = next_hex;
    current = next;
  }
  star.complete = star.quads.size() == count;
}

std::vector<QuadHandle> HexTopology::boundary_quads() const {
  std::vector<QuadHandle> result;
  for (QuadHandle q : quads())
    if (is_boundary(q)) result.push_back(q);
  return result;
}

std::size_t HexTopology::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type); };
  return bytes(vertex_alive_) + bytes(vertex_first_edge_slot_) + bytes(edge_vertices_) + bytes(edge_next_slot_) +
         bytes(edge_first_quad_slot_) + bytes(quad_reversed_) + bytes(quad_edges_) + bytes(quad_next_slot_) +
         bytes(quad_hexes_) + bytes(hex_vertices_) + bytes(hex_quads_);
}

}  // namespace hexdual
