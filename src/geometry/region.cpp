#include "hexdual/geometry/region.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace hexdual {

namespace {

bool has_distinct_corners(const HexTopology& topology, HexHandle h) {
  std::array<VertexHandle, 8> corners;
  std::ranges::copy(topology.hex_vertices(h), corners.begin());
  std::ranges::sort(corners);
  return std::ranges::adjacent_find(corners) == corners.end();
}

// The outward unit normal of local face f of h (the reference element lists each face with its outward
// normal by the right-hand rule), or nothing for a face of (nearly) zero area.
std::optional<Vec3> outward_normal(const HexMesh& mesh, HexHandle h, int face) {
  const auto v = hex_face_vertices(mesh.topology(), h, face);
  const Vec3 n = (mesh.position(v[2]) - mesh.position(v[0])).cross(mesh.position(v[3]) - mesh.position(v[1]));
  const double length = n.norm();
  if (!(length > 0.0) || !std::isfinite(length)) return std::nullopt;
  return n / length;
}

// The directions a boundary vertex may move in given the normals of its boundary quads (see region.h):
// two for a smooth spot, one along a crease, none at a corner.
std::vector<Vec3> sliding_directions(const std::vector<Vec3>& normals, double cos_feature) {
  std::vector<std::vector<Vec3>> groups;
  for (const Vec3& n : normals) {
    auto group = std::ranges::find_if(groups, [&](const auto& g) { return g.front().dot(n) >= cos_feature; });
    if (group == groups.end())
      groups.push_back({n});
    else
      group->push_back(n);
  }
  auto mean = [](const std::vector<Vec3>& g) {
    Vec3 sum = Vec3::Zero();
    for (const Vec3& n : g) sum += n;
    return sum;
  };
  if (groups.size() == 1) {
    const Vec3 n = mean(groups[0]);
    if (!(n.norm() > 1e-9)) return {};
    const Vec3 unit = n.normalized();
    // Any orthonormal pair normal to `unit`.
    const Vec3 helper = std::abs(unit.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    const Vec3 t1 = unit.cross(helper).normalized();
    return {t1, unit.cross(t1)};
  }
  if (groups.size() == 2) {
    const Vec3 line = mean(groups[0]).normalized().cross(mean(groups[1]).normalized());
    if (!(line.norm() > 1e-9)) return {};
    return {line.normalized()};
  }
  return {};
}

// A boundary vertex on the outline of a labelled boundary region (a boundary condition) may only slide
// along that outline, so that smoothing keeps the outline exactly: along the line its two outline edges
// make where they are straight (to rounding), and that line lies in the directions the geometry allows.
// Anywhere else (a junction of outlines, a bend however slight, a curved outline, an outline across a
// crease) it stays put: sliding along a chord would move the outline.
std::vector<Vec3> along_label_outline(const HexMesh& mesh, VertexHandle v, const std::vector<VertexHandle>& outline,
                                      const std::vector<Vec3>& directions) {
  constexpr double straight = 1e-9;  // |sin| of the angle between the two edges, and off the allowed plane
  if (outline.size() != 2 || directions.empty()) return {};
  const Vec3 a = mesh.position(outline[0]) - mesh.position(v);
  const Vec3 b = mesh.position(outline[1]) - mesh.position(v);
  if (!(a.norm() > 0.0 && b.norm() > 0.0)) return {};
  const Vec3 ua = a.normalized(), ub = b.normalized();
  if (ua.dot(ub) >= 0.0 || ua.cross(ub).norm() > straight) return {};  // the outline bends here
  const Vec3 line = (ua - ub).normalized();
  Vec3 allowed = Vec3::Zero();  // the line's part in the directions the geometry allows
  for (const Vec3& d : directions) allowed += line.dot(d) * d;
  if ((allowed - line).norm() > straight) return {};
  return {line};
}

}  // namespace

std::vector<HexHandle> grow_by_rings(const HexTopology& topology, std::span<const HexHandle> seeds, int rings) {
  if (rings < 0) throw std::invalid_argument("rings must be >= 0, not " + std::to_string(rings));
  std::unordered_set<std::uint32_t> in_region;
  std::unordered_set<std::uint32_t> seen_vertices;
  std::vector<HexHandle> region;
  std::vector<HexHandle> frontier;
  for (HexHandle h : seeds)
    if (topology.is_alive(h) && in_region.insert(h.index()).second) frontier.push_back(h);
  region = frontier;
  for (int ring = 0; ring < rings && !frontier.empty(); ++ring) {
    std::vector<HexHandle> next;
    for (HexHandle h : frontier)
      for (VertexHandle v : topology.hex_vertices(h)) {
        if (!seen_vertices.insert(v.index()).second) continue;
        for (HexHandle around : topology.hexes_at_vertex(v))
          if (in_region.insert(around.index()).second) next.push_back(around);
      }
    region.insert(region.end(), next.begin(), next.end());
    frontier = std::move(next);
  }
  std::ranges::sort(region);
  return region;
}

std::vector<HexHandle> touched_hexes(const HexTopology& topology, const TopologyChange& change) {
  std::vector<HexHandle> seeds;
  for (HexHandle h : change.created_hexes)
    if (topology.is_alive(h)) seeds.push_back(h);
  for (HexHandle h : change.modified_hexes)
    if (topology.is_alive(h)) seeds.push_back(h);
  std::ranges::sort(seeds);
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  return seeds;
}

SmoothingRegion make_region(const HexMesh& mesh, std::span<const HexHandle> seeds, const RegionOptions& options) {
  if (!(options.feature_angle_degrees > 0.0 && options.feature_angle_degrees < 180.0))
    throw std::invalid_argument("the feature angle must be in (0, 180) degrees");
  const HexTopology& topology = mesh.topology();
  SmoothingRegion region;
  region.hexes = grow_by_rings(topology, seeds, options.rings);
  const std::unordered_set<std::uint32_t> in_region = [&] {
    std::unordered_set<std::uint32_t> set;
    for (HexHandle h : region.hexes) set.insert(h.index());
    return set;
  }();

  // Every vertex of the region, whether it must stay put, and the outward normals of its boundary quads.
  struct VertexInfo {
    bool fixed = false;
    bool boundary = false;
    std::vector<Vec3> normals;
    std::vector<VertexHandle> outline;  // neighbours along edges between boundary quads of different labels
  };
  std::unordered_map<std::uint32_t, VertexInfo> vertices;
  std::unordered_map<EdgeHandle, std::vector<int>> boundary_edge_labels;  // with quad labels only
  for (HexHandle h : region.hexes) {
    const bool distinct = has_distinct_corners(topology, h);
    for (VertexHandle v : topology.hex_vertices(h)) vertices[v.index()].fixed |= !distinct;
    for (int face = 0; face < 6; ++face) {
      const QuadHandle q = topology.hex_quads(h)[face];
      if (!topology.is_boundary(q)) continue;
      const std::optional<Vec3> normal = outward_normal(mesh, h, face);
      for (VertexHandle v : hex_face_vertices(topology, h, face)) {
        VertexInfo& info = vertices[v.index()];
        info.boundary = true;
        if (normal) info.normals.push_back(*normal);
      }
      if (mesh.has_quad_labels())
        for (EdgeHandle e : topology.quad_edges(q)) boundary_edge_labels[e].push_back(mesh.quad_label(q));
    }
  }
  for (const auto& [e, labels] : boundary_edge_labels) {
    if (std::ranges::adjacent_find(labels, std::ranges::not_equal_to{}) == labels.end()) continue;  // one label
    const auto ends = topology.edge_vertices(e);
    vertices[ends[0].index()].outline.push_back(ends[1]);
    vertices[ends[1].index()].outline.push_back(ends[0]);
  }
  const double cos_feature = std::cos(options.feature_angle_degrees * std::numbers::pi / 180.0);
  for (auto& [index, info] : vertices) {
    const VertexHandle v(index);
    if (info.fixed) continue;
    const auto around = topology.hexes_at_vertex(v);
    if (!std::ranges::all_of(around, [&](HexHandle h) { return in_region.contains(h.index()); })) continue;
    if (!info.boundary) {
      region.free_vertices.push_back(v);
    } else if (options.slide_boundary) {
      std::vector<Vec3> directions = sliding_directions(info.normals, cos_feature);
      if (!info.outline.empty()) directions = along_label_outline(mesh, v, info.outline, directions);
      if (!directions.empty()) region.sliding_vertices.push_back({v, std::move(directions)});
    }
  }
  std::ranges::sort(region.free_vertices);
  std::ranges::sort(region.sliding_vertices, {}, &SlidingVertex::vertex);
  return region;
}

SmoothingRegion region_of_change(const HexMesh& mesh, const TopologyChange& change, const RegionOptions& options) {
  const std::vector<HexHandle> seeds = touched_hexes(mesh.topology(), change);
  return make_region(mesh, seeds, options);
}

SmoothingRegion whole_mesh_region(const HexMesh& mesh, const RegionOptions& options) {
  std::vector<HexHandle> all(mesh.topology().hexes().begin(), mesh.topology().hexes().end());
  RegionOptions no_growth = options;
  no_growth.rings = 0;
  return make_region(mesh, all, no_growth);
}

}  // namespace hexdual
