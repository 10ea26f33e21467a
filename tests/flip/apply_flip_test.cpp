// Flips applied in place: on the sides themselves, on the convex and MOAB files, inside grids (the rest
// untouched, the whole a valid cell complex), chains of flips, parity, and all-or-nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <stdexcept>

#include "hexdual/flip/apply_flip.h"
#include "hexdual/flip/flip_place.h"
#include "hexdual/flip/flip_recipe.h"
#include "hexdual/flip/reverse_flip_recipe.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/generate/pad_boundary.h"
#include "hexdual/io/mesh_io.h"
#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/mesh/mesh_isomorphism.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/topology/isomorphism.h"
#include "hexdual/validate/validate.h"
#include "ops/ops_test_support.h"
#include "test_support.h"

namespace hexdual {
namespace {

using test::counts;
using test::fingerprint;
using test::topology_errors;

const std::vector<std::string> sides_with_recipes{"30", "03", "20", "02", "10", "01",
                                                  "21", "12", "11a", "11b", "00a", "00b"};

FlipResult flip_only_place(HexMesh& mesh, const std::string& side) {
  const std::vector<FlipPlace> places = find_flip_places(mesh, side);
  if (places.size() != 1) throw std::runtime_error(side + " occurs " + std::to_string(places.size()) + " times");
  return apply_flip(mesh, places.front());
}

std::multiset<std::array<VertexHandle, 8>> corner_lists(const HexMesh& mesh, const std::set<HexHandle>& leave_out) {
  std::multiset<std::array<VertexHandle, 8>> lists;
  for (HexHandle h : mesh.topology().hexes()) {
    if (leave_out.contains(h)) continue;
    std::array<VertexHandle, 8> c;
    std::copy(mesh.topology().hex_vertices(h).begin(), mesh.topology().hex_vertices(h).end(), c.begin());
    lists.insert(c);
  }
  return lists;
}

TEST(ApplyFlip, EachSideBecomesTheOtherSideWithValidConvexGeometry) {
  for (const std::string& side : sides_with_recipes) {
    HexMesh mesh = make_bern_flip_side(side);
    const FlipResult result = flip_only_place(mesh, side);
    const HexMesh other = make_bern_flip_side(bern_flip_other_side(side));
    EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, other, 1e-9).has_value()) << side;
    EXPECT_EQ(result.hexes.size(), other.topology().num_hexes()) << side;
    // The other side's convex coordinates are used inside: every corner Jacobian is positive.
    EXPECT_TRUE(validate(mesh).valid) << side;
  }
}

// The side again, its hexes and vertices numbered in another order, each hex's corners turned by a random
// symmetry of the cube: the same mesh to anyone who does not look at the numbers.
HexMesh renumbered(const HexMesh& side, std::mt19937& random) {
  const HexTopology& t = side.topology();
  std::vector<VertexHandle> vertices(t.vertices().begin(), t.vertices().end());
  std::vector<HexHandle> hexes(t.hexes().begin(), t.hexes().end());
  std::shuffle(vertices.begin(), vertices.end(), random);
  std::shuffle(hexes.begin(), hexes.end(), random);
  std::map<VertexHandle, std::uint32_t> point_of;
  HexMeshSource source;
  for (VertexHandle v : vertices) {
    point_of[v] = static_cast<std::uint32_t>(source.points.size());
    source.points.push_back(side.position(v));
  }
  std::uniform_int_distribution<int> rotation(0, 23);  // rotations only: the hex stays right side out
  for (HexHandle h : hexes) {
    const CubeSymmetry& turn = cube_symmetries()[rotation(random)];
    std::array<std::uint32_t, 8> corners{};
    for (int c = 0; c < 8; ++c) corners[c] = point_of.at(t.hex_vertices(h)[turn.corner[c]]);
    source.hexes.push_back(corners);
  }
  return build_hex_mesh(source).mesh;
}

std::vector<Vec3> sorted_positions(const HexMesh& mesh) {
  std::vector<Vec3> positions;
  for (VertexHandle v : mesh.topology().vertices()) positions.push_back(mesh.position(v));
  std::sort(positions.begin(), positions.end(), [](const Vec3& a, const Vec3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return positions;
}

// Where the flip puts the other side's inside vertices does not depend on how the place is numbered (review:
// the (0,0) flip of a renumbered side put its inside vertex outside, leaving an inverted hex, in 6 of the 24
// hex orders).
TEST(ApplyFlip, ARenumberedSideFlipsIntoTheSameGeometry) {
  std::mt19937 random(2026);
  for (const std::string& side : sides_with_recipes) {
    HexMesh canonical = make_bern_flip_side(side);
    (void)flip_only_place(canonical, side);
    const std::vector<Vec3> expected = sorted_positions(canonical);
    for (int round = 0; round < 24; ++round) {
      HexMesh mesh = renumbered(make_bern_flip_side(side), random);
      ASSERT_TRUE(find_isomorphism_fixing_boundary(mesh, make_bern_flip_side(side), 1e-12).has_value()) << side;
      (void)flip_only_place(mesh, side);
      EXPECT_TRUE(validate(mesh).valid) << side << " round " << round;
      const std::vector<Vec3> got = sorted_positions(mesh);
      ASSERT_EQ(got.size(), expected.size()) << side;
      double largest = 0.0;
      for (std::size_t i = 0; i < got.size(); ++i) largest = std::max(largest, (got[i] - expected[i]).norm());
      EXPECT_LT(largest, 1e-9) << side << " round " << round;
    }
  }
}

TEST(ApplyFlip, ConvexFilesFlipIntoTheirPartners) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  for (const std::string& side : sides_with_recipes) {
    const std::string other(bern_flip_other_side(side));
    HexMesh mesh = read_mesh(test::shared_data() / "bern-flips-convex" / ("side_" + side + ".mesh")).mesh;
    const HexMesh partner = read_mesh(test::shared_data() / "bern-flips-convex" / ("side_" + other + ".mesh")).mesh;
    (void)flip_only_place(mesh, side);
    EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, partner, 1e-9).has_value()) << side;
  }
}

TEST(ApplyFlip, MoabMeshesFlipIntoTheirPartners) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  // MOAB's before/after pairs: hexAB.vtk and hexBA.vtk share their boundary; 111/112 and 001/002 are the
  // two sides of the 4-4 flips (which of 00a/00b a file is, the places tell).
  const std::vector<std::pair<std::string, std::string>> pairs{
      {"30", "03"}, {"03", "30"}, {"20", "02"}, {"02", "20"}, {"10", "01"}, {"01", "10"},
      {"21", "12"}, {"12", "21"}, {"001", "002"}, {"002", "001"}, {"111", "112"}, {"112", "111"}};
  for (const auto& [a, b] : pairs) {
    HexMesh mesh = read_mesh(test::shared_data() / "bern-flips-moab" / ("hex" + a + ".vtk")).mesh;
    const HexMesh partner = read_mesh(test::shared_data() / "bern-flips-moab" / ("hex" + b + ".vtk")).mesh;
    std::string side = a.size() == 2 ? a : "";
    if (side.empty())
      for (const char* s : {"00a", "00b", "11a", "11b"})
        if (find_flip_places(mesh, s).size() == 1 && find_flip_places(mesh, s)[0].hexes.size() == 4) side = s;
    ASSERT_FALSE(side.empty()) << a;
    const std::vector<FlipPlace> places = find_flip_places(mesh, side);
    ASSERT_EQ(places.size(), 1u) << "hex" << a << ".vtk as side " << side;
    (void)apply_flip(mesh, places.front());
    EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, partner, 1e-6).has_value()) << "hex" << a << " -> hex" << b;
  }
}

TEST(ApplyFlip, InsideAGridOnlyThePlaceChanges) {
  for (const std::string side : {"30", "20", "21"}) {
    HexMesh mesh = make_grid(GridOptions{4, 4, 4});
    const HexMesh before = mesh;
    const HexHandle inner(21);  // (1,1,1)
    const HexHandle c[] = {inner};
    const std::vector<FlipPlace> places = find_flip_places(mesh, side, c);
    ASSERT_FALSE(places.empty()) << side;
    const FlipPlace place = places.front();
    const FlipResult result = apply_flip(mesh, place);
    EXPECT_TRUE(topology_errors(mesh).empty()) << side;
    // Every hex away from the place keeps its corners, every old vertex its position.
    const std::set<HexHandle> old_place(place.hexes.begin(), place.hexes.end());
    const std::set<HexHandle> new_place(result.hexes.begin(), result.hexes.end());
    EXPECT_EQ(corner_lists(before, old_place), corner_lists(mesh, new_place)) << side;
    for (VertexHandle v : before.topology().vertices())
      if (mesh.topology().is_alive(v)) EXPECT_EQ(mesh.position(v), before.position(v)) << side;
    // The counts change as the two sides differ.
    const auto a = counts(make_bern_flip_side(side)), b = counts(make_bern_flip_side(bern_flip_other_side(side)));
    const auto n0 = counts(before), n1 = counts(mesh);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(n1[i] - n0[i], b[i] - a[i]) << side << " count " << i;
  }
}

TEST(ApplyFlip, AFlipAndItsReverseGiveTheGridBack) {
  for (const std::string side : {"30", "20", "21"}) {
    HexMesh mesh = make_grid(GridOptions{3, 3, 3});
    const HexMesh grid = mesh;
    const HexHandle centre[] = {HexHandle(13)};
    const FlipResult there = apply_flip(mesh, find_flip_places(mesh, side, centre).front());
    const std::string other(bern_flip_other_side(side));
    const std::vector<FlipPlace> back = find_flip_places(mesh, other, there.hexes);
    ASSERT_EQ(back.size(), 1u) << side;
    (void)apply_flip(mesh, back.front());
    EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, grid, 1e-9).has_value()) << side;
    EXPECT_TRUE(validate(mesh).valid) << side;
  }
}

// A side with a layer of hexes around it (pad_boundary keeps the side's hexes first), and the one place
// of the side there.
struct PaddedSide {
  HexMesh mesh;
  std::vector<HexHandle> inside;  // the side's own hexes
  FlipPlace place;
};

PaddedSide padded_side(const std::string& side) {
  PaddedSide padded{pad_boundary(make_bern_flip_side(side)), {}, {}};
  for (std::uint32_t i = 0; i < make_bern_flip_side(side).topology().num_hexes(); ++i) padded.inside.emplace_back(i);
  const std::vector<FlipPlace> places = find_flip_places(padded.mesh, side, padded.inside);
  if (places.size() != 1) throw std::runtime_error(side + " occurs " + std::to_string(places.size()) + " times");
  padded.place = places.front();
  return padded;
}

// The side with a layer of hexes around it: the flip changes only the inside, and the result is the other
// side with the same layer around it.
void expect_flip_inside_padded_copy(const std::string& side, const FlipRecipe& recipe) {
  auto [mesh, inside, place] = padded_side(side);
  const HexMesh before = mesh;
  const FlipResult result = apply_flip(mesh, place, recipe);
  const std::set<HexHandle> old_place(inside.begin(), inside.end());
  const std::set<HexHandle> new_place(result.hexes.begin(), result.hexes.end());
  EXPECT_EQ(corner_lists(before, old_place), corner_lists(mesh, new_place)) << side;
  const HexMesh expected = pad_boundary(make_bern_flip_side(bern_flip_other_side(side)));
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, expected, 1e-9).has_value()) << side;
  EXPECT_TRUE(validate(mesh).valid) << side;
}

// A hex next to the place that a step re-creates is the same element: the net change pairs it with its
// live successor, on the same corners, so that its file number stays with it. Every other hex outside the
// place keeps its handle.
TEST(ApplyFlip, EachHexOutsideThePlaceKeepsItsHandleOrHasASuccessorOnItsCorners) {
  std::size_t recreated = 0;
  for (const std::string& side : sides_with_recipes) {
    auto [mesh, inside, place] = padded_side(side);
    const HexMesh before = mesh;
    const FlipResult result = apply_flip(mesh, place);
    const HexTopology& t = mesh.topology();
    std::map<HexHandle, HexHandle> successor;
    for (const auto& [old, now] : result.change.replaced_hexes) {
      EXPECT_FALSE(t.is_alive(old)) << side;
      EXPECT_TRUE(t.is_alive(now)) << side;
      EXPECT_TRUE(successor.emplace(old, now).second) << side;
    }
    const std::set<HexHandle> old_place(inside.begin(), inside.end());
    for (HexHandle h : before.topology().hexes()) {
      if (old_place.contains(h)) continue;
      if (t.is_alive(h)) {
        EXPECT_FALSE(successor.contains(h)) << side;
        continue;
      }
      ASSERT_TRUE(successor.contains(h)) << side << ": hex " << h.index() << " is gone without a successor";
      const auto was = before.topology().hex_vertices(h), is = t.hex_vertices(successor.at(h));
      EXPECT_TRUE(std::equal(was.begin(), was.end(), is.begin())) << side << ": hex " << h.index();
      ++recreated;
    }
  }
  EXPECT_GT(recreated, 0u);  // some recipe's open-collapse re-creates neighbours: the case this test is for
}

TEST(ApplyFlip, EachSideFlipsInsideAPaddedCopyOfItself) {
  for (const std::string& side : sides_with_recipes) expect_flip_inside_padded_copy(side, *builtin_flip_recipe(side));
}

// The (1,1) recipes with the two-quad OC only (data/flips/two-quad-oc/) merge some of the side's boundary
// vertices into new ones on the recipe's side; in the mesh the rim must keep its handles all the same.
TEST(ApplyFlip, TwoQuadOpenCollapseRecipesFlipTheSideAloneAndInsideAPaddedCopy) {
  for (const std::string side : {"11a", "11b"}) {
    const FlipRecipe recipe =
        parse_flip_recipe(test::project_file("data/flips/two-quad-oc/" + std::string(side) + ".recipe"));
    HexMesh mesh = make_bern_flip_side(side);
    const std::vector<FlipPlace> places = find_flip_places(mesh, side);
    ASSERT_EQ(places.size(), 1u) << side;
    const FlipResult result = apply_flip(mesh, places.front(), recipe);
    EXPECT_EQ(result.steps.size(), 9u) << side;
    EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, make_bern_flip_side(bern_flip_other_side(side)), 1e-9))
        << side;
    EXPECT_TRUE(validate(mesh).valid) << side;
    expect_flip_inside_padded_copy(side, recipe);
    // The way back derived from it: an OC whose split vertices touch the padding only through a vertex
    // must keep the padding's side (the patch's own hexes are all inside).
    const FlipRecipe back = reverse_flip_recipe(recipe);
    expect_flip_inside_padded_copy(back.from, back);
  }
}

TEST(ApplyFlip, ConfigurationsThatNoGridHasAppearAfterFlips) {
  // No grid has a (1,0) or (1,1) place (no interior edge of valence 3); a few flips make them. Then the
  // (1,0) flip there, and the (0,1) flip of its result, keep the mesh a valid cell complex.
  HexMesh mesh = make_grid(GridOptions{3, 3, 3});
  std::mt19937 random(1);
  std::vector<FlipPlace> tens;
  for (int round = 0; round < 30 && tens.empty(); ++round) {
    std::vector<FlipPlace> places;
    for (const char* side : {"30", "20", "21"})
      for (FlipPlace& p : find_flip_places(mesh, side)) places.push_back(std::move(p));
    (void)apply_flip(mesh, places[random() % places.size()]);
    tens = find_flip_places(mesh, "10");
  }
  ASSERT_FALSE(tens.empty());
  const FlipResult ten = apply_flip(mesh, tens.front());
  EXPECT_TRUE(topology_errors(mesh).empty()) << testing::PrintToString(topology_errors(mesh));
  const std::vector<FlipPlace> ones = find_flip_places(mesh, "01", ten.hexes);
  ASSERT_EQ(ones.size(), 1u);
  (void)apply_flip(mesh, ones.front());
  EXPECT_TRUE(topology_errors(mesh).empty()) << testing::PrintToString(topology_errors(mesh));
}

TEST(ApplyFlip, InsideARealMeshThe00And10FlipsKeepACellComplex) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  // rockerarm.mesh (cinolib's data) has (0,0) and (1,0) places; flipping one of each and back changes only
  // the place, and the mesh stays a valid cell complex.
  HexMesh mesh = read_mesh(test::shared_data() / "real" / "rockerarm.mesh").mesh;
  ASSERT_TRUE(topology_errors(mesh).empty());
  const HexMesh before = mesh;
  for (const auto& [side, back] : std::vector<std::pair<std::string, std::string>>{{"00a", "00b"}, {"10", "01"}}) {
    const std::vector<FlipPlace> places = find_flip_places(mesh, side);
    ASSERT_FALSE(places.empty()) << side;
    const HexMesh prior = mesh;
    const FlipResult there = apply_flip(mesh, places.front());
    EXPECT_TRUE(topology_errors(mesh).empty()) << side;
    // Every hex away from the place keeps its corners (the flip re-creates some of them, under new handles).
    const std::set<HexHandle> old_place(places.front().hexes.begin(), places.front().hexes.end());
    const std::set<HexHandle> new_place(there.hexes.begin(), there.hexes.end());
    EXPECT_EQ(corner_lists(prior, old_place), corner_lists(mesh, new_place)) << side;
    const std::vector<FlipPlace> returns = find_flip_places(mesh, back, there.hexes);
    ASSERT_EQ(returns.size(), 1u) << back;
    (void)apply_flip(mesh, returns.front());
    EXPECT_TRUE(topology_errors(mesh).empty()) << back;
  }
  EXPECT_EQ(mesh.topology().num_hexes(), before.topology().num_hexes());
  EXPECT_TRUE(find_isomorphism_fixing_boundary(mesh, before, 1e-9).has_value());
}

TEST(ApplyFlip, ParityOfTheHexCountNeverChanges) {
  std::mt19937 random(7);
  HexMesh mesh = make_grid(GridOptions{3, 3, 3});
  const std::size_t parity = mesh.topology().num_hexes() % 2;
  int flips = 0;
  for (int round = 0; round < 12; ++round) {
    std::vector<FlipPlace> places;
    for (const std::string& side : sides_with_recipes)
      for (FlipPlace& p : find_flip_places(mesh, side)) places.push_back(std::move(p));
    ASSERT_FALSE(places.empty());
    const FlipPlace& place = places[random() % places.size()];
    (void)apply_flip(mesh, place);
    ++flips;
    EXPECT_EQ(mesh.topology().num_hexes() % 2, parity) << "after flip " << flips << " (" << place.side << ")";
    EXPECT_TRUE(topology_errors(mesh).empty()) << "after flip " << flips << " (" << place.side << ")";
  }
}

TEST(ApplyFlip, AFailingRecipeLeavesTheMeshUnchanged) {
  HexMesh mesh = make_grid(GridOptions{3, 3, 3});
  const std::string before = fingerprint(mesh);
  const HexTopology::Capacities capacities = mesh.topology().capacities();
  const HexHandle centre[] = {HexHandle(13)};
  const FlipPlace place = find_flip_places(mesh, "30", centre).front();
  // A step that cannot apply after two good ones, and a recipe that stops half-way.
  const FlipRecipe bad_step = parse_flip_recipe(
      "from 30\nap quad(v1 v5 v7 v3)\nfs quad(v1 v5 v7 v3):interior\nfs-inverse quad(v1 v5 v7 v3)\n");
  const FlipRecipe half_way = parse_flip_recipe("from 30\nap quad(v1 v5 v7 v3)\n");
  for (const FlipRecipe& recipe : {bad_step, half_way}) {
    try {
      (void)apply_flip(mesh, place, recipe);
      ADD_FAILURE() << "accepted";
    } catch (const OperationError& error) {
      EXPECT_EQ(error.operation(), "flip");
    }
    EXPECT_EQ(fingerprint(mesh), before);
    EXPECT_EQ(mesh.topology().capacities(), capacities);  // the handles the steps took are given back
  }
  const FlipRecipe wrong_side = parse_flip_recipe("from 20\nfs quad(v2 v8 v11 v5)\n");
  EXPECT_THROW((void)apply_flip(mesh, place, wrong_side), OperationError);
  EXPECT_EQ(fingerprint(mesh), before);
}

// The precondition that failed, for a place that must be refused; the mesh unchanged.
std::string refused_precondition(HexMesh& mesh, const FlipPlace& place) {
  const std::string before = fingerprint(mesh);
  try {
    (void)apply_flip(mesh, place);
  } catch (const OperationError& error) {
    EXPECT_EQ(fingerprint(mesh), before);
    return error.precondition();
  }
  ADD_FAILURE() << "a place of side " << place.side << " was flipped";
  return "";
}

TEST(ApplyFlip, OnlyAPlaceOfTheMeshAsItIsIsFlipped) {
  // A place whose vertices lie beyond this mesh (one from another mesh): nothing is read through them.
  HexMesh one_hex = make_bern_flip_side("30");
  FlipPlace foreign = find_flip_places(one_hex, "30").front();
  foreign.vertices[3] = VertexHandle(1'000'000);
  EXPECT_EQ(refused_precondition(one_hex, foreign), "place-exists");
  FlipPlace short_of_vertices = find_flip_places(one_hex, "30").front();
  short_of_vertices.vertices.pop_back();
  EXPECT_EQ(refused_precondition(one_hex, short_of_vertices), "place-valid");
  // A place find_flip_places refuses: after a face shrink, a (2,0) place whose other side would meet a
  // neighbour in no common face.
  HexMesh grid = make_grid(GridOptions{3, 3, 3});
  (void)face_shrink(grid, test::quad_between(grid, HexHandle(4), HexHandle(13)));
  const FlipPlaces found = find_flip_places_and_refusals(grid, "20");
  ASSERT_FALSE(found.refused.empty());
  EXPECT_EQ(refused_precondition(grid, found.refused.front().place), "place-valid");
  // A place from before an edit: its two hexes are alive but a pillow now parts them.
  HexMesh block = make_grid(GridOptions{2, 1, 1});
  const FlipPlace before_the_pillow = find_flip_places(block, "20").front();
  (void)atomic_pillow(block, test::quad_between(block, HexHandle(0), HexHandle(1)));
  EXPECT_EQ(refused_precondition(block, before_the_pillow), "place-valid");
}

}  // namespace
}  // namespace hexdual
