// Layout of a sheet diagram: an outer cycle on the unit circle, Tutte's barycentric embedding inside.
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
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

std::vector<Vec2> tutte_embedding(int num_vertices, std::span<const GraphEdge> edges,
                                  std::span<const std::optional<Vec2>> fixed) {
  const auto pinned = pin_unanchored_components(num_vertices, edges, fixed);
  std::vector<int> unknown(static_cast<std::size_t>(num_vertices), -1);
  int num_free = 0;
  for (int v = 0; v < num_vertices; ++v) {
    if (!pinned[static_cast<std::size_t>(v)]) unknown[static_cast<std::size_t>(v)] = num_free++;
  }
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(num_free, 2);
  auto pull = [&](int v, int towards) {  // v's row: deg(v) x_v - sum x_neighbour = 0
    const int row = unknown[static_cast<std::size_t>(v)];
    if (row < 0) return;
    entries.emplace_back(row, row, 1.0);
    const int column = unknown[static_cast<std::size_t>(towards)];
    if (column >= 0) {
      entries.emplace_back(row, column, -1.0);
    } else {
      rhs.row(row) += pinned[static_cast<std::size_t>(towards)]->transpose();
    }
  };
  for (const GraphEdge& e : edges) {
    if (e.a == e.b) continue;
    pull(e.a, e.b);
    pull(e.b, e.a);
  }
  std::vector<Vec2> positions(static_cast<std::size_t>(num_vertices), Vec2::Zero());
  for (int v = 0; v < num_vertices; ++v) {
    if (pinned[static_cast<std::size_t>(v)]) positions[static_cast<std::size_t>(v)] = *pinned[static_cast<std::size_t>(v)];
  }
  if (num_free == 0) return positions;
  Eigen::SparseMatrix<double> laplacian(num_free, num_free);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success) return positions;
  const Eigen::MatrixX2d solution = solver.solve(rhs);
  for (int v = 0; v < num_vertices; ++v) {
    const int row = unknown[static_cast<std::size_t>(v)];
    if (row >= 0) positions[static_cast<std::size_t>(v)] = solution.row(row).transpose();
  }
  return positions;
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

DiagramLayoutKind layout_kind(const SheetDiagram& diagram) {
  if (diagram.boundary_loops.empty()) return DiagramLayoutKind::closed_outer_face;
  const bool disk = diagram.boundary_loops.size() == 1 && diagram.euler_characteristic() == 1;
  return disk ? DiagramLayoutKind::disk : DiagramLayoutKind::longest_boundary_loop;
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

}  // namespace

void lay_out_sheet_diagram(SheetDiagram& diagram) {
  const int n = static_cast<int>(diagram.vertices.size());
  diagram.layout = layout_kind(diagram);
  diagram.spread_inner_ring = false;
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
  diagram.layout_may_overlap = !is_planar_kind(diagram) || diagram.outer_cycle.size() < 3;
  if (diagram.layout_may_overlap && has_coincident_points(diagram.positions)) {
    std::vector<bool> on_circle(static_cast<std::size_t>(n), false);
    for (int v : diagram.outer_cycle) on_circle[static_cast<std::size_t>(v)] = true;
    spread_free_vertices(diagram.positions, graph, on_circle);
    diagram.spread_inner_ring = true;
  }
}

}  // namespace hexdual
