#include "hexdual/generate/bern_flip.h"

#include <algorithm>
#include <array>
#include <Eigen/LU>
#include <stdexcept>

#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/topology/hex_reference_element.h"

namespace hexdual {

namespace {

// The role of one of the axes 1..3 in the side that holds the outer facet x_4 = 1.
enum class AxisRole { neither, both, split_at_one };

struct Flip {
  std::string_view outer_side;  // holds facet x_4 = 1
  std::string_view inner_side;  // holds facet x_4 = 0
  std::array<AxisRole, 3> roles;
};

constexpr AxisRole N = AxisRole::neither, B = AxisRole::both, S = AxisRole::split_at_one;

constexpr std::array<Flip, 6> flips{{
    {"30", "03", {N, N, N}},
    {"20", "02", {N, N, S}},
    {"10", "01", {N, S, S}},
    {"21", "12", {N, N, B}},
    {"11b", "11a", {N, B, S}},
    {"00b", "00a", {S, S, S}},
}};

struct Facet {
  int axis;   // 0..3 for x_1..x_4
  int value;  // 0 or 1
};

using CubeVertex = std::array<int, 4>;  // a vertex of {0,1}^4

std::string valid_names() {
  std::string list;
  for (const std::string& name : bern_flip_side_names()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

[[noreturn]] void unknown_side(std::string_view name) {
  throw std::invalid_argument("unknown Bern flip side \"" + std::string(name) + "\"; valid names: " + valid_names());
}

// The flip that has `name` as a side, and whether it is the outer side.
std::pair<const Flip*, bool> find_flip(std::string_view name) {
  for (const Flip& flip : flips) {
    if (flip.outer_side == name) return {&flip, true};
    if (flip.inner_side == name) return {&flip, false};
  }
  unknown_side(name);
}

std::vector<Facet> outer_side_facets(const Flip& flip) {
  std::vector<Facet> facets;
  for (int axis = 0; axis < 3; ++axis) {
    if (flip.roles[axis] == AxisRole::both) facets.insert(facets.end(), {{axis, 0}, {axis, 1}});
    if (flip.roles[axis] == AxisRole::split_at_one) facets.push_back({axis, 1});
  }
  facets.push_back({3, 1});
  return facets;
}

// The facets of the side, in the order of the files: by axis, x_i = 0 first (the outer facet is axis 4's
// only one in either side, so its place needs no rule).
std::vector<Facet> side_facets(const Flip& flip, bool outer) {
  const std::vector<Facet> outer_facets = outer_side_facets(flip);
  if (outer) return outer_facets;
  std::vector<Facet> complement;
  for (int axis = 0; axis < 4; ++axis)
    for (int value = 0; value < 2; ++value) {
      const bool in_outer = std::any_of(outer_facets.begin(), outer_facets.end(),
                                        [&](const Facet& f) { return f.axis == axis && f.value == value; });
      if (!in_outer) complement.push_back({axis, value});
    }
  return complement;
}

Vec3 embed(const Flip& flip, const CubeVertex& x) {
  Vec3 p;
  const double outer = x[3];
  for (int k = 0; k < 3; ++k) {
    const double sign = 2.0 * x[k] - 1.0;
    switch (flip.roles[k]) {
      case AxisRole::neither: p[k] = (1.0 + outer) * sign; break;
      case AxisRole::both: p[k] = (2.0 - outer) * sign; break;
      case AxisRole::split_at_one: p[k] = sign + 0.5 - outer; break;
    }
  }
  return p;
}

// The files' vertex order: x_1, x_2, x_3 most significant first, then x_4 = 1 (outer) before x_4 = 0.
int file_rank(const CubeVertex& x) { return 8 * x[0] + 4 * x[1] + 2 * x[2] + (1 - x[3]); }

CubeVertex vertex_of_rank(int rank) { return {(rank >> 3) & 1, (rank >> 2) & 1, (rank >> 1) & 1, 1 - (rank & 1)}; }

// The 8 corners of a facet in VTK order along its free axes (u, v, w), lowest axis first; along axis 4 the
// corners go from the outer cube (x_4 = 1) to the inner one, as in the files.
std::array<CubeVertex, 8> facet_corners(const Facet& facet, bool swap_uv) {
  std::array<int, 3> free{};
  for (int axis = 0, n = 0; axis < 4; ++axis)
    if (axis != facet.axis) free[n++] = axis;
  if (swap_uv) std::swap(free[0], free[1]);
  constexpr std::array<std::array<int, 3>, 8> unit_corners{
      {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  std::array<CubeVertex, 8> corners{};
  for (int c = 0; c < 8; ++c) {
    corners[c][facet.axis] = facet.value;
    for (int i = 0; i < 3; ++i) corners[c][free[i]] = free[i] == 3 ? 1 - unit_corners[c][i] : unit_corners[c][i];
  }
  return corners;
}

double corner_zero_jacobian(const Flip& flip, const std::array<CubeVertex, 8>& corners) {
  const auto& n = reference_hex::corner_neighbours[0];
  const Vec3 origin = embed(flip, corners[0]);
  Eigen::Matrix3d frame;
  for (int i = 0; i < 3; ++i) frame.col(i) = embed(flip, corners[n[i]]) - origin;
  return frame.determinant();
}

std::array<CubeVertex, 8> oriented_corners(const Flip& flip, const Facet& facet) {
  const auto corners = facet_corners(facet, false);
  return corner_zero_jacobian(flip, corners) > 0.0 ? corners : facet_corners(facet, true);
}

HexMeshSource side_source(const Flip& flip, bool outer) {
  std::vector<std::array<CubeVertex, 8>> hexes;
  for (const Facet& facet : side_facets(flip, outer)) hexes.push_back(oriented_corners(flip, facet));

  std::array<bool, 16> used{};
  for (const auto& hex : hexes)
    for (const CubeVertex& x : hex) used[file_rank(x)] = true;
  HexMeshSource source;
  std::array<std::uint32_t, 16> point_of_rank{};
  for (int rank = 0; rank < 16; ++rank) {
    if (!used[rank]) continue;
    point_of_rank[rank] = static_cast<std::uint32_t>(source.points.size());
    source.points.push_back(embed(flip, vertex_of_rank(rank)));
  }
  for (const auto& hex : hexes) {
    std::array<std::uint32_t, 8> corners{};
    for (int c = 0; c < 8; ++c) corners[c] = point_of_rank[file_rank(hex[c])];
    source.hexes.push_back(corners);
  }
  return source;
}

}  // namespace

std::vector<std::string> bern_flip_side_names() {
  return {"30", "03", "20", "02", "10", "01", "21", "12", "11a", "11b", "00a", "00b"};
}

std::string_view bern_flip_other_side(std::string_view name) {
  const auto [flip, outer] = find_flip(name);
  return outer ? flip->inner_side : flip->outer_side;
}

HexMesh make_bern_flip_side(std::string_view name) {
  const auto [flip, outer] = find_flip(name);
  BuildResult built = build_hex_mesh(side_source(*flip, outer));
  if (!built.findings.empty()) throw std::logic_error("make_bern_flip_side: " + built.findings.front().message);
  return std::move(built.mesh);
}

}  // namespace hexdual
