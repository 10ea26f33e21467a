#include "hexdual/generate/bern_flip.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexdual/topology/hex_reference_element.h"
#include "test_support.h"

namespace hexdual {
namespace {

// The table of docs/bern-flips.md, one row per side: the independent reference for the counts.
struct Expected {
  const char* name;
  std::size_t vertices, edges, quads, hexes, boundary_quads, interior_vertices;
};

constexpr std::array<Expected, 12> table{{
    {"30", 8, 12, 6, 1, 6, 0},     {"03", 16, 32, 24, 7, 6, 8},
    {"20", 12, 20, 11, 2, 10, 0},  {"02", 16, 32, 23, 6, 10, 4},
    {"10", 14, 25, 15, 3, 12, 0},  {"01", 16, 31, 21, 5, 12, 2},
    {"21", 16, 28, 16, 3, 14, 0},  {"12", 16, 32, 22, 5, 14, 0},
    {"11a", 16, 30, 19, 4, 14, 0}, {"11b", 16, 30, 19, 4, 14, 0},
    {"00a", 15, 28, 18, 4, 12, 1}, {"00b", 15, 28, 18, 4, 12, 1},
}};

using Point = std::array<double, 3>;
using HexByPoints = std::array<Point, 8>;  // sorted, so that corner order does not matter

Point point(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

std::size_t interior_vertex_count(const HexMesh& mesh) {
  std::set<VertexHandle> on_boundary;
  for (QuadHandle q : mesh.topology().boundary_quads())
    for (VertexHandle v : mesh.topology().quad_vertices(q)) on_boundary.insert(v);
  return mesh.topology().num_vertices() - on_boundary.size();
}

std::multiset<std::array<Point, 4>> boundary_by_points(const HexMesh& mesh) {
  std::multiset<std::array<Point, 4>> quads;
  for (QuadHandle q : mesh.topology().boundary_quads()) {
    std::array<Point, 4> corners;
    for (int i = 0; i < 4; ++i) corners[i] = point(mesh.position(mesh.topology().quad_vertices(q)[i]));
    std::sort(corners.begin(), corners.end());
    quads.insert(corners);
  }
  return quads;
}

std::set<HexByPoints> hexes_by_points(const std::vector<Point>& points, const std::vector<std::array<std::size_t, 8>>& hexes) {
  std::set<HexByPoints> result;
  for (const auto& hex : hexes) {
    HexByPoints corners;
    for (int c = 0; c < 8; ++c) corners[c] = points[hex[c]];
    std::sort(corners.begin(), corners.end());
    result.insert(corners);
  }
  return result;
}

// A MEDIT file as plain lists: points, and hexes by 0-based corner index in file order.
struct MeditMesh {
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 8>> hexes;
};

MeditMesh read_medit_by_hand(const std::filesystem::path& path) {
  std::ifstream in(path);
  MeditMesh mesh;
  std::string word;
  while (in >> word) {
    if (word == "Vertices") {
      std::size_t n = 0;
      in >> n;
      mesh.points.resize(n);
      int ref = 0;
      for (Point& p : mesh.points) in >> p[0] >> p[1] >> p[2] >> ref;
    } else if (word == "Hexahedra") {
      std::size_t n = 0;
      in >> n;
      mesh.hexes.resize(n);
      int ref = 0;
      for (auto& hex : mesh.hexes) {
        for (std::size_t& c : hex) {
          in >> c;
          --c;
        }
        in >> ref;
      }
    }
  }
  return mesh;
}

MeditMesh as_lists(const HexMesh& mesh) {
  MeditMesh lists;
  for (VertexHandle v : mesh.topology().vertices()) lists.points.push_back(point(mesh.position(v)));
  for (HexHandle h : mesh.topology().hexes()) {
    std::array<std::size_t, 8> corners;
    for (int c = 0; c < 8; ++c) corners[c] = mesh.topology().hex_vertices(h)[c].index();
    lists.hexes.push_back(corners);
  }
  return lists;
}

class BernFlipSide : public ::testing::TestWithParam<Expected> {};

TEST_P(BernFlipSide, CountsMatchTheTable) {
  const Expected& row = GetParam();
  const HexMesh mesh = make_bern_flip_side(row.name);
  const HexTopology& t = mesh.topology();
  EXPECT_EQ(t.num_vertices(), row.vertices);
  EXPECT_EQ(t.num_edges(), row.edges);
  EXPECT_EQ(t.num_quads(), row.quads);
  EXPECT_EQ(t.num_hexes(), row.hexes);
  EXPECT_EQ(t.boundary_quads().size(), row.boundary_quads);
  EXPECT_EQ(interior_vertex_count(mesh), row.interior_vertices);
}

TEST_P(BernFlipSide, EveryCornerJacobianIsPositive) {
  const HexMesh mesh = make_bern_flip_side(GetParam().name);
  for (HexHandle h : mesh.topology().hexes()) {
    const auto corners = mesh.hex_corners(h);
    for (int c = 0; c < 8; ++c) {
      Eigen::Matrix3d frame;
      for (int i = 0; i < 3; ++i) frame.col(i) = corners[reference_hex::corner_neighbours[c][i]] - corners[c];
      EXPECT_GT(frame.determinant(), 0.0) << "hex " << h.index() << " corner " << c;
    }
  }
}

TEST_P(BernFlipSide, HasTheSameBoundaryAsTheOtherSide) {
  const std::string_view name = GetParam().name;
  const std::string_view other = bern_flip_other_side(name);
  EXPECT_NE(other, name);
  EXPECT_EQ(bern_flip_other_side(other), name);
  EXPECT_EQ(boundary_by_points(make_bern_flip_side(name)), boundary_by_points(make_bern_flip_side(other)));
}

TEST_P(BernFlipSide, SharesNoHexWithTheOtherSide) {
  const std::string_view name = GetParam().name;
  const MeditMesh mine = as_lists(make_bern_flip_side(name));
  const MeditMesh other = as_lists(make_bern_flip_side(bern_flip_other_side(name)));
  const auto a = hexes_by_points(mine.points, mine.hexes);
  const auto b = hexes_by_points(other.points, other.hexes);
  for (const HexByPoints& hex : a) EXPECT_FALSE(b.count(hex));
  EXPECT_EQ(a.size(), mine.hexes.size());
}

TEST_P(BernFlipSide, EqualsTheConvexFileAsASetOfHexes) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const std::string name = GetParam().name;
  const MeditMesh file = read_medit_by_hand(test::shared_data() / "bern-flips-convex" / ("side_" + name + ".mesh"));
  ASSERT_EQ(file.hexes.size(), GetParam().hexes);
  const MeditMesh mine = as_lists(make_bern_flip_side(name));
  EXPECT_EQ(hexes_by_points(mine.points, mine.hexes), hexes_by_points(file.points, file.hexes));
}

// Stronger: the same vertex and hex numbering and corner order, so that the compositions in
// docs/bern-flips.md (written in the files' vN and Hk) apply to the generated sides as they stand.
TEST_P(BernFlipSide, NumbersVerticesAndHexesAsTheConvexFile) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  const std::string name = GetParam().name;
  const MeditMesh file = read_medit_by_hand(test::shared_data() / "bern-flips-convex" / ("side_" + name + ".mesh"));
  const MeditMesh mine = as_lists(make_bern_flip_side(name));
  EXPECT_EQ(mine.points, file.points);
  EXPECT_EQ(mine.hexes, file.hexes);
}

INSTANTIATE_TEST_SUITE_P(Table, BernFlipSide, ::testing::ValuesIn(table),
                         [](const auto& info) { return std::string("side_") + info.param.name; });

TEST(BernFlip, NamesAreTheTwelveSidesInPairs) {
  const std::vector<std::string> names = bern_flip_side_names();
  ASSERT_EQ(names.size(), table.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(names[i], table[i].name);
  for (std::size_t i = 0; i < names.size(); i += 2) EXPECT_EQ(bern_flip_other_side(names[i]), names[i + 1]);
}

TEST(BernFlip, UnknownNamesAreRejectedWithTheValidOnes) {
  for (const char* bad : {"", "31", "11", "00c"}) {
    try {
      (void)make_bern_flip_side(bad);
      ADD_FAILURE() << "no exception for \"" << bad << "\"";
    } catch (const std::invalid_argument& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("30, 03, 20, 02, 10, 01, 21, 12, 11a, 11b, 00a, 00b"), std::string::npos) << message;
    }
    EXPECT_THROW((void)bern_flip_other_side(bad), std::invalid_argument);
  }
}

}  // namespace
}  // namespace hexdual
