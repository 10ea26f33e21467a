#include "hexdual/ops/dice_sheet.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "boundary_curves.h"
#include "hex_edges_checked.h"
#include "keep_curved_pieces_valid.h"
#include "transfinite_interpolation.h"
#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/hex_reference_element.h"
#include "hexdual/topology/sheet_edges.h"

namespace hexdual {

namespace {

constexpr const char* op_name = "dice-sheet";

using reference_hex::axis_between;
using reference_hex::unit_corner;

// A quad or hex as it was before the edit (the kernel's spans dangle once entities are added).
struct QuadRecord {
  QuadHandle quad;
  std::array<VertexHandle, 4> corners;
  std::array<EdgeHandle, 4> sides;  // sides[i] joins corners[i] and corners[i + 1]
  int label = 0;
};

struct HexRecord {
  HexHandle hex;
  std::array<VertexHandle, 8> corners;
  std::array<QuadHandle, 6> faces;
  std::array<int, 3> pieces{1, 1, 1};  // along x, y, z of the reference hex
  std::array<EdgeHandle, 3> axis_edges;  // from corner 0 along x, y, z
  int label = 0;
};

struct DicePlan {
  int parts = 0;
  std::vector<double> cuts;  // where the pieces end, from 0 to 1 (parts + 1 of them), across the sheet
  std::vector<EdgeHandle> edges;  // the sheet's
  std::unordered_set<std::uint32_t> in_sheet;
  // By sheet edge: whether the direction across the sheet (that of the given edge) runs from its first
  // vertex to its second. Empty when the cuts are symmetric, so that the direction does not matter.
  std::unordered_map<std::uint32_t, bool> runs_forward;
  std::vector<QuadRecord> quads;  // every quad with a sheet edge
  std::vector<HexRecord> hexes;   // every hex with such a quad

  [[nodiscard]] int pieces(EdgeHandle e) const { return in_sheet.contains(e.index()) ? parts : 1; }

  /// Where point m of edge e is, counted from its end `from`, as a fraction of the edge from there.
  [[nodiscard]] double fraction(const HexTopology& t, EdgeHandle e, VertexHandle from, int m) const {
    if (!in_sheet.contains(e.index())) return m;
    const auto forward = runs_forward.find(e.index());
    const bool from_first = t.edge_vertices(e)[0] == from;
    const bool along = forward == runs_forward.end() || forward->second == from_first;
    return along ? cuts[m] : 1.0 - cuts[parts - m];
  }
};

// The hex's record with how many pieces each of its directions is cut into, checked to be cut consistently
// (hex_edges_checked).
HexRecord hex_record(const HexMesh& mesh, const DicePlan& plan, HexHandle h) {
  const HexTopology& t = mesh.topology();
  HexRecord r{h, {}, {}, {1, 1, 1}, {}, mesh.hex_label(h)};
  for (int c = 0; c < 8; ++c) r.corners[c] = t.hex_vertices(h)[c];
  for (int f = 0; f < 6; ++f) r.faces[f] = t.hex_quads(h)[f];
  const std::array<EdgeHandle, 12> edges = hex_edges_checked(t, h, op_name);
  for (int k = 0; k < 12; ++k) {
    const auto [a, b] = reference_hex::edge_corners[k];
    r.pieces[axis_between(a, b)] = plan.pieces(edges[k]);
    if (a == 0 || b == 0) r.axis_edges[axis_between(a, b)] = edges[k];
  }
  return r;
}

// Refuses a result with more entities of some kind than handles can number (counted before any edit).
void check_size(const HexTopology& t, const DicePlan& plan) {
  std::uint64_t vertices = 0, edges = 0, quads = 0, hexes = 0;
  const std::uint64_t k = plan.parts;
  vertices += (k - 1) * plan.edges.size();
  edges += k * plan.edges.size();
  for (const QuadRecord& q : plan.quads) {
    const std::uint64_t a = plan.pieces(q.sides[0]);
    const std::uint64_t b = plan.pieces(q.sides[1]);
    vertices += (a - 1) * (b - 1);
    edges += a * (b - 1) + (a - 1) * b;
    quads += a * b;
  }
  for (const HexRecord& h : plan.hexes) {
    const std::uint64_t x = h.pieces[0], y = h.pieces[1], z = h.pieces[2];
    if (x * y * z > max_dice_parts)
      throw OperationError(op_name, "pieces-per-hex",
                           "the sheet crosses itself in " + entity_name("hex", h.hex) + ", which would become " +
                               std::to_string(x * y * z) + " hexes (at most " + std::to_string(max_dice_parts) +
                               " pieces of one hex)");
    vertices += (x - 1) * (y - 1) * (z - 1);
    edges += x * (y - 1) * (z - 1) + (x - 1) * y * (z - 1) + (x - 1) * (y - 1) * z;
    quads += (x - 1) * y * z + x * (y - 1) * z + x * y * (z - 1);
    hexes += x * y * z;
  }
  constexpr std::uint64_t limit = std::uint64_t{1} << 31;
  const std::array<std::uint64_t, 4> after{t.vertex_capacity() + vertices, t.edge_capacity() + edges,
                                           t.quad_capacity() + quads, t.hex_capacity() + hexes};
  constexpr std::array<const char*, 4> kinds{"vertex", "edge", "quad", "hex"};
  for (int i = 0; i < 4; ++i)
    if (after[i] >= limit)
      throw OperationError(op_name, "result-fits",
                           "the diced mesh would need " + std::to_string(after[i]) + " " + kinds[i] +
                               " handles, more than 2^31");
}

// The cuts of `thicknesses` (each > 0, scaled to sum to 1): 0, t0, t0 + t1, ..., 1.
std::vector<double> cuts_of(std::span<const double> thicknesses) {
  if (thicknesses.size() < 2 || thicknesses.size() > max_dice_parts)
    throw OperationError(op_name, "parts-in-range",
                         "the number of sheets must be 2 to " + std::to_string(max_dice_parts) + ", not " +
                             std::to_string(thicknesses.size()));
  double total = 0.0;
  for (std::size_t i = 0; i < thicknesses.size(); ++i) {
    if (!std::isfinite(thicknesses[i]) || thicknesses[i] <= 0.0)
      throw OperationError(op_name, "thicknesses-positive",
                           "thickness " + std::to_string(i + 1) + " is " + std::to_string(thicknesses[i]) +
                               "; each must be a positive number");
    total += thicknesses[i];
  }
  if (!std::isfinite(total))
    throw OperationError(op_name, "thicknesses-positive", "the thicknesses add up to more than a double holds");
  // Thinner than that beside the others, a layer's cut falls on its neighbour's in double precision: flat hexes.
  constexpr double thinnest = 1e-12;
  for (std::size_t i = 0; i < thicknesses.size(); ++i)
    if (thicknesses[i] < thinnest * total)
      throw OperationError(op_name, "thicknesses-positive",
                           fmt::format("thickness {} is {:g}, less than {:g} of their sum {:g}: its layer would be flat",
                                       i + 1, thicknesses[i], thinnest, total));
  std::vector<double> cuts{0.0};
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < thicknesses.size(); ++i) cuts.push_back((sum += thicknesses[i]) / total);
  cuts.push_back(1.0);
  return cuts;
}

// The direction across the sheet on every edge, carried from `edge` through the side quads (the two sheet
// edges of a quad run the same way along it); refused where it comes back reversed (a one-sided sheet).
void orient(const HexTopology& t, EdgeHandle edge, DicePlan& plan) {
  plan.runs_forward[edge.index()] = true;
  std::vector<EdgeHandle> queue{edge};
  while (!queue.empty()) {
    const EdgeHandle e = queue.back();
    queue.pop_back();
    for (QuadHandle q : t.quads_at_edge(e)) {
      const auto sides = t.quad_edges(q);
      const int i = static_cast<int>(std::find(sides.begin(), sides.end(), e) - sides.begin());
      const EdgeHandle across = sides[(i + 2) % 4];
      // e runs along the quad's cycle or against it; the edge across runs the other way round the cycle.
      const bool e_with_cycle = plan.runs_forward.at(e.index()) == (t.quad_vertex(q, i) == t.edge_vertices(e)[0]);
      const bool across_forward = !e_with_cycle == (t.quad_vertex(q, (i + 2) % 4) == t.edge_vertices(across)[0]);
      const auto [at, added] = plan.runs_forward.try_emplace(across.index(), across_forward);
      if (added) queue.push_back(across);
      else if (at->second != across_forward)
        throw OperationError(op_name, "sheet-two-sided",
                             "the sheet is one-sided (it comes back reversed at " + entity_name("quad", q) +
                                 "), so thicknesses that are not symmetric have no side to start from");
    }
  }
}

DicePlan dice_plan(const HexMesh& mesh, EdgeHandle edge, std::span<const double> thicknesses) {
  const HexTopology& t = mesh.topology();
  if (!t.is_alive(edge)) throw OperationError(op_name, "edge-exists", entity_name("edge", edge) + " does not exist");
  DicePlan plan;
  plan.cuts = cuts_of(thicknesses);
  plan.parts = static_cast<int>(thicknesses.size());
  plan.edges = sheet_edges(t, edge);
  for (EdgeHandle e : plan.edges) plan.in_sheet.insert(e.index());
  if (!dice_thicknesses_symmetric(thicknesses)) orient(t, edge, plan);
  std::unordered_set<std::uint32_t> quad_seen, hex_seen;
  for (EdgeHandle e : plan.edges)
    for (QuadHandle q : t.quads_at_edge(e)) {
      if (!quad_seen.insert(q.index()).second) continue;
      QuadRecord& r = plan.quads.emplace_back(QuadRecord{q, t.quad_vertices(q), {}, mesh.quad_label(q)});
      for (int i = 0; i < 4; ++i) r.sides[i] = t.quad_edges(q)[i];
      for (HexHandle h : t.quad_hexes(q))
        if (h.is_valid() && hex_seen.insert(h.index()).second) plan.hexes.push_back(hex_record(mesh, plan, h));
    }
  check_size(t, plan);
  return plan;
}

// An edge as the points and pieces it is cut into, from its first vertex to its second.
struct EdgeCut {
  std::vector<VertexHandle> points;
  std::vector<EdgeHandle> pieces;
};

// A quad as a grid of na x nb pieces: point (s, t) is corner 0 at (0, 0), corner 1 at (na, 0), corner 2
// at (na, nb), corner 3 at (0, nb); along_s(s, t) joins (s, t) to (s + 1, t), along_t(s, t) joins (s, t)
// to (s, t + 1); cell(s, t) has point (s, t) as its corner 0.
struct QuadCut {
  int na = 1, nb = 1;
  std::vector<VertexHandle> points;
  std::vector<EdgeHandle> along_s_, along_t_;
  std::vector<QuadHandle> cells;

  QuadCut(int a, int b)
      : na(a), nb(b), points((a + 1) * (b + 1)), along_s_(a * (b + 1)), along_t_((a + 1) * b), cells(a * b) {}
  VertexHandle& point(int s, int t) { return points[s + (na + 1) * t]; }
  EdgeHandle& along_s(int s, int t) { return along_s_[s + na * t]; }
  EdgeHandle& along_t(int s, int t) { return along_t_[s + (na + 1) * t]; }
  QuadHandle& cell(int s, int t) { return cells[s + na * t]; }
};

using Index3 = std::array<int, 3>;

// A box of lattice points, numbered x fastest.
struct Lattice {
  Index3 size{0, 0, 0};
  [[nodiscard]] std::size_t at(const Index3& p) const {
    return p[0] + static_cast<std::size_t>(size[0]) * (p[1] + static_cast<std::size_t>(size[1]) * p[2]);
  }
  [[nodiscard]] std::size_t count() const {
    return static_cast<std::size_t>(size[0]) * static_cast<std::size_t>(size[1]) * static_cast<std::size_t>(size[2]);
  }
  template <class Visit>
  void for_each(Visit visit) const {
    for (int z = 0; z < size[2]; ++z)
      for (int y = 0; y < size[1]; ++y)
        for (int x = 0; x < size[0]; ++x) visit(Index3{x, y, z});
  }
};

Index3 step(Index3 p, int axis, int by = 1) {
  p[axis] += by;
  return p;
}

// A hex as a grid of pieces in its reference frame: points, edges along each axis, quads across each axis
// (quads[a] are normal to axis a), and the piece hexes.
struct HexCut {
  Index3 n;
  Lattice point_lattice;
  std::vector<VertexHandle> points;
  std::array<Lattice, 3> edge_lattice, quad_lattice;
  std::array<std::vector<EdgeHandle>, 3> edges;
  std::array<std::vector<QuadHandle>, 3> quads;

  explicit HexCut(const Index3& pieces) : n(pieces) {
    point_lattice.size = {n[0] + 1, n[1] + 1, n[2] + 1};
    points.resize(point_lattice.count());
    for (int a = 0; a < 3; ++a) {
      edge_lattice[a].size = point_lattice.size;
      edge_lattice[a].size[a] = n[a];
      edges[a].resize(edge_lattice[a].count());
      quad_lattice[a].size = n;
      quad_lattice[a].size[a] = n[a] + 1;
      quads[a].resize(quad_lattice[a].count());
    }
  }
  VertexHandle& point(const Index3& p) { return points[point_lattice.at(p)]; }
  EdgeHandle& edge(int axis, const Index3& p) { return edges[axis][edge_lattice[axis].at(p)]; }
  QuadHandle& quad(int axis, const Index3& p) { return quads[axis][quad_lattice[axis].at(p)]; }
};

// Sets a slot that two faces of a hex may both fill: they must agree.
template <class H>
void fill(H& slot, H value) {
  if (slot.is_valid() && slot != value) throw std::logic_error("dice_sheet: two faces of a hex disagree on a piece");
  slot = value;
}

// The curves of the sheet's boundary edges, by edge (read before the edit changes the mesh).
using SheetCurves = std::unordered_map<std::uint32_t, BoundaryCurves::Cubic>;

SheetCurves sheet_curves(const HexMesh& mesh, const DicePlan& plan, double feature_angle_degrees) {
  const BoundaryCurves curves(mesh, feature_angle_degrees);
  SheetCurves sheet;
  for (EdgeHandle e : plan.edges)
    if (const std::optional<BoundaryCurves::Cubic> cubic = curves.cubic(e)) sheet.emplace(e.index(), *cubic);
  return sheet;
}

class DiceBuild {
 public:
  /// `curves` is null for the straight placement.
  DiceBuild(HexMesh& mesh, const DicePlan& plan, const SheetCurves* curves)
      : mesh_(mesh), t_(mesh.topology()), plan_(plan), curves_(curves) {}

  TopologyChange run() {
    for (EdgeHandle e : plan_.edges) cut_edge(e);
    for (const QuadRecord& q : plan_.quads) cut_quad(q);
    for (const HexRecord& h : plan_.hexes) cut_hex(h);
    for (const QuadRecord& q : plan_.quads) {
      mesh_.delete_quad(q.quad);
      change_.deleted_quads.push_back(q.quad);
    }
    for (EdgeHandle e : plan_.edges) {
      mesh_.delete_edge(e);
      change_.deleted_edges.push_back(e);
    }
    if (curves_ != nullptr) keep_pieces_valid();
    return std::move(change_);
  }

 private:
  // The vertex label all of `corners` share, for a new vertex on the boundary (a node set of boundary
  // vertices gains no vertex inside the mesh), else 0.
  int shared_label(std::span<const VertexHandle> corners, bool on_boundary) const {
    if (!on_boundary) return 0;
    const int label = mesh_.vertex_label(corners.front());
    for (VertexHandle v : corners)
      if (mesh_.vertex_label(v) != label) return 0;
    return label;
  }

  // A new vertex at `position`; `straight` is where the straight placement puts it (the same without curves).
  VertexHandle add_vertex(const Vec3& position, int label, const Vec3& straight) {
    const VertexHandle v = mesh_.add_vertex(position, label);
    change_.created_vertices.push_back(v);
    if (curves_ != nullptr) {
      if (straight_.size() <= v.index()) straight_.resize(v.index() + 1);
      straight_[v.index()] = straight;
    }
    return v;
  }

  // With curves: the pieces they invert and the straight placement does not get their new vertices moved
  // back (keep_curved_pieces_valid).
  void keep_pieces_valid() {
    const std::size_t capacity = t_.vertex_capacity();
    std::vector<Vec3> curved(capacity, Vec3::Zero());
    for (VertexHandle v : t_.vertices()) curved[v.index()] = mesh_.position(v);
    std::vector<Vec3> straight = curved;
    std::vector<char> movable(capacity, 0);
    for (VertexHandle v : change_.created_vertices) {
      straight[v.index()] = straight_[v.index()];
      movable[v.index()] = 1;
    }
    keep_curved_pieces_valid(mesh_, change_.created_hexes, curved, straight, movable);
  }

  [[nodiscard]] Vec3 position_of(VertexHandle v) const { return mesh_.position(v); }

  EdgeHandle add_edge(VertexHandle a, VertexHandle b) {
    const EdgeHandle e = mesh_.add_edge(a, b);
    change_.created_edges.push_back(e);
    return e;
  }

  QuadHandle add_quad(const std::array<VertexHandle, 4>& cycle, const std::array<EdgeHandle, 4>& sides, int label) {
    const QuadHandle q = mesh_.add_quad(cycle, sides, label);
    change_.created_quads.push_back(q);
    return q;
  }

  void cut_edge(EdgeHandle e) {
    const auto ends = t_.edge_vertices(e);
    const Vec3 from = mesh_.position(ends[0]);
    const Vec3 to = mesh_.position(ends[1]);
    const auto quads = t_.quads_at_edge(e);
    const int label = shared_label(ends, std::any_of(quads.begin(), quads.end(), [&](QuadHandle q) { return t_.is_boundary(q); }));
    EdgeCut cut;
    cut.points.push_back(ends[0]);
    const BoundaryCurves::Cubic* curve = nullptr;
    if (curves_ != nullptr)
      if (const auto found = curves_->find(e.index()); found != curves_->end()) curve = &found->second;
    for (int m = 1; m < plan_.parts; ++m) {
      const double s = plan_.fraction(t_, e, ends[0], m);
      const Vec3 straight = from + (to - from) * s;
      cut.points.push_back(add_vertex(curve != nullptr ? curve->at(s) : straight, label, straight));
    }
    cut.points.push_back(ends[1]);
    for (int m = 0; m < plan_.parts; ++m) cut.pieces.push_back(add_edge(cut.points[m], cut.points[m + 1]));
    edge_cuts_.emplace(e.index(), std::move(cut));
  }

  // The cut of e: its pieces for a sheet edge, e itself for any other.
  const EdgeCut& edge_cut(EdgeHandle e) {
    if (const auto found = edge_cuts_.find(e.index()); found != edge_cuts_.end()) return found->second;
    const auto ends = t_.edge_vertices(e);
    return edge_cuts_.emplace(e.index(), EdgeCut{{ends[0], ends[1]}, {e}}).first->second;
  }

  // Quad r as a grid of pieces: its sides' cuts around it, new points, edges and quads inside.
  void cut_quad(const QuadRecord& r) {
    QuadCut cut(plan_.pieces(r.sides[0]), plan_.pieces(r.sides[1]));
    const int na = cut.na;
    const int nb = cut.nb;
    const std::array<std::array<int, 2>, 4> start{{{0, 0}, {na, 0}, {na, nb}, {0, nb}}};
    const std::array<std::array<int, 2>, 4> towards{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};
    for (int i = 0; i < 4; ++i) {
      const EdgeCut& side = edge_cut(r.sides[i]);
      const bool forward = t_.edge_vertices(r.sides[i])[0] == r.corners[i];
      const int n = static_cast<int>(side.pieces.size());
      for (int m = 0; m <= n; ++m)
        cut.point(start[i][0] + m * towards[i][0], start[i][1] + m * towards[i][1]) = side.points[forward ? m : n - m];
      for (int m = 0; m < n; ++m) {
        const EdgeHandle piece = side.pieces[forward ? m : n - 1 - m];
        const int s = start[i][0] + std::min(m * towards[i][0], (m + 1) * towards[i][0]);
        const int t = start[i][1] + std::min(m * towards[i][1], (m + 1) * towards[i][1]);
        (i % 2 == 0 ? cut.along_s(s, t) : cut.along_t(s, t)) = piece;
      }
    }
    std::array<Vec3, 4> corner;
    for (int i = 0; i < 4; ++i) corner[i] = mesh_.position(r.corners[i]);
    const int label = shared_label(r.corners, t_.is_boundary(r.quad));
    // With curves, by Coons interpolation of the points around (the bilinear image where they are straight).
    const auto x = [&](int s, int t) { return position_of(cut.point(s, t)); };
    for (int t = 1; t < nb; ++t)
      for (int s = 1; s < na; ++s) {
        const double a = plan_.fraction(t_, r.sides[0], r.corners[0], s);
        const double b = plan_.fraction(t_, r.sides[3], r.corners[0], t);
        const Vec3 bilinear =
            (1 - a) * (1 - b) * corner[0] + a * (1 - b) * corner[1] + a * b * corner[2] + (1 - a) * b * corner[3];
        const Vec3 coons = curves_ == nullptr ? bilinear : coons_point(x, na, nb, s, t, a, b);
        cut.point(s, t) = add_vertex(coons, label, bilinear);
      }
    for (int t = 1; t < nb; ++t)
      for (int s = 0; s < na; ++s) cut.along_s(s, t) = add_edge(cut.point(s, t), cut.point(s + 1, t));
    for (int t = 0; t < nb; ++t)
      for (int s = 1; s < na; ++s) cut.along_t(s, t) = add_edge(cut.point(s, t), cut.point(s, t + 1));
    for (int t = 0; t < nb; ++t)
      for (int s = 0; s < na; ++s)
        cut.cell(s, t) = add_quad({cut.point(s, t), cut.point(s + 1, t), cut.point(s + 1, t + 1), cut.point(s, t + 1)},
                                  {cut.along_s(s, t), cut.along_t(s + 1, t), cut.along_s(s, t + 1), cut.along_t(s, t)},
                                  r.label);
    change_.replaced_quads.emplace_back(r.quad, cut.cell(0, 0));
    mesh_.record_quad_successor(r.quad, cut.cell(0, 0));
    quad_cuts_.emplace(r.quad.index(), std::move(cut));
  }

  // The cut of q: its pieces for a quad with sheet edges, q itself (one piece) for any other.
  QuadCut& quad_cut(QuadHandle q) {
    if (const auto found = quad_cuts_.find(q.index()); found != quad_cuts_.end()) return found->second;
    QuadCut cut(1, 1);
    const auto corners = t_.quad_vertices(q);
    const auto sides = t_.quad_edges(q);
    cut.point(0, 0) = corners[0];
    cut.point(1, 0) = corners[1];
    cut.point(1, 1) = corners[2];
    cut.point(0, 1) = corners[3];
    cut.along_s(0, 0) = sides[0];
    cut.along_t(1, 0) = sides[1];
    cut.along_s(0, 1) = sides[2];
    cut.along_t(0, 0) = sides[3];
    cut.cell(0, 0) = q;
    return quad_cuts_.emplace(q.index(), std::move(cut)).first->second;
  }

  // The pieces of face f of hex r laid into the hex's grid: the quad's grid point (s, t) is where the
  // quad's corner 0 is, stepping along the axes of its corners 1 and 3.
  void lay_face(const HexRecord& r, int f, HexCut& cut) {
    QuadCut& face = quad_cut(r.faces[f]);
    std::array<int, 4> local{};
    const std::array<VertexHandle, 4> quad_corners{face.point(0, 0), face.point(face.na, 0),
                                                   face.point(face.na, face.nb), face.point(0, face.nb)};
    for (int i = 0; i < 4; ++i)
      local[i] = static_cast<int>(std::find(r.corners.begin(), r.corners.end(), quad_corners[i]) - r.corners.begin());
    const int a = axis_between(local[0], local[1]);
    const int b = axis_between(local[0], local[3]);
    const int across = 3 - a - b;
    const Index3& n = cut.n;
    if (face.na != n[a] || face.nb != n[b]) throw std::logic_error("dice_sheet: a face and its hex are cut differently");
    const bool forward_a = unit_corner[local[0]][a] == 0;
    const bool forward_b = unit_corner[local[0]][b] == 0;
    const auto s_of = [&](int pa, int shift) { return forward_a ? pa : n[a] - shift - pa; };
    const auto t_of = [&](int pb, int shift) { return forward_b ? pb : n[b] - shift - pb; };
    Index3 p{};
    p[across] = unit_corner[local[0]][across] * n[across];
    for (p[b] = 0; p[b] <= n[b]; ++p[b])
      for (p[a] = 0; p[a] <= n[a]; ++p[a]) {
        fill(cut.point(p), face.point(s_of(p[a], 0), t_of(p[b], 0)));
        if (p[a] < n[a]) fill(cut.edge(a, p), face.along_s(s_of(p[a], 1), t_of(p[b], 0)));
        if (p[b] < n[b]) fill(cut.edge(b, p), face.along_t(s_of(p[a], 0), t_of(p[b], 1)));
        if (p[a] < n[a] && p[b] < n[b]) fill(cut.quad(across, p), face.cell(s_of(p[a], 1), t_of(p[b], 1)));
      }
  }

  void cut_hex(const HexRecord& r) {
    mesh_.delete_hex(r.hex);
    change_.deleted_hexes.push_back(r.hex);
    HexCut cut(r.pieces);
    for (int f = 0; f < 6; ++f) lay_face(r, f, cut);
    const Index3& n = cut.n;
    std::array<Vec3, 8> corner;
    for (int c = 0; c < 8; ++c) corner[c] = mesh_.position(r.corners[c]);
    const int label = 0;  // inside the mesh: in no node set
    cut.point_lattice.for_each([&](const Index3& p) {
      if (cut.point(p).is_valid()) return;
      std::array<double, 3> u{};
      for (int axis = 0; axis < 3; ++axis) u[axis] = plan_.fraction(t_, r.axis_edges[axis], r.corners[0], p[axis]);
      Vec3 trilinear = Vec3::Zero();
      for (int c = 0; c < 8; ++c) {
        double weight = 1.0;
        for (int axis = 0; axis < 3; ++axis) weight *= unit_corner[c][axis] == 1 ? u[axis] : 1.0 - u[axis];
        trilinear += weight * corner[c];
      }
      cut.point(p) = add_vertex(curves_ == nullptr ? trilinear : transfinite_point([&](int i, int j, int l) { return position_of(cut.point({i, j, l})); }, n, p, u), label, trilinear);
    });
    for (int a = 0; a < 3; ++a)
      cut.edge_lattice[a].for_each([&](const Index3& p) {
        if (!cut.edge(a, p).is_valid()) cut.edge(a, p) = add_edge(cut.point(p), cut.point(step(p, a)));
      });
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3;
      const int c = (a + 2) % 3;
      cut.quad_lattice[a].for_each([&](const Index3& p) {
        if (cut.quad(a, p).is_valid()) return;
        const Index3 pb = step(p, b);
        const Index3 pc = step(p, c);
        cut.quad(a, p) = add_quad({cut.point(p), cut.point(pb), cut.point(step(pb, c)), cut.point(pc)},
                                  {cut.edge(b, p), cut.edge(c, pb), cut.edge(b, pc), cut.edge(c, p)}, 0);
      });
    }
    bool first = true;
    Lattice{n}.for_each([&](const Index3& p) {
      std::array<VertexHandle, 8> corners;
      for (int c = 0; c < 8; ++c)
        corners[c] = cut.point({p[0] + unit_corner[c][0], p[1] + unit_corner[c][1], p[2] + unit_corner[c][2]});
      const std::array<QuadHandle, 6> faces{cut.quad(0, p), cut.quad(0, step(p, 0)), cut.quad(1, p),
                                            cut.quad(1, step(p, 1)), cut.quad(2, p), cut.quad(2, step(p, 2))};
      const HexHandle piece = mesh_.add_hex(corners, faces, r.label);
      change_.created_hexes.push_back(piece);
      if (first) change_.replaced_hexes.emplace_back(r.hex, piece);
      first = false;
    });
  }

  HexMesh& mesh_;
  const HexTopology& t_;
  const DicePlan& plan_;
  const SheetCurves* curves_;
  std::vector<Vec3> straight_;  // with curves: the straight placement of each new vertex, by index
  TopologyChange change_;
  std::unordered_map<std::uint32_t, EdgeCut> edge_cuts_;  // by the edge cut
  std::unordered_map<std::uint32_t, QuadCut> quad_cuts_;  // by the quad cut
};

// `parts` equal thicknesses.
std::vector<double> even(int parts) {
  if (parts < 2 || parts > max_dice_parts)
    throw OperationError(op_name, "parts-in-range",
                         "the number of sheets must be 2 to " + std::to_string(max_dice_parts) + ", not " +
                             std::to_string(parts));
  return std::vector<double>(static_cast<std::size_t>(parts), 1.0);
}

}  // namespace

bool dice_thicknesses_symmetric(std::span<const double> thicknesses) {
  for (std::size_t i = 0; i < thicknesses.size(); ++i)
    if (thicknesses[i] != thicknesses[thicknesses.size() - 1 - i]) return false;
  return true;
}

void check_dice_sheet(const HexMesh& mesh, EdgeHandle edge, std::span<const double> thicknesses,
                      const DiceOptions& options) {
  if (options.curved_boundary) check_feature_angle(op_name, options.feature_angle_degrees);
  (void)dice_plan(mesh, edge, thicknesses);
}

void check_dice_sheet(const HexMesh& mesh, EdgeHandle edge, int parts, const DiceOptions& options) {
  check_dice_sheet(mesh, edge, even(parts), options);
}

TopologyChange dice_sheet(HexMesh& mesh, EdgeHandle edge, std::span<const double> thicknesses,
                          const DiceOptions& options) {
  if (options.curved_boundary) check_feature_angle(op_name, options.feature_angle_degrees);
  return all_or_nothing(mesh, [&] {
    const DicePlan plan = dice_plan(mesh, edge, thicknesses);
    if (!options.curved_boundary) return DiceBuild(mesh, plan, nullptr).run();
    const SheetCurves curves = sheet_curves(mesh, plan, options.feature_angle_degrees);
    return DiceBuild(mesh, plan, &curves).run();
  });
}

TopologyChange dice_sheet(HexMesh& mesh, EdgeHandle edge, int parts, const DiceOptions& options) {
  return dice_sheet(mesh, edge, even(parts), options);
}

}  // namespace hexdual
