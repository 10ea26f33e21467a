#include "hexdual/ops/face_shrink.h"

#include <algorithm>
#include <string>

#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/local_build.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {

namespace {

constexpr const char* fs = "face-shrink";
constexpr const char* fs_inverse = "face-shrink-inverse";

std::string quad_name(QuadHandle q) { return "quad " + std::to_string(q.index()); }
std::string hex_name(HexHandle h) { return "hex " + std::to_string(h.index()); }
std::string vertex_name(VertexHandle v) { return "vertex " + std::to_string(v.index()); }

template <class H, std::size_t N>
bool contains(const std::array<H, N>& list, H x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

template <class Range, class H>
bool contains_in(const Range& list, H x) {
  return std::find(list.begin(), list.end(), x) != list.end();
}

// The corner of hex h (given as `frame`, its corners with some face at the bottom) that lies across that
// face's vertex v, i.e. the top corner above v.
VertexHandle above(const std::array<VertexHandle, 8>& frame, VertexHandle v) {
  for (int i = 0; i < 4; ++i)
    if (frame[i] == v) return frame[4 + i];
  return VertexHandle();
}

template <class Span>
void append_edges(const HexTopology& t, Span quads, std::vector<EdgeHandle>& edges) {
  for (QuadHandle q : quads)
    for (EdgeHandle e : t.quad_edges(q))
      if (!contains_in(edges, e)) edges.push_back(e);
}

std::vector<QuadHandle> quads_except(const HexTopology& t, HexHandle h, QuadHandle except) {
  std::vector<QuadHandle> quads;
  for (QuadHandle q : t.hex_quads(h))
    if (q != except) quads.push_back(q);
  return quads;
}

// The configuration FS works on: F seen from inside H as (u0..u3), H's corners above them, K's below.
struct ShrinkSite {
  HexHandle h, k;
  std::array<VertexHandle, 8> h_frame;  // F at the bottom, H's far face on top
  std::array<VertexHandle, 4> bottom;   // K's vertex across F from each u_i
};

ShrinkSite shrink_site(const HexMesh& mesh, QuadHandle f) {
  const HexTopology& t = mesh.topology();
  if (!t.is_alive(f)) throw OperationError(fs, "quad-exists", quad_name(f) + " does not exist");
  if (t.num_quad_hexes(f) != 2)
    throw OperationError(fs, "quad-interior", quad_name(f) + " is not between two hexes");
  ShrinkSite site;
  site.h = t.quad_hexes(f)[0];
  site.k = t.quad_hexes(f)[1];
  for (QuadHandle q : t.hex_quads(site.h))
    if (q != f && t.local_face(site.k, q) >= 0)
      throw OperationError(fs, "hexes-share-only-the-quad",
                           hex_name(site.h) + " and " + hex_name(site.k) + " share " + quad_name(q) + " besides " +
                               quad_name(f));
  site.h_frame = ops_detail::corners_on_face(t, site.h, t.local_face(site.h, f));
  const auto k_frame = ops_detail::corners_on_face(t, site.k, t.local_face(site.k, f));
  for (int i = 0; i < 4; ++i) {
    site.bottom[i] = above(k_frame, site.h_frame[i]);
    for (int j = 4; j < 8; ++j)
      if (site.h_frame[j] == site.bottom[i])
        throw OperationError(fs, "hexes-share-only-the-quad",
                             hex_name(site.h) + " and " + hex_name(site.k) + " share " + vertex_name(site.bottom[i]) +
                                 " outside " + quad_name(f));
  }
  return site;
}

}  // namespace

void check_face_shrink(const HexMesh& mesh, QuadHandle f) { (void)shrink_site(mesh, f); }

static TopologyChange face_shrink_edits(HexMesh& mesh, QuadHandle f) {
  const ShrinkSite site = shrink_site(mesh, f);
  const HexTopology& t = mesh.topology();
  TopologyChange change;
  const auto& u = site.h_frame;  // u[0..3] = F, u[4..7] = H's corners above them
  const auto& w = site.bottom;   // K's corners below them

  Vec3 centroid = Vec3::Zero();
  for (int i = 0; i < 4; ++i) centroid += mesh.position(u[i]) / 4.0;
  std::array<VertexHandle, 4> s;  // a*, b*, c*, d*
  for (int i = 0; i < 4; ++i) {
    s[i] = mesh.add_vertex(0.5 * (mesh.position(u[i]) + centroid));
    change.created_vertices.push_back(s[i]);
  }
  std::vector<EdgeHandle> edges;
  append_edges(t, t.hex_quads(site.h), edges);
  append_edges(t, t.hex_quads(site.k), edges);
  for (int i = 0; i < 4; ++i) {
    edges.push_back(ops_detail::add_edge_recorded(mesh, change, s[i], s[(i + 1) % 4]));
    edges.push_back(ops_detail::add_edge_recorded(mesh, change, u[4 + i], s[i]));
    edges.push_back(ops_detail::add_edge_recorded(mesh, change, w[i], s[i]));
  }
  const QuadHandle inner = ops_detail::add_quad_on(mesh, change, edges, s);
  std::vector<QuadHandle> h_candidates = quads_except(t, site.h, f);
  std::vector<QuadHandle> k_candidates = quads_except(t, site.k, f);
  std::vector<QuadHandle> ring_candidates = h_candidates;
  ring_candidates.insert(ring_candidates.end(), k_candidates.begin(), k_candidates.end());
  std::vector<QuadHandle> h_new{inner};
  std::vector<QuadHandle> k_new{inner};
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    const QuadHandle h_side = ops_detail::add_quad_on(mesh, change, edges, {s[i], s[j], u[4 + j], u[4 + i]});
    const QuadHandle k_side = ops_detail::add_quad_on(mesh, change, edges, {s[i], s[j], w[j], w[i]});
    const QuadHandle cap = ops_detail::add_quad_on(mesh, change, edges, {u[i], u[4 + i], s[i], w[i]});
    h_new.push_back(h_side);
    k_new.push_back(k_side);
    ring_candidates.insert(ring_candidates.end(), {h_side, k_side, cap});
  }
  // H' and K': H and K with F's corners replaced by the inner ones; their far faces stay.
  const QuadHandle h_far = t.opposite_quad(site.h, f);
  const QuadHandle k_far = t.opposite_quad(site.k, f);
  h_new.push_back(h_far);
  k_new.push_back(k_far);
  auto shrunk = [&](HexHandle hex) {
    std::array<VertexHandle, 8> corners;
    const auto old = t.hex_vertices(hex);
    for (int c = 0; c < 8; ++c) {
      corners[c] = old[c];
      for (int i = 0; i < 4; ++i)
        if (old[c] == u[i]) corners[c] = s[i];
    }
    return corners;
  };
  const std::array<VertexHandle, 8> h_corners = shrunk(site.h);
  const std::array<VertexHandle, 8> k_corners = shrunk(site.k);
  const int h_label = mesh.hex_label(site.h);
  const int k_label = mesh.hex_label(site.k);
  mesh.delete_hex(site.h);
  mesh.delete_hex(site.k);
  change.deleted_hexes = {site.h, site.k};
  change.created_hexes.push_back(mesh.add_hex(h_corners, ops_detail::quads_of_hex(t, h_new, h_corners), h_label));
  change.created_hexes.push_back(mesh.add_hex(k_corners, ops_detail::quads_of_hex(t, k_new, k_corners), k_label));
  change.replaced_hexes = {{site.h, change.created_hexes[0]}, {site.k, change.created_hexes[1]}};
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    // The ring hex on F's edge u_i u_j, positively oriented (see docs/design.md, operations).
    const std::array<VertexHandle, 8> ring{u[i], u[4 + i], u[4 + j], u[j], w[i], s[i], s[j], w[j]};
    change.created_hexes.push_back(mesh.add_hex(ring, ops_detail::quads_of_hex(t, ring_candidates, ring), h_label));
  }
  mesh.delete_quad(f);
  change.deleted_quads.push_back(f);
  return change;
}

// ---- the inverse ----------------------------------------------------------------------------------------

namespace {

// The ring FS leaves around inner quad F*, with every precondition of its removal checked.
struct ShrunkSite {
  HexHandle h, k;                       // H' and K'
  std::array<VertexHandle, 8> h_frame;  // F* at the bottom of H'
  std::array<VertexHandle, 4> bottom;   // K's corners below F*
  std::array<HexHandle, 4> ring;        // ring[i] on F*'s edge s_i s_{i+1}
  std::array<VertexHandle, 4> outer;    // a, b, c, d: F's corners, recovered from the ring
  std::vector<QuadHandle> doomed_quads;
  std::vector<EdgeHandle> doomed_edges;
  std::vector<QuadHandle> kept_quads;   // the ring hexes' faces that stay: H's and K's old sides
  std::vector<EdgeHandle> kept_edges;   // their edges, F's among them
  std::array<VertexHandle, 8> h_corners, k_corners;  // H and K, restored
};

// H' or K' with the inner corners put back where F's were.
std::array<VertexHandle, 8> restored_corners(const HexTopology& t, HexHandle hex, const std::array<VertexHandle, 8>& s,
                                             const std::array<VertexHandle, 4>& a) {
  std::array<VertexHandle, 8> corners;
  const auto old = t.hex_vertices(hex);
  for (int c = 0; c < 8; ++c) {
    corners[c] = old[c];
    for (int i = 0; i < 4; ++i)
      if (old[c] == s[i]) corners[c] = a[i];
  }
  return corners;
}

// Every face of the restored hex but the one on F is one of `quads`, or its far face.
bool faces_available(const HexTopology& t, const std::vector<QuadHandle>& quads, QuadHandle far,
                     const std::array<VertexHandle, 8>& corners, const std::array<VertexHandle, 4>& f) {
  std::vector<QuadHandle> candidates = quads;
  candidates.push_back(far);
  for (int face = 0; face < 6; ++face) {
    std::array<VertexHandle, 4> cycle;
    for (int i = 0; i < 4; ++i) cycle[i] = corners[reference_hex::face_corners[face][i]];
    if (same_cycle(std::span<const VertexHandle, 4>(f), cycle)) continue;
    if (!ops_detail::quad_on_face(t, candidates, corners, face).is_valid()) return false;
  }
  return true;
}

template <std::size_t N>
std::vector<VertexHandle> corners_shared(const std::span<const VertexHandle, N> a,
                                         const std::span<const VertexHandle, N> b) {
  std::vector<VertexHandle> shared;
  for (VertexHandle v : a)
    if (contains_in(b, v)) shared.push_back(v);
  return shared;
}

HexHandle ring_hex_at(const HexTopology& t, EdgeHandle e, HexHandle h, HexHandle k, QuadHandle inner) {
  const EdgeStar star = t.edge_star(e);
  if (!star.closed || !star.complete || star.hexes.size() != 3)
    throw OperationError(fs_inverse, "edge-valence-three",
                         "edge " + std::to_string(e.index()) + " of " + quad_name(inner) +
                             " does not have exactly 3 hexes around it");
  for (HexHandle r : star.hexes)
    if (r != h && r != k) return r;
  throw OperationError(fs_inverse, "ring-hex", "edge " + std::to_string(e.index()) + " has no ring hex");
}

ShrunkSite shrunk_site(const HexMesh& mesh, QuadHandle inner) {
  const HexTopology& t = mesh.topology();
  if (!t.is_alive(inner)) throw OperationError(fs_inverse, "quad-exists", quad_name(inner) + " does not exist");
  if (t.num_quad_hexes(inner) != 2)
    throw OperationError(fs_inverse, "quad-interior", quad_name(inner) + " is not between two hexes");
  ShrunkSite site;
  site.h = t.quad_hexes(inner)[0];
  site.k = t.quad_hexes(inner)[1];
  site.h_frame = ops_detail::corners_on_face(t, site.h, t.local_face(site.h, inner));
  const auto k_frame = ops_detail::corners_on_face(t, site.k, t.local_face(site.k, inner));
  const auto& s = site.h_frame;
  for (int i = 0; i < 4; ++i) {
    site.bottom[i] = above(k_frame, s[i]);
    const int j = (i + 1) % 4;
    const EdgeHandle side = ops_detail::edge_joining(t, t.quad_edges(inner), s[i], s[j]);
    site.ring[i] = ring_hex_at(t, side, site.h, site.k, inner);
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < i; ++j)
      if (site.ring[i] == site.ring[j])
        throw OperationError(fs_inverse, "four-ring-hexes", hex_name(site.ring[i]) + " is on two edges of " +
                                                                quad_name(inner));
  for (int i = 0; i < 4; ++i) {
    const int before = (i + 3) % 4;
    std::array<HexHandle, 4> expected{site.h, site.k, site.ring[before], site.ring[i]};
    std::sort(expected.begin(), expected.end());
    const std::vector<HexHandle> at_s = t.hexes_at_vertex(s[i]);
    const bool matches = std::equal(at_s.begin(), at_s.end(), expected.begin(), expected.end());
    if (!matches || t.edges_at_vertex(s[i]).size() != 4)
      throw OperationError(fs_inverse, "inner-vertex-private",
                           vertex_name(s[i]) + " of " + quad_name(inner) +
                               " is not on exactly 4 edges and the 4 hexes of the ring");
    // F's corner: the one vertex the two ring hexes at s_i share that is not on H' or K'.
    std::vector<VertexHandle> cap = corners_shared(t.hex_vertices(site.ring[before]), t.hex_vertices(site.ring[i]));
    std::erase_if(cap, [&](VertexHandle v) {
      return contains_in(t.hex_vertices(site.h), v) || contains_in(t.hex_vertices(site.k), v);
    });
    if (cap.size() != 1)
      throw OperationError(fs_inverse, "ring-shape", hex_name(site.ring[before]) + " and " + hex_name(site.ring[i]) +
                                                         " do not meet in the cap FS makes");
    site.outer[i] = cap[0];
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < i; ++j)
      if (site.outer[i] == site.outer[j])
        throw OperationError(fs_inverse, "ring-shape", "the ring around " + quad_name(inner) + " is not FS's");
  // Everything on the inner vertices goes: their edges and the quads on those edges.
  for (int i = 0; i < 4; ++i)
    for (EdgeHandle e : t.edges_at_vertex(s[i])) {
      if (!contains_in(site.doomed_edges, e)) site.doomed_edges.push_back(e);
      for (QuadHandle q : t.quads_at_edge(e))
        if (!contains_in(site.doomed_quads, q)) site.doomed_quads.push_back(q);
    }
  if (site.doomed_quads.size() != 13 || site.doomed_edges.size() != 12)
    throw OperationError(fs_inverse, "ring-shape", "the entities on the inner vertices of " + quad_name(inner) +
                                                       " are not those FS makes");
  for (HexHandle r : site.ring)
    for (QuadHandle q : t.hex_quads(r))
      if (!contains_in(site.doomed_quads, q) && !contains_in(site.kept_quads, q)) site.kept_quads.push_back(q);
  append_edges(t, std::span<const QuadHandle>(site.kept_quads), site.kept_edges);
  for (int i = 0; i < 4; ++i)
    if (!ops_detail::edge_joining(t, site.kept_edges, site.outer[i], site.outer[(i + 1) % 4]).is_valid())
      throw OperationError(fs_inverse, "ring-shape", "the ring around " + quad_name(inner) + " has no edge joining " +
                                                         vertex_name(site.outer[i]) + " and " +
                                                         vertex_name(site.outer[(i + 1) % 4]));
  site.h_corners = restored_corners(t, site.h, s, site.outer);
  site.k_corners = restored_corners(t, site.k, s, site.outer);
  if (!faces_available(t, site.kept_quads, t.opposite_quad(site.h, inner), site.h_corners, site.outer) ||
      !faces_available(t, site.kept_quads, t.opposite_quad(site.k, inner), site.k_corners, site.outer))
    throw OperationError(fs_inverse, "ring-shape", "the ring around " + quad_name(inner) +
                                                       " does not hold the old faces of the two hexes");
  return site;
}

}  // namespace

void check_face_shrink_inverse(const HexMesh& mesh, QuadHandle inner) { (void)shrunk_site(mesh, inner); }

static TopologyChange face_shrink_inverse_edits(HexMesh& mesh, QuadHandle inner) {
  const ShrunkSite site = shrunk_site(mesh, inner);
  const HexTopology& t = mesh.topology();
  TopologyChange change;
  const auto& s = site.h_frame;
  std::vector<QuadHandle> h_quads = site.kept_quads;
  h_quads.push_back(t.opposite_quad(site.h, inner));
  std::vector<QuadHandle> k_quads = site.kept_quads;
  k_quads.push_back(t.opposite_quad(site.k, inner));
  const int h_label = mesh.hex_label(site.h);
  const int k_label = mesh.hex_label(site.k);
  for (HexHandle r : site.ring) mesh.delete_hex(r);
  mesh.delete_hex(site.h);
  mesh.delete_hex(site.k);
  change.deleted_hexes = {site.ring[0], site.ring[1], site.ring[2], site.ring[3], site.h, site.k};
  for (QuadHandle q : site.doomed_quads) mesh.delete_quad(q);
  change.deleted_quads = site.doomed_quads;
  for (EdgeHandle e : site.doomed_edges) mesh.delete_edge(e);
  change.deleted_edges = site.doomed_edges;
  for (VertexHandle v : {s[0], s[1], s[2], s[3]}) mesh.delete_vertex(v);
  change.deleted_vertices = {s[0], s[1], s[2], s[3]};
  const QuadHandle f = ops_detail::add_quad_on(mesh, change, site.kept_edges, site.outer);
  h_quads.push_back(f);
  k_quads.push_back(f);
  change.created_hexes.push_back(
      mesh.add_hex(site.h_corners, ops_detail::quads_of_hex(t, h_quads, site.h_corners), h_label));
  change.created_hexes.push_back(
      mesh.add_hex(site.k_corners, ops_detail::quads_of_hex(t, k_quads, site.k_corners), k_label));
  change.replaced_hexes = {{site.h, change.created_hexes[0]}, {site.k, change.created_hexes[1]}};
  return change;
}

TopologyChange face_shrink(HexMesh& mesh, QuadHandle f) {
  return all_or_nothing(mesh, [&] { return face_shrink_edits(mesh, f); });
}

TopologyChange face_shrink_inverse(HexMesh& mesh, QuadHandle inner) {
  return all_or_nothing(mesh, [&] { return face_shrink_inverse_edits(mesh, inner); });
}

}  // namespace hexdual
