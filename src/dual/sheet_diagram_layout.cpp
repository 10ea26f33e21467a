// Layout of a sheet diagram: an outer cycle on the unit circle, Tutte's barycentric embedding inside.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "hexdual/dual/sheet_diagram.h"

namespace hexdual {

std::vector<Vec2> points_on_unit_circle(std::size_t n) {
  std::vector<Vec2> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double angle = std::numbers::pi / 2 + 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    points.emplace_back(std::cos(angle), std::sin(angle));
  }
  return points;
}

namespace {

// Union-find over the free vertices, to find components that no fixed vertex reaches.
int find_root(std::vector<int>& parent, int v) {
  while (parent[static_cast<std::size_t>(v)] != v) {
    parent[static_cast<std::size_t>(v)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
    v = parent[static_cast<std::size_t>(v)];
  }
  return v;
}

// Fixes the smallest vertex of each free component that touches no fixed vertex at the origin.
std::vector<std::optional<Vec2>> pin_unanchored_components(int n, std::span<const GraphEdge> edges,
                                                           std::span<const std::optional<Vec2>> fixed) {
  std::vector<std::optional<Vec2>> pinned(fixed.begin(), fixed.end());
  pinned.resize(static_cast<std::size_t>(n));
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (const GraphEdge& e : edges) {
    const int ra = find_root(parent, e.a);
    const int rb = find_root(parent, e.b);
    parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
  }
  std::vector<bool> anchored(static_cast<std::size_t>(n), false);
  for (int v = 0; v < n; ++v) {
    if (pinned[static_cast<std::size_t>(v)]) anchored[static_cast<std::size_t>(find_root(parent, v))] = true;
  }
  for (int v = 0; v < n; ++v) {
    const auto root = static_cast<std::size_t>(find_root(parent, v));
    if (!anchored[root]) {
      pinned[static_cast<std::size_t>(v)] = Vec2::Zero();
      anchored[root] = true;
    }
  }
  return pinned;
}

}  // namespace

namespace {

// Tutte's system for one set of fixed vertices, factored once: each free vertex at the mean of its
// neighbours. Solving it again for other positions of the fixed vertices costs only a back substitution.
class TutteSystem {
 public:
  TutteSystem(int num_vertices, std::span<const GraphEdge> edges, const std::vector<bool>& fixed)
      : unknown_(static_cast<std::size_t>(num_vertices), -1) {
    for (int v = 0; v < num_vertices; ++v)
      if (!fixed[static_cast<std::size_t>(v)]) unknown_[static_cast<std::size_t>(v)] = num_free_++;
    std::vector<Eigen::Triplet<double>> entries;
    auto pull = [&](int v, int towards) {  // v's row: deg(v) x_v - sum x_neighbour = 0
      const int row = unknown_[static_cast<std::size_t>(v)];
      if (row < 0) return;
      entries.emplace_back(row, row, 1.0);
      const int column = unknown_[static_cast<std::size_t>(towards)];
      if (column >= 0) entries.emplace_back(row, column, -1.0);
      else couplings_.emplace_back(row, towards);
    };
    for (const GraphEdge& e : edges) {
      if (e.a == e.b) continue;
      pull(e.a, e.b);
      pull(e.b, e.a);
    }
    if (num_free_ == 0) return;
    Eigen::SparseMatrix<double> laplacian(num_free_, num_free_);
    laplacian.setFromTriplets(entries.begin(), entries.end());
    solver_.compute(laplacian);
  }

  /// Every vertex's position: the fixed ones as given (each must have one), the free ones solved. `extra`
  /// (by vertex, or empty) is added to each free vertex's equation: deg x_v - sum x_neighbour = extra_v.
  [[nodiscard]] std::vector<Vec2> solve(std::span<const std::optional<Vec2>> fixed,
                                        std::span<const Vec2> extra = {}) const {
    std::vector<Vec2> positions(unknown_.size(), Vec2::Zero());
    for (std::size_t v = 0; v < unknown_.size(); ++v)
      if (unknown_[v] < 0) positions[v] = *fixed[v];
    if (num_free_ == 0 || solver_.info() != Eigen::Success) return positions;
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(num_free_, 2);
    if (!extra.empty())
      for (std::size_t v = 0; v < unknown_.size(); ++v)
        if (unknown_[v] >= 0) rhs.row(unknown_[v]) += extra[v].transpose();
    for (const auto& [row, towards] : couplings_) rhs.row(row) += fixed[static_cast<std::size_t>(towards)]->transpose();
    const Eigen::MatrixX2d solution = solver_.solve(rhs);
    for (std::size_t v = 0; v < unknown_.size(); ++v)
      if (unknown_[v] >= 0) positions[v] = solution.row(unknown_[v]).transpose();
    return positions;
  }

 private:
  std::vector<int> unknown_;
  int num_free_ = 0;
  std::vector<std::pair<int, int>> couplings_;  // (row of a free vertex, a fixed neighbour), once per edge
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

std::vector<bool> fixed_mask(std::span<const std::optional<Vec2>> fixed) {
  std::vector<bool> mask(fixed.size());
  for (std::size_t v = 0; v < fixed.size(); ++v) mask[v] = fixed[v].has_value();
  return mask;
}

}  // namespace

std::vector<Vec2> tutte_embedding(int num_vertices, std::span<const GraphEdge> edges,
                                  std::span<const std::optional<Vec2>> fixed) {
  const auto pinned = pin_unanchored_components(num_vertices, edges, fixed);
  return TutteSystem(num_vertices, edges, fixed_mask(pinned)).solve(pinned);
}

namespace {

std::vector<int> distinct_in_order(const std::vector<int>& cycle) {
  std::vector<int> distinct;
  for (int v : cycle) {
    if (std::find(distinct.begin(), distinct.end(), v) == distinct.end()) distinct.push_back(v);
  }
  return distinct;
}

// The first longest boundary loop, or (for a closed sheet) the first face with the most distinct vertices.
std::vector<int> choose_outer_cycle(const SheetDiagram& diagram) {
  std::vector<int> best;
  if (!diagram.boundary_loops.empty()) {
    for (const auto& loop : diagram.boundary_loops) {
      auto distinct = distinct_in_order(loop);
      if (distinct.size() > best.size()) best = std::move(distinct);
    }
    return best;
  }
  for (const DiagramFace& face : diagram.faces) {
    auto distinct = distinct_in_order(face.vertices);
    if (distinct.size() > best.size()) best = std::move(distinct);
  }
  return best;
}

bool has_coincident_points(const std::vector<Vec2>& positions);

bool is_annulus(const SheetDiagram& diagram) {
  return diagram.orientable && diagram.boundary_loops.size() == 2 && diagram.euler_characteristic() == 0;
}

DiagramLayoutKind layout_kind(const SheetDiagram& diagram) {
  if (diagram.boundary_loops.empty()) return DiagramLayoutKind::closed_outer_face;
  if (is_annulus(diagram)) return DiagramLayoutKind::annulus;
  const bool disk = diagram.boundary_loops.size() == 1 && diagram.euler_characteristic() == 1;
  return disk ? DiagramLayoutKind::disk : DiagramLayoutKind::longest_boundary_loop;
}

double tutte_energy(std::span<const GraphEdge> edges, const std::vector<Vec2>& positions) {
  double energy = 0;
  for (const GraphEdge& e : edges) energy += (positions[e.a] - positions[e.b]).squaredNorm();
  return energy;
}

// A sign per 2-cell that orients them all alike: cells that share a diagram edge run along it in opposite
// directions. The cells' vertex cycles follow each edge's star, in no common direction.
std::vector<int> coherent_face_signs(const SheetDiagram& diagram) {
  std::vector<std::vector<std::pair<int, int>>> faces_at_edge(diagram.edges.size());  // (face, +1/-1 along)
  for (std::size_t f = 0; f < diagram.faces.size(); ++f) {
    const DiagramFace& face = diagram.faces[f];
    for (std::size_t i = 0; i < face.edges.size(); ++i) {
      const auto e = static_cast<std::size_t>(face.edges[i]);
      if (e >= diagram.edges.size() || diagram.edges[e].a == diagram.edges[e].b) continue;
      const int from = face.vertices[i];
      faces_at_edge[e].emplace_back(static_cast<int>(f), from == diagram.edges[e].a ? 1 : -1);
    }
  }
  std::vector<int> sign(diagram.faces.size(), 0);
  std::vector<std::vector<std::pair<int, int>>> neighbours(diagram.faces.size());  // (face, relative sign)
  for (const auto& at : faces_at_edge)
    if (at.size() == 2) {
      // Coherent when the two run the edge in opposite directions: relative sign -(d0 * d1).
      const int relative = -at[0].second * at[1].second;
      neighbours[static_cast<std::size_t>(at[0].first)].emplace_back(at[1].first, relative);
      neighbours[static_cast<std::size_t>(at[1].first)].emplace_back(at[0].first, relative);
    }
  for (std::size_t start = 0; start < sign.size(); ++start) {
    if (sign[start] != 0) continue;
    sign[start] = 1;
    std::vector<int> stack{static_cast<int>(start)};
    while (!stack.empty()) {
      const auto f = static_cast<std::size_t>(stack.back());
      stack.pop_back();
      for (const auto& [g, relative] : neighbours[f])
        if (sign[static_cast<std::size_t>(g)] == 0) {
          sign[static_cast<std::size_t>(g)] = sign[f] * relative;
          stack.push_back(g);
        }
    }
  }
  return sign;
}

// The 2-cells folded over the others: coherently oriented, those whose signed area has the rarer sign.
std::size_t folded_faces(const SheetDiagram& diagram, const std::vector<int>& signs, const std::vector<Vec2>& positions) {
  std::size_t positive = 0, negative = 0;
  for (std::size_t f = 0; f < diagram.faces.size(); ++f) {
    const DiagramFace& face = diagram.faces[f];
    double area = 0;
    for (std::size_t i = 0; i < face.vertices.size(); ++i) {
      const Vec2& a = positions[face.vertices[i]];
      const Vec2& b = positions[face.vertices[(i + 1) % face.vertices.size()]];
      area += a.x() * b.y() - a.y() * b.x();
    }
    area *= signs[f];
    if (area > 1e-12) ++positive;
    else if (area < -1e-12) ++negative;
  }
  return std::min(positive, negative);
}

// The sides of the 2-cells by graph edge (the diagram's edges, then its boundary segments): each face at
// the edge, with +1 when the face, oriented by `signs`, runs it from a to b, -1 when from b to a.
std::vector<std::vector<std::pair<int, int>>> faces_at_graph_edges(const SheetDiagram& diagram,
                                                                   const std::vector<int>& signs) {
  const std::size_t num_edges = diagram.edges.size();
  std::vector<std::vector<std::pair<int, int>>> at(num_edges + diagram.boundary.size());
  for (std::size_t f = 0; f < diagram.faces.size(); ++f) {
    const DiagramFace& face = diagram.faces[f];
    for (std::size_t i = 0; i < face.edges.size(); ++i) {
      const auto e = static_cast<std::size_t>(face.edges[i]);
      if (e >= num_edges || diagram.edges[e].a == diagram.edges[e].b) continue;
      at[e].emplace_back(static_cast<int>(f), (face.vertices[i] == diagram.edges[e].a ? 1 : -1) * signs[f]);
    }
    if (face.boundary_segment >= 0 && static_cast<std::size_t>(face.boundary_segment) < diagram.boundary.size() &&
        !face.vertices.empty()) {  // closes the cycle, last vertex to first
      const auto segment = static_cast<std::size_t>(face.boundary_segment);
      const int from = face.vertices.back();
      at[num_edges + segment].emplace_back(static_cast<int>(f), (from == diagram.boundary[segment].a ? 1 : -1) * signs[f]);
    }
  }
  return at;
}

// A cut of the annulus from its inner loop to its outer one, as the turns the angle jumps by along each
// graph edge from a to b (0 off the cut): a shortest path of 2-cells from one with a side on the inner loop
// to one with a side on the outer, crossing each side on its way. Every cell then sums to 0 around its
// sides (one crossing in, one out) and each loop to one turn. Empty when there is no such path.
std::vector<int> annulus_cut(const SheetDiagram& diagram, const std::vector<std::vector<std::pair<int, int>>>& at,
                             const std::vector<int>& loop_of) {
  const std::size_t num_edges = diagram.edges.size();
  const auto loop_of_segment = [&](int segment) {
    if (segment < 0 || static_cast<std::size_t>(segment) >= diagram.boundary.size()) return 0;
    const BoundarySegment& s = diagram.boundary[static_cast<std::size_t>(segment)];
    return loop_of[s.a] == loop_of[s.b] ? loop_of[s.a] : 0;
  };
  std::vector<int> through(diagram.faces.size(), -2);  // the graph edge a cell was reached across, -1 a start
  std::vector<int> queue;
  for (std::size_t f = 0; f < diagram.faces.size(); ++f)
    if (diagram.faces[f].boundary_segment >= 0 && loop_of_segment(diagram.faces[f].boundary_segment) == 2) {
      through[f] = -1;
      queue.push_back(static_cast<int>(f));
    }
  int end = -1;
  for (std::size_t head = 0; head < queue.size() && end < 0; ++head) {
    const DiagramFace& face = diagram.faces[static_cast<std::size_t>(queue[head])];
    if (face.boundary_segment >= 0 && loop_of_segment(face.boundary_segment) == 1) {
      end = queue[head];
      break;
    }
    for (int e : face.edges) {
      if (e < 0 || static_cast<std::size_t>(e) >= num_edges || at[static_cast<std::size_t>(e)].size() != 2) continue;
      for (const auto& [g, direction] : at[static_cast<std::size_t>(e)])
        if (through[static_cast<std::size_t>(g)] == -2) {
          through[static_cast<std::size_t>(g)] = e;
          queue.push_back(g);
        }
    }
  }
  if (end < 0) return {};
  std::vector<int> jump(at.size(), 0);
  const auto direction_of = [&](std::size_t e, int f) {
    for (const auto& [g, direction] : at[e])
      if (g == f) return direction;
    return 0;
  };
  // Leaving a cell across a side it runs from a to b crosses that side from its left: +1 turn from a to b.
  const auto leave = [&](int f, std::size_t e) { jump[e] = direction_of(e, f); };
  leave(end, num_edges + static_cast<std::size_t>(diagram.faces[static_cast<std::size_t>(end)].boundary_segment));
  int f = end;
  while (through[static_cast<std::size_t>(f)] >= 0) {
    const auto e = static_cast<std::size_t>(through[static_cast<std::size_t>(f)]);
    const int previous = at[e][0].first == f ? at[e][1].first : at[e][0].first;
    leave(previous, e);
    f = previous;
  }
  const auto start = num_edges + static_cast<std::size_t>(diagram.faces[static_cast<std::size_t>(f)].boundary_segment);
  jump[start] = -direction_of(start, f);  // entering the first cell from the hole
  return jump;
}

// The angles (in turns) of a loop crossed by the cut at one of its segments: evenly spaced in the loop's
// order, from 0 at the segment's far end, in the direction that makes the loop one turn with the jump.
bool angles_of_loop(const std::vector<int>& loop, const SheetDiagram& diagram, const std::vector<int>& jump,
                    std::vector<double>& angle) {
  const std::size_t num_edges = diagram.edges.size(), n = loop.size();
  if (n < 3) return false;
  for (std::size_t s = 0; s < diagram.boundary.size(); ++s) {
    const int turns = jump[num_edges + s];
    if (turns == 0) continue;
    const int x = diagram.boundary[s].a, y = diagram.boundary[s].b;  // the angle jumps by `turns` from x to y
    const auto k = static_cast<std::size_t>(std::find(loop.begin(), loop.end(), y) - loop.begin());
    if (k == n || std::find(loop.begin(), loop.end(), x) == loop.end()) continue;  // the other loop's
    const bool forward = loop[(k + n - 1) % n] == x;
    if (!forward && loop[(k + 1) % n] != x) return false;
    for (std::size_t i = 0; i < n; ++i)
      angle[static_cast<std::size_t>(loop[forward ? (k + i) % n : (k + n - i) % n])] =
          static_cast<double>(turns) * static_cast<double>(i) / static_cast<double>(n);
    return true;
  }
  return false;
}

// A periodic Tutte embedding of the annulus (Gortler, Gotsman and Thurston, "Discrete one-forms on meshes
// and applications to 3D mesh parameterization", CAGD 23(2), 2006): each vertex between the loops at the
// mean of its neighbours in angle, on the annulus cut open, the angle jumping by one turn across the cut;
// the loops evenly spaced in their own order. In the flat cylinder (angle, depth) that is an embedding for
// a 3-connected diagram, whatever the annulus's width; the plane is that cylinder rolled up, with radius
// 1 - (1 - inner_radius) sqrt(depth). The square root: along the outer loop, flaps of the sheet have
// depths below 1e-3 (the rockerarm's), and a linear radius puts their cells in a band thinner than the
// bulge of the circle under their straight sides, which folds them (on the rockerarm the square root alone
// unfolds 6 of the 10 annuli that folded, these angles alone none, both together all 10). Turning the inner
// loop by c adds c times depth to every angle (depth is the harmonic function that is 1 on it): the turn
// taken is the one of least Dirichlet energy of the angle. Returns no positions when the annulus has no cut
// (never for a connected one) or a loop is not a simple cycle of 3 or more.
struct AnnulusDrawing {
  std::vector<Vec2> positions;
  std::size_t folds = 0;
};
std::optional<AnnulusDrawing> periodic_annulus(const SheetDiagram& diagram, std::span<const GraphEdge> graph,
                                               const TutteSystem& system, const std::vector<std::optional<Vec2>>& pinned,
                                               const std::vector<double>& depth, const std::vector<int>& signs) {
  const std::size_t n = diagram.vertices.size();
  std::vector<int> loop_of(n, 0);  // 1 outer, 2 inner
  for (int v : diagram.outer_cycle) loop_of[static_cast<std::size_t>(v)] = 1;
  for (int v : diagram.inner_cycle) loop_of[static_cast<std::size_t>(v)] = 2;
  const std::vector<int> jump = annulus_cut(diagram, faces_at_graph_edges(diagram, signs), loop_of);
  if (jump.empty()) return std::nullopt;
  std::vector<double> angle(n, 0.0);
  if (!angles_of_loop(diagram.outer_cycle, diagram, jump, angle) ||
      !angles_of_loop(diagram.inner_cycle, diagram, jump, angle))
    return std::nullopt;
  std::vector<std::optional<Vec2>> fixed(n);
  std::vector<Vec2> extra(n, Vec2::Zero());  // the cut's jumps at each vertex, in its equation
  for (std::size_t v = 0; v < n; ++v)
    if (pinned[v]) fixed[v] = Vec2(angle[v], 0);
  for (std::size_t e = 0; e < graph.size(); ++e) {
    extra[static_cast<std::size_t>(graph[e].a)].x() += jump[e];
    extra[static_cast<std::size_t>(graph[e].b)].x() -= jump[e];
  }
  const std::vector<Vec2> solved = system.solve(fixed, extra);
  // Lifted angle differences along the edges: a + c b for a turn c of the inner loop.
  std::vector<std::pair<double, double>> along(graph.size());
  double ab = 0, bb = 0;
  for (std::size_t e = 0; e < graph.size(); ++e) {
    const auto a = static_cast<std::size_t>(graph[e].a), b = static_cast<std::size_t>(graph[e].b);
    along[e] = {solved[b].x() - solved[a].x() + jump[e], depth[b] - depth[a]};
    ab += along[e].first * along[e].second;
    bb += along[e].second * along[e].second;
  }
  // Every turn is an embedding in the flat cylinder (a shear of it), but the more sheared, the longer the
  // angles the straight sides span in the plane, and they cross there without folding a cell: only the
  // least sheared turn is taken.
  const double turn = bb > 0 ? -ab / bb : 0.0;
  const double inner_radius = diagram.inner_radius;
  AnnulusDrawing drawing;
  drawing.positions.assign(n, Vec2::Zero());
  for (std::size_t v = 0; v < n; ++v) {
    if (pinned[v] && loop_of[v] == 0) continue;  // a piece no loop reaches: at the centre, as elsewhere
    const double theta = std::numbers::pi / 2 + 2 * std::numbers::pi * (solved[v].x() + turn * depth[v]);
    const double radius = 1 - (1 - inner_radius) * std::sqrt(std::clamp(depth[v], 0.0, 1.0));
    drawing.positions[v] = radius * Vec2(std::cos(theta), std::sin(theta));
  }
  drawing.folds = folded_faces(diagram, signs, drawing.positions);
  return drawing;
}

// An annulus: the outer loop on the unit circle, the inner on a smaller one. Tutte's embedding alone folds
// a narrow annulus: its ring edges pull the rings inward, past the inner circle. So only the angles come
// from Tutte; the radius comes from the harmonic function that is 0 on the outer loop and 1 on the inner
// (on a grid-like annulus, its rings evenly spaced). The inner loop is turned and directed so that the
// fewest cells fold, then so that the drawing is least stretched (Tutte energy). If cells still fold,
// the periodic embedding below is drawn too, and kept if fewer of its cells fold.
void lay_out_annulus(SheetDiagram& diagram, std::span<const GraphEdge> graph) {
  const int n = static_cast<int>(diagram.vertices.size());
  std::vector<int> first = distinct_in_order(diagram.boundary_loops[0]);
  std::vector<int> second = distinct_in_order(diagram.boundary_loops[1]);
  if (second.size() > first.size()) std::swap(first, second);
  diagram.outer_cycle = first;
  diagram.inner_cycle = second;
  const double share = static_cast<double>(second.size()) / static_cast<double>(first.size() + second.size());
  diagram.inner_radius = std::clamp(share, 0.25, 0.5);
  const auto outer = points_on_unit_circle(first.size());
  const auto inner = points_on_unit_circle(second.size());
  std::vector<std::optional<Vec2>> fixed(static_cast<std::size_t>(n));
  for (int v : first) fixed[static_cast<std::size_t>(v)] = Vec2::Zero();
  for (int v : second) fixed[static_cast<std::size_t>(v)] = Vec2(1, 0);
  const auto pinned = pin_unanchored_components(n, graph, fixed);
  const TutteSystem system(n, graph, fixed_mask(pinned));
  std::vector<double> depth(static_cast<std::size_t>(n));  // 0 on the outer loop, 1 on the inner
  const std::vector<Vec2> harmonic = system.solve(pinned);
  for (int v = 0; v < n; ++v) depth[static_cast<std::size_t>(v)] = harmonic[static_cast<std::size_t>(v)].x();
  std::vector<std::optional<Vec2>> candidate = pinned;
  for (std::size_t i = 0; i < first.size(); ++i) candidate[static_cast<std::size_t>(first[i])] = outer[i];
  const std::vector<int> signs = coherent_face_signs(diagram);
  const std::size_t turns = std::min<std::size_t>(second.size(), 48);
  std::size_t best_folds = std::numeric_limits<std::size_t>::max();
  double best_energy = std::numeric_limits<double>::infinity();
  for (int direction = 0; direction < 2; ++direction)
    for (std::size_t turn = 0; turn < turns; ++turn) {
      const std::size_t offset = turn * second.size() / turns;
      for (std::size_t i = 0; i < second.size(); ++i) {
        const std::size_t slot = (direction == 0 ? i : second.size() - i) + offset;
        candidate[static_cast<std::size_t>(second[i])] = diagram.inner_radius * inner[slot % second.size()];
      }
      std::vector<Vec2> positions = system.solve(candidate);
      for (int v = 0; v < n; ++v) {
        Vec2& p = positions[static_cast<std::size_t>(v)];
        if (!fixed[static_cast<std::size_t>(v)] && p.norm() > 0) {
          const double radius = 1 - (1 - diagram.inner_radius) * std::clamp(depth[static_cast<std::size_t>(v)], 0.0, 1.0);
          p *= radius / p.norm();
        }
      }
      const std::size_t folds = folded_faces(diagram, signs, positions);
      const double energy = tutte_energy(graph, positions);
      if (folds < best_folds || (folds == best_folds && energy < best_energy)) {
        best_folds = folds;
        best_energy = energy;
        diagram.positions = std::move(positions);
      }
    }
  if (best_folds > 0) {
    std::optional<AnnulusDrawing> periodic = periodic_annulus(diagram, graph, system, pinned, depth, signs);
    if (periodic && periodic->folds < best_folds) {
      best_folds = periodic->folds;
      diagram.positions = std::move(periodic->positions);
    }
  }
  diagram.layout_may_overlap = best_folds > 0 || has_coincident_points(diagram.positions) || has_crossing_edges(diagram);
}

bool is_planar_kind(const SheetDiagram& diagram) {
  const long long chi = diagram.euler_characteristic();
  if (!diagram.orientable) return false;
  return diagram.boundary_loops.empty() ? chi == 2 : diagram.boundary_loops.size() == 1 && chi == 1;
}

// Whether Tutte put two vertices (nearly) on one point: a non-planar sheet can pull many to the centre.
bool has_coincident_points(const std::vector<Vec2>& positions) {
  std::vector<std::pair<long long, long long>> cells;
  cells.reserve(positions.size());
  for (const Vec2& p : positions) cells.emplace_back(std::llround(p.x() * 1e4), std::llround(p.y() * 1e4));
  std::sort(cells.begin(), cells.end());
  return std::adjacent_find(cells.begin(), cells.end()) != cells.end();
}

// The free vertices in depth-first order along the edges between free vertices, from the smallest.
std::vector<int> free_vertices_in_walk_order(int n, std::span<const GraphEdge> edges, const std::vector<bool>& fixed) {
  std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(n));
  for (const GraphEdge& e : edges) {
    if (fixed[e.a] || fixed[e.b] || e.a == e.b) continue;
    neighbours[e.a].push_back(e.b);
    neighbours[e.b].push_back(e.a);
  }
  std::vector<int> order;
  std::vector<bool> seen(fixed);
  for (int start = 0; start < n; ++start) {
    std::vector<int> stack{start};
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      if (seen[v]) continue;
      seen[v] = true;
      order.push_back(v);
      for (auto it = neighbours[v].rbegin(); it != neighbours[v].rend(); ++it) stack.push_back(*it);
    }
  }
  return order;
}

// Fallback for a collapsed layout: the free vertices evenly on the circle of radius 1/2, in walk order.
void spread_free_vertices(std::vector<Vec2>& positions, std::span<const GraphEdge> edges, const std::vector<bool>& fixed) {
  const auto order = free_vertices_in_walk_order(static_cast<int>(positions.size()), edges, fixed);
  const auto ring = points_on_unit_circle(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) positions[order[i]] = 0.5 * ring[i];
}

// The sign of the turn a -> b -> c: +1 left, -1 right, 0 on one line.
int turn(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double cross = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  return (cross > 0) - (cross < 0);
}

// Whether segments pq and rs cross at a point inside both.
bool cross_properly(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& s) {
  return turn(p, q, r) * turn(p, q, s) < 0 && turn(r, s, p) * turn(r, s, q) < 0;
}

}  // namespace

bool has_crossing_edges(const SheetDiagram& diagram) {
  std::vector<GraphEdge> segments;
  segments.reserve(diagram.edges.size() + diagram.boundary.size());
  for (const DiagramEdge& e : diagram.edges) segments.push_back({e.a, e.b});
  for (const BoundarySegment& s : diagram.boundary) segments.push_back({s.a, s.b});
  const std::vector<Vec2>& at = diagram.positions;
  if (segments.size() < 2 || at.size() != diagram.vertices.size()) return false;
  // Buckets of a grid over the layout's bounding box, about one segment each; a segment goes into every
  // bucket its bounding box meets, and only segments sharing a bucket are compared.
  Vec2 low = at.front(), high = at.front();
  for (const Vec2& p : at) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const auto side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(segments.size()))));
  const Vec2 extent = (high - low).cwiseMax(Vec2::Constant(1e-300));
  const auto cell = [&](const Vec2& p, int axis) {
    return std::clamp(static_cast<int>((p[axis] - low[axis]) / extent[axis] * side), 0, side - 1);
  };
  std::vector<std::vector<int>> buckets(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Vec2& p = at[static_cast<std::size_t>(segments[i].a)];
    const Vec2& q = at[static_cast<std::size_t>(segments[i].b)];
    for (int x = cell(p.cwiseMin(q), 0); x <= cell(p.cwiseMax(q), 0); ++x)
      for (int y = cell(p.cwiseMin(q), 1); y <= cell(p.cwiseMax(q), 1); ++y)
        buckets[static_cast<std::size_t>(x) * static_cast<std::size_t>(side) + static_cast<std::size_t>(y)].push_back(static_cast<int>(i));
  }
  for (const std::vector<int>& bucket : buckets)
    for (std::size_t i = 0; i < bucket.size(); ++i)
      for (std::size_t j = i + 1; j < bucket.size(); ++j) {
        const GraphEdge& e = segments[static_cast<std::size_t>(bucket[i])];
        const GraphEdge& f = segments[static_cast<std::size_t>(bucket[j])];
        if (e.a == f.a || e.a == f.b || e.b == f.a || e.b == f.b) continue;
        if (cross_properly(at[static_cast<std::size_t>(e.a)], at[static_cast<std::size_t>(e.b)],
                           at[static_cast<std::size_t>(f.a)], at[static_cast<std::size_t>(f.b)]))
          return true;
      }
  return false;
}

void lay_out_sheet_diagram(SheetDiagram& diagram) {
  const int n = static_cast<int>(diagram.vertices.size());
  diagram.layout = layout_kind(diagram);
  diagram.spread_inner_ring = false;
  diagram.inner_cycle.clear();
  diagram.inner_radius = 0;
  if (diagram.layout == DiagramLayoutKind::annulus) {
    std::vector<GraphEdge> graph;
    graph.reserve(diagram.edges.size() + diagram.boundary.size());
    for (const DiagramEdge& e : diagram.edges) graph.push_back({e.a, e.b});
    for (const BoundarySegment& s : diagram.boundary) graph.push_back({s.a, s.b});
    lay_out_annulus(diagram, graph);
    return;
  }
  diagram.outer_cycle = choose_outer_cycle(diagram);
  if (diagram.outer_cycle.empty()) {  // no cells at all: a ring of the vertices
    diagram.outer_cycle.resize(static_cast<std::size_t>(n));
    std::iota(diagram.outer_cycle.begin(), diagram.outer_cycle.end(), 0);
  }
  std::vector<std::optional<Vec2>> fixed(static_cast<std::size_t>(n));
  const auto circle = points_on_unit_circle(diagram.outer_cycle.size());
  for (std::size_t i = 0; i < circle.size(); ++i) fixed[static_cast<std::size_t>(diagram.outer_cycle[i])] = circle[i];
  std::vector<GraphEdge> graph;
  graph.reserve(diagram.edges.size() + diagram.boundary.size());
  for (const DiagramEdge& e : diagram.edges) graph.push_back({e.a, e.b});
  for (const BoundarySegment& s : diagram.boundary) graph.push_back({s.a, s.b});
  diagram.positions = tutte_embedding(n, graph, fixed);
  // An outer cycle of fewer than 3 corners is a degenerate polygon: it overlaps only if vertices lie off it
  // (with every vertex on it, the edges are arcs between those points, drawn apart in face order).
  const bool degenerate_outer = diagram.outer_cycle.size() < 3 && diagram.outer_cycle.size() < static_cast<std::size_t>(n);
  diagram.layout_may_overlap = !is_planar_kind(diagram) || degenerate_outer;
  if (diagram.layout_may_overlap && has_coincident_points(diagram.positions)) {
    std::vector<bool> on_circle(static_cast<std::size_t>(n), false);
    for (int v : diagram.outer_cycle) on_circle[static_cast<std::size_t>(v)] = true;
    spread_free_vertices(diagram.positions, graph, on_circle);
    diagram.spread_inner_ring = true;
  }
  if (!diagram.layout_may_overlap) diagram.layout_may_overlap = has_crossing_edges(diagram);
}

}  // namespace hexdual
