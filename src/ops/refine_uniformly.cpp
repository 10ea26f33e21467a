#include "hexdual/ops/refine_uniformly.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "boundary_curves.h"
#include "hex_edges_checked.h"
#include "keep_curved_pieces_valid.h"
#include "transfinite_interpolation.h"
#include "hexdual/mesh/edit_log.h"
#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {

namespace {

constexpr const char* op_name = "refine";

using reference_hex::axis_between;
using reference_hex::unit_corner;

// Cells of the grid an entity is cut into are named by points of the doubled grid 0..2K along each of its
// axes: a coordinate is even on a cut and odd inside a piece, so the number of odd coordinates is the
// cell's dimension (a point is a vertex, one odd coordinate an edge, two a quad, three a hex).
using Cell = std::array<int, 3>;

int dimension_of(const Cell& c, int dims) {
  int odd = 0;
  for (int i = 0; i < dims; ++i) odd += c[i] & 1;
  return odd;
}

// The cells strictly inside a d-dimensional entity (every coordinate in 1..2K-1), numbered per dimension
// in the order of their coordinates (x fastest): the order the refinement creates them in.
class InsideCells {
 public:
  InsideCells(int parts, int dims) : side_(2 * parts - 1), dims_(dims) {
    std::size_t total = 1;
    for (int i = 0; i < dims; ++i) total *= static_cast<std::size_t>(side_);
    index_.resize(total);
    for (std::size_t linear = 0; linear < total; ++linear) {
      Cell c{0, 0, 0};
      std::size_t rest = linear;
      for (int i = 0; i < dims; ++i) {
        c[i] = 1 + static_cast<int>(rest % static_cast<std::size_t>(side_));
        rest /= static_cast<std::size_t>(side_);
      }
      auto& list = cells_[dimension_of(c, dims)];
      index_[linear] = static_cast<std::uint32_t>(list.size());
      list.push_back(c);
    }
  }
  /// The inside cells of dimension d, in creation order.
  [[nodiscard]] const std::vector<Cell>& of_dimension(int d) const { return cells_[d]; }
  [[nodiscard]] std::uint32_t count(int d) const { return static_cast<std::uint32_t>(cells_[d].size()); }
  /// The number of an inside cell among those of its dimension.
  [[nodiscard]] std::uint32_t index(const Cell& c) const {
    std::size_t linear = 0;
    for (int i = dims_ - 1; i >= 0; --i) linear = linear * static_cast<std::size_t>(side_) + static_cast<std::size_t>(c[i] - 1);
    return index_[linear];
  }

 private:
  int side_;
  int dims_;
  std::array<std::vector<Cell>, 4> cells_;
  std::vector<std::uint32_t> index_;
};

// A quad's frame: its corners at (0,0), (2K,0), (2K,2K), (0,2K) of its doubled grid, side i from corner i.
struct QuadFrame {
  std::array<VertexHandle, 4> corners;
  std::array<EdgeHandle, 4> sides;
  std::array<bool, 4> side_forward{};  // whether side i's first vertex is corner i
  std::uint32_t rank = 0;
};

// How face f of a hex lies in its quad's frame: the quad's u runs along hex axis `along_u` (forward when
// the quad's corner 0 is at 0 on that axis), v along `along_v`.
struct FaceMap {
  QuadFrame quad;
  int along_u = 0, along_v = 0;
  bool forward_u = true, forward_v = true;
};

// The handles of the refined mesh. The original vertices keep theirs; every new entity's handle is a
// function of the entity it lies inside (an edge, quad or hex of the original, by its rank among the live
// ones) and of its cell there, so that a cell reached through either of two faces of a hex is one entity.
// New entities are created in the order of these handles, and each creation is checked to get its own.
class Numbering {
 public:
  Numbering(const HexTopology& t, int parts)
      : k_(parts), on_edge_(parts, 1), on_quad_(parts, 2), in_hex_(parts, 3) {
    edge_rank_ = ranks(t.edges(), t.edge_capacity());
    quad_rank_ = ranks(t.quads(), t.quad_capacity());
    hex_rank_ = ranks(t.hexes(), t.hex_capacity());
    const std::array<std::uint64_t, 4> owners{0, t.num_edges(), t.num_quads(), t.num_hexes()};
    const std::array<std::uint64_t, 4> start{t.vertex_capacity(), t.edge_capacity(), t.quad_capacity(), t.hex_capacity()};
    for (int d = 0; d < 4; ++d) {
      std::uint64_t next = start[d];
      for (int owner = 1; owner <= 3; ++owner) {
        first_[d][owner] = next;
        next += owners[owner] * inside(owner).count(d);
      }
      end_[d] = next;
    }
  }

  /// One past the last handle of each dimension (vertices, edges, quads, hexes) in the refined mesh.
  [[nodiscard]] const std::array<std::uint64_t, 4>& end() const { return end_; }
  [[nodiscard]] const InsideCells& inside(int owner_dimension) const {
    return owner_dimension == 1 ? on_edge_ : owner_dimension == 2 ? on_quad_ : in_hex_;
  }
  [[nodiscard]] int parts() const { return k_; }
  [[nodiscard]] std::uint32_t rank(EdgeHandle e) const { return edge_rank_[e.index()]; }
  [[nodiscard]] std::uint32_t rank(QuadHandle q) const { return quad_rank_[q.index()]; }
  [[nodiscard]] std::uint32_t rank(HexHandle h) const { return hex_rank_[h.index()]; }

  /// The handle of inside cell c (of dimension d) of the owner with this rank and dimension.
  [[nodiscard]] std::uint32_t handle(int owner_dimension, std::uint32_t owner_rank, const Cell& c, int d) const {
    const InsideCells& cells = inside(owner_dimension);
    return static_cast<std::uint32_t>(first_[d][owner_dimension] + std::uint64_t{owner_rank} * cells.count(d) + cells.index(c));
  }

  /// Cell w (0..2K from its first vertex) of edge e, of dimension d.
  [[nodiscard]] std::uint32_t on_edge(const HexTopology& t, EdgeHandle e, int w, int d) const {
    if (w == 0 || w == 2 * k_) return t.edge_vertices(e)[w == 0 ? 0 : 1].index();
    return handle(1, rank(e), {w, 0, 0}, d);
  }

  /// Cell (u, v) of a quad's frame, of dimension d.
  [[nodiscard]] std::uint32_t on_quad(const HexTopology& t, const QuadFrame& q, int u, int v, int d) const {
    const int n = 2 * k_;
    if (u > 0 && u < n && v > 0 && v < n) return handle(2, q.rank, {u, v, 0}, d);
    int side = 0;
    int w = 0;  // from the side's corner
    if (v == 0) side = 0, w = u;
    else if (u == n) side = 1, w = v;
    else if (v == n) side = 2, w = n - u;
    else side = 3, w = n - v;
    return on_edge(t, q.sides[side], q.side_forward[side] ? w : n - w, d);
  }

  /// Cell c of a hex, of dimension d, given how its faces lie in their quads.
  [[nodiscard]] std::uint32_t in_hex(const HexTopology& t, std::uint32_t hex_rank, const std::array<FaceMap, 6>& faces,
                                     const Cell& c, int d) const {
    const int n = 2 * k_;
    for (int axis = 0; axis < 3; ++axis) {
      if (c[axis] != 0 && c[axis] != n) continue;
      const FaceMap& face = faces[2 * axis + (c[axis] == n ? 1 : 0)];
      const int u = face.forward_u ? c[face.along_u] : n - c[face.along_u];
      const int v = face.forward_v ? c[face.along_v] : n - c[face.along_v];
      return on_quad(t, face.quad, u, v, d);
    }
    return handle(3, hex_rank, c, d);
  }

 private:
  template <class Range>
  static std::vector<std::uint32_t> ranks(const Range& live, std::size_t capacity) {
    std::vector<std::uint32_t> rank(capacity, 0);
    std::uint32_t next = 0;
    for (auto h : live) rank[h.index()] = next++;
    return rank;
  }

  int k_;
  InsideCells on_edge_, on_quad_, in_hex_;
  std::vector<std::uint32_t> edge_rank_, quad_rank_, hex_rank_;
  std::array<std::array<std::uint64_t, 4>, 4> first_{};  // [dimension][owner dimension]
  std::array<std::uint64_t, 4> end_{};
};

template <class Range>
auto live(const Range& range) {
  std::vector<std::remove_cvref_t<decltype(*range.begin())>> handles;
  for (auto h : range) handles.push_back(h);
  return handles;
}

QuadFrame quad_frame(const HexTopology& t, const Numbering& numbering, QuadHandle q) {
  QuadFrame frame;
  for (int i = 0; i < 4; ++i) {
    frame.corners[i] = t.quad_vertices(q)[i];
    frame.sides[i] = t.quad_edges(q)[i];
  }
  for (int i = 0; i < 4; ++i) frame.side_forward[i] = t.edge_vertices(frame.sides[i])[0] == frame.corners[i];
  frame.rank = numbering.rank(q);
  return frame;
}

std::array<FaceMap, 6> face_maps(const HexTopology& t, const Numbering& numbering, HexHandle h) {
  const auto corners = t.hex_vertices(h);
  std::array<FaceMap, 6> maps;
  for (int f = 0; f < 6; ++f) {
    FaceMap& map = maps[f];
    map.quad = quad_frame(t, numbering, t.hex_quads(h)[f]);
    std::array<int, 4> local{};  // the hex corner at each quad corner
    for (int i = 0; i < 4; ++i)
      local[i] = static_cast<int>(std::find(corners.begin(), corners.end(), map.quad.corners[i]) - corners.begin());
    map.along_u = axis_between(local[0], local[1]);
    map.along_v = axis_between(local[0], local[3]);
    map.forward_u = unit_corner[local[0]][map.along_u] == 0;
    map.forward_v = unit_corner[local[0]][map.along_v] == 0;
  }
  return maps;
}

// Builds the refined mesh inside `mesh` (a copy of the original, with no log): new entities in the order
// of their handles, then the original edges, quads and hexes deleted.
class RefineBuild {
 public:
  RefineBuild(HexMesh& mesh, const Numbering& numbering, const ProgressCallback& progress, const BoundaryCurves* curves)
      : mesh_(mesh), t_(mesh.topology()), n_(numbering), k_(numbering.parts()), progress_(progress), curves_(curves) {
    const auto& end = n_.end();
    work_ = static_cast<double>(end[0] - t_.vertex_capacity() + end[1] - t_.edge_capacity() + end[2] -
                                t_.quad_capacity() + end[3] - t_.hex_capacity());
  }

  TopologyChange run() {
    const std::vector<EdgeHandle> edges = live(t_.edges());
    const std::vector<QuadHandle> quads = live(t_.quads());
    const std::vector<HexHandle> hexes = live(t_.hexes());
    const auto& end = n_.end();
    mesh_.reserve(end[0], end[1], end[2], end[3]);
    // The change lists at their final sizes: grown by doubling they would copy and touch twice the memory.
    change_.created_vertices.reserve(end[0] - t_.vertex_capacity());
    change_.created_edges.reserve(end[1] - t_.edge_capacity());
    change_.created_quads.reserve(end[2] - t_.quad_capacity());
    change_.created_hexes.reserve(end[3] - t_.hex_capacity());
    const Placement at = place_vertices(curves_, edges, quads, hexes);
    const Placement straight = curves_ != nullptr ? place_vertices(nullptr, edges, quads, hexes) : Placement();
    const std::uint32_t first_new = t_.vertex_capacity();
    add_vertices(at, edges, quads, hexes);
    for (EdgeHandle e : edges) add_edge_pieces(e);
    for (QuadHandle q : quads) add_quad_edges(q);
    for (HexHandle h : hexes) add_hex_edges(h);
    for (QuadHandle q : quads) add_quad_pieces(q);
    for (HexHandle h : hexes) add_hex_quads(h);
    for (HexHandle h : hexes) add_hex_pieces(h);
    for (HexHandle h : hexes) mesh_.delete_hex(h);
    for (QuadHandle q : quads) mesh_.delete_quad(q);
    for (EdgeHandle e : edges) mesh_.delete_edge(e);
    if (curves_ != nullptr) {
      std::vector<char> movable(at.size(), 0);
      std::fill(movable.begin() + first_new, movable.end(), 1);  // the new vertices
      keep_curved_pieces_valid(mesh_, change_.created_hexes, at, straight, movable);
    }
    change_.deleted_edges = edges;
    change_.deleted_quads = quads;
    change_.deleted_hexes = hexes;
    if (progress_) progress_(1.0);
    return std::move(change_);
  }

 private:
  // The vertex label all corners share, for a new vertex on the boundary (a node set of boundary vertices
  // gains no vertex inside the mesh), else 0: as dice_sheet labels them.
  template <std::size_t N>
  int shared_label(const std::array<VertexHandle, N>& corners, bool on_boundary) const {
    if (!on_boundary) return 0;
    const int label = mesh_.vertex_label(corners[0]);
    for (VertexHandle v : corners)
      if (mesh_.vertex_label(v) != label) return 0;
    return label;
  }

  void made_one() {
    ++done_;
    if (progress_ && done_ >= next_report_) {
      progress_(static_cast<double>(done_) / work_);
      next_report_ = done_ + static_cast<std::size_t>(work_ / 100) + 1;
    }
  }

  template <class H>
  static void expect(H got, std::uint32_t wanted) {
    if (got.index() != wanted) throw std::logic_error("refine_uniformly: the kernel numbered a new entity unexpectedly");
  }

  void add_vertex(const Vec3& position, int label, std::uint32_t wanted) {
    expect(mesh_.add_vertex(position, label), wanted);
    change_.created_vertices.emplace_back(wanted);
    made_one();
  }
  void add_edge(std::uint32_t a, std::uint32_t b, std::uint32_t wanted) {
    expect(mesh_.add_edge(VertexHandle(a), VertexHandle(b)), wanted);
    change_.created_edges.emplace_back(wanted);
    made_one();
  }
  // The quad on the 4 vertex cells around quad cell c (in its owner's frame, axes a and b), and its 4 edge
  // cells, as `at` resolves cells.
  template <class At>
  QuadHandle add_quad(const Cell& c, int a, int b, int label, std::uint32_t wanted, const At& at) {
    const auto shifted = [&](int da, int db) {
      Cell p = c;
      p[a] += da;
      p[b] += db;
      return p;
    };
    const std::array<VertexHandle, 4> corners{VertexHandle(at(shifted(-1, -1), 0)), VertexHandle(at(shifted(1, -1), 0)),
                                              VertexHandle(at(shifted(1, 1), 0)), VertexHandle(at(shifted(-1, 1), 0))};
    const std::array<EdgeHandle, 4> sides{EdgeHandle(at(shifted(0, -1), 1)), EdgeHandle(at(shifted(1, 0), 1)),
                                          EdgeHandle(at(shifted(0, 1), 1)), EdgeHandle(at(shifted(-1, 0), 1))};
    const QuadHandle q = mesh_.add_quad(corners, sides, label);
    expect(q, wanted);
    change_.created_quads.push_back(q);
    made_one();
    return q;
  }

  // ---- vertices: along each edge (straight or curved), then by transfinite interpolation of the points
  // around them in each quad and hex (Coons): bilinear and trilinear where the edges are straight. Placed
  // into an array by handle first (so that the curved and the straight placement can both be had), then
  // made with their labels. ---------------------------------------------------------------------------
  using Placement = std::vector<Vec3>;

  [[nodiscard]] Placement place_vertices(const BoundaryCurves* curves, const std::vector<EdgeHandle>& edges,
                                         const std::vector<QuadHandle>& quads, const std::vector<HexHandle>& hexes) const {
    Placement at(n_.end()[0], Vec3::Zero());
    for (VertexHandle v : t_.vertices()) at[v.index()] = mesh_.position(v);
    for (EdgeHandle e : edges) place_edge_points(e, curves, at);
    for (QuadHandle q : quads) place_quad_points(q, at);
    for (HexHandle h : hexes) place_hex_points(h, at);
    return at;
  }

  void place_edge_points(EdgeHandle e, const BoundaryCurves* curves, Placement& at) const {
    const auto ends = t_.edge_vertices(e);
    const Vec3 from = at[ends[0].index()];
    const Vec3 to = at[ends[1].index()];
    const std::optional<BoundaryCurves::Cubic> cubic = curves != nullptr ? curves->cubic(e) : std::nullopt;
    for (const Cell& c : n_.inside(1).of_dimension(0)) {
      const double s = static_cast<double>(c[0]) / (2.0 * k_);
      at[n_.handle(1, n_.rank(e), c, 0)] = cubic ? cubic->at(s) : from + (to - from) * s;
    }
  }

  void place_quad_points(QuadHandle q, Placement& at) const {
    const QuadFrame frame = quad_frame(t_, n_, q);
    const int k = k_;
    const auto x = [&](int i, int j) -> const Vec3& { return at[n_.on_quad(t_, frame, 2 * i, 2 * j, 0)]; };
    for (const Cell& c : n_.inside(2).of_dimension(0)) {
      const int i = c[0] / 2;
      const int j = c[1] / 2;
      at[n_.handle(2, frame.rank, c, 0)] = coons_point(x, k, k, i, j, static_cast<double>(i) / k, static_cast<double>(j) / k);
    }
  }

  void place_hex_points(HexHandle h, Placement& at) const {
    const std::array<FaceMap, 6> faces = face_maps(t_, n_, h);
    const std::uint32_t rank = n_.rank(h);
    const int k = k_;
    const auto x = [&](int i, int j, int l) -> const Vec3& { return at[n_.in_hex(t_, rank, faces, {2 * i, 2 * j, 2 * l}, 0)]; };
    for (const Cell& c : n_.inside(3).of_dimension(0)) {
      const std::array<int, 3> p{c[0] / 2, c[1] / 2, c[2] / 2};
      const std::array<double, 3> u{static_cast<double>(p[0]) / k, static_cast<double>(p[1]) / k,
                                    static_cast<double>(p[2]) / k};
      at[n_.handle(3, rank, c, 0)] = transfinite_point(x, {k, k, k}, p, u);
    }
  }

  void add_vertices(const Placement& at, const std::vector<EdgeHandle>& edges, const std::vector<QuadHandle>& quads,
                    const std::vector<HexHandle>& hexes) {
    for (EdgeHandle e : edges) {
      const auto ends = t_.edge_vertices(e);
      const std::array<VertexHandle, 2> corners{ends[0], ends[1]};
      bool on_boundary = false;
      for (QuadHandle q : t_.quads_at_edge(e)) on_boundary = on_boundary || t_.is_boundary(q);
      const int label = shared_label(corners, on_boundary);
      for (const Cell& c : n_.inside(1).of_dimension(0)) {
        const std::uint32_t v = n_.handle(1, n_.rank(e), c, 0);
        add_vertex(at[v], label, v);
      }
    }
    for (QuadHandle q : quads) {
      const QuadFrame frame = quad_frame(t_, n_, q);
      const int label = shared_label(frame.corners, t_.is_boundary(q));
      for (const Cell& c : n_.inside(2).of_dimension(0)) {
        const std::uint32_t v = n_.handle(2, frame.rank, c, 0);
        add_vertex(at[v], label, v);
      }
    }
    for (HexHandle h : hexes)
      for (const Cell& c : n_.inside(3).of_dimension(0)) {
        const std::uint32_t v = n_.handle(3, n_.rank(h), c, 0);
        add_vertex(at[v], 0, v);  // inside the mesh: in no node set
      }
  }

  // ---- edges ----------------------------------------------------------------------------------------
  void add_edge_pieces(EdgeHandle e) {
    for (const Cell& c : n_.inside(1).of_dimension(1))
      add_edge(n_.on_edge(t_, e, c[0] - 1, 0), n_.on_edge(t_, e, c[0] + 1, 0), n_.handle(1, n_.rank(e), c, 1));
  }

  // An edge cell c of an owner with `dims` axes: its two ends, one step either way along its odd axis.
  template <class At>
  void add_inside_edge(const Cell& c, int dims, std::uint32_t wanted, const At& at) {
    int axis = 0;
    while (axis < dims && (c[axis] & 1) == 0) ++axis;
    Cell from = c, to = c;
    --from[axis];
    ++to[axis];
    add_edge(at(from, 0), at(to, 0), wanted);
  }

  void add_quad_edges(QuadHandle q) {
    const QuadFrame frame = quad_frame(t_, n_, q);
    const auto at = [&](const Cell& p, int d) { return n_.on_quad(t_, frame, p[0], p[1], d); };
    for (const Cell& c : n_.inside(2).of_dimension(1)) add_inside_edge(c, 2, n_.handle(2, frame.rank, c, 1), at);
  }

  void add_hex_edges(HexHandle h) {
    const std::array<FaceMap, 6> faces = face_maps(t_, n_, h);
    const std::uint32_t rank = n_.rank(h);
    const auto at = [&](const Cell& p, int d) { return n_.in_hex(t_, rank, faces, p, d); };
    for (const Cell& c : n_.inside(3).of_dimension(1)) add_inside_edge(c, 3, n_.handle(3, rank, c, 1), at);
  }

  // ---- quads: an original quad's pieces keep its orientation and label; those inside a hex have none ----
  void add_quad_pieces(QuadHandle q) {
    const QuadFrame frame = quad_frame(t_, n_, q);
    const auto at = [&](const Cell& p, int d) { return n_.on_quad(t_, frame, p[0], p[1], d); };
    const int label = mesh_.quad_label(q);
    bool first = true;
    for (const Cell& c : n_.inside(2).of_dimension(2)) {
      const QuadHandle piece = add_quad(c, 0, 1, label, n_.handle(2, frame.rank, c, 2), at);
      if (first) change_.replaced_quads.emplace_back(q, piece);
      first = false;
    }
  }

  void add_hex_quads(HexHandle h) {
    const std::array<FaceMap, 6> faces = face_maps(t_, n_, h);
    const std::uint32_t rank = n_.rank(h);
    const auto at = [&](const Cell& p, int d) { return n_.in_hex(t_, rank, faces, p, d); };
    for (const Cell& c : n_.inside(3).of_dimension(2)) {
      int normal = 0;
      while ((c[normal] & 1) == 1) ++normal;
      (void)add_quad(c, (normal + 1) % 3, (normal + 2) % 3, 0, n_.handle(3, rank, c, 2), at);
    }
  }

  // ---- hexes: each piece in the original's frame, so with its orientation, and with its label ---------
  void add_hex_pieces(HexHandle h) {
    const std::array<FaceMap, 6> faces = face_maps(t_, n_, h);
    const std::uint32_t rank = n_.rank(h);
    const int label = mesh_.hex_label(h);
    const auto at = [&](const Cell& p, int d) { return n_.in_hex(t_, rank, faces, p, d); };
    bool first = true;
    for (const Cell& c : n_.inside(3).of_dimension(3)) {
      std::array<VertexHandle, 8> corners;
      for (int i = 0; i < 8; ++i)
        corners[i] = VertexHandle(at({c[0] + 2 * unit_corner[i][0] - 1, c[1] + 2 * unit_corner[i][1] - 1,
                                      c[2] + 2 * unit_corner[i][2] - 1},
                                     0));
      std::array<QuadHandle, 6> sides;
      for (int f = 0; f < 6; ++f) {
        Cell p = c;
        p[f / 2] += f % 2 == 0 ? -1 : 1;
        sides[f] = QuadHandle(at(p, 2));
      }
      const std::uint32_t wanted = n_.handle(3, rank, c, 3);
      const HexHandle piece = mesh_.add_hex(corners, sides, label);
      expect(piece, wanted);
      change_.created_hexes.push_back(piece);
      made_one();
      if (first) change_.replaced_hexes.emplace_back(h, piece);
      first = false;
    }
  }

  HexMesh& mesh_;
  const HexTopology& t_;
  const Numbering& n_;
  int k_;
  const ProgressCallback& progress_;
  const BoundaryCurves* curves_;  // null: straight edges
  TopologyChange change_;
  double work_ = 1;
  std::size_t done_ = 0;
  std::size_t next_report_ = 0;
};

void check_preconditions(const HexTopology& t, int parts, const Numbering& numbering) {
  constexpr std::uint64_t limit = std::uint64_t{1} << 31;
  const auto& end = numbering.end();
  if (end[0] >= limit || end[1] >= limit || end[2] >= limit || end[3] >= limit)
    throw OperationError(op_name, "result-fits",
                         std::to_string(t.num_hexes()) + " hexes refined into " +
                             std::to_string(parts * parts * parts) + " each would need more than 2^31 handles");
  for (HexHandle h : t.hexes()) (void)hex_edges_checked(t, h, op_name);
}

// The numbering of the refinement's entities, once every precondition holds (else OperationError).
Numbering checked_numbering(const HexMesh& mesh, int parts, const RefineOptions& options) {
  if (parts < 2 || parts > max_refine_parts)
    throw OperationError(op_name, "parts-in-range",
                         "the number of pieces of an edge must be 2 to " + std::to_string(max_refine_parts) +
                             ", not " + std::to_string(parts));
  if (options.curved_boundary) check_feature_angle(op_name, options.feature_angle_degrees);
  Numbering numbering(mesh.topology(), parts);
  check_preconditions(mesh.topology(), parts, numbering);
  return numbering;
}

}  // namespace

void check_refine_uniformly(const HexMesh& mesh, int parts, const RefineOptions& options) {
  (void)checked_numbering(mesh, parts, options);
}

TopologyChange refine_uniformly(HexMesh& mesh, int parts, const ProgressCallback& progress, const RefineOptions& options) {
  const Numbering numbering = checked_numbering(mesh, parts, options);
  return all_or_nothing(mesh, [&] {
    // Inside a larger run, the quad labels that the run's edits so far would carry at its end go to their
    // quads now (carried through the run's log, which names the runs it is nested in): the end reads only
    // the records after the replacement, and the pieces copy the labels.
    std::vector<int> lost = carry_quad_labels(mesh, *mesh.edit_log());
    HexMesh refined = mesh;  // a copy has no log: nothing of the build is recorded
    std::optional<BoundaryCurves> curves;
    if (options.curved_boundary) curves.emplace(mesh, options.feature_angle_degrees);  // of the original
    TopologyChange change = RefineBuild(refined, numbering, progress, curves ? &*curves : nullptr).run();
    mesh.replace_with(std::move(refined));
    change.lost_quad_labels = std::move(lost);
    return change;
  });
}

}  // namespace hexdual
