// Where flip configurations occur: counts in grids by hand, the sides themselves, and the interior rule.
#include <gtest/gtest.h>

#include <vector>

#include "hexdual/flip/flip_place.h"
#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"

namespace hexdual {
namespace {

HexMesh grid(int n) { return make_grid(GridOptions{n, n, n}); }

TEST(FlipPlace, GridCountsByHand) {
  const HexMesh g = grid(3);
  // Every hex is a (3,0) side; every interior quad a (2,0) side: 3 axes x 2 layers x 9 quads.
  EXPECT_EQ(find_flip_places(g, "30").size(), 27u);
  EXPECT_EQ(find_flip_places(g, "20").size(), 54u);
  // Three in a row: 3 axes x 9 lines, each of length 3.
  EXPECT_EQ(find_flip_places(g, "21").size(), 27u);
  // Nothing with an edge of valence 3 or an inner vertex of valence 4 in a grid.
  for (const char* side : {"10", "01", "03", "02", "12", "11a", "11b", "00a", "00b"})
    EXPECT_TRUE(find_flip_places(g, side).empty()) << side;
}

// The search reports how far it has got, in [0, 1] and never backwards, and finds the same places with a
// progress callback as without.
TEST(FlipPlace, ProgressRisesFromZeroToBelowOne) {
  const HexMesh g = grid(20);  // 8000 hexes: the callback is called every 4096
  std::vector<double> heard;
  const FlipPlaces found = find_flip_places_and_refusals(g, "30", {}, [&](double f) { heard.push_back(f); });
  ASSERT_EQ(heard.size(), 2u);
  EXPECT_EQ(heard[0], 0.0);
  EXPECT_DOUBLE_EQ(heard[1], 4096.0 / 8000.0);
  EXPECT_EQ(found.places.size(), 8000u);
}

TEST(FlipPlace, EachSideIsOnePlaceOfItself) {
  for (const std::string& side : bern_flip_side_names()) {
    const HexMesh mesh = make_bern_flip_side(side);
    const std::vector<FlipPlace> places = find_flip_places(mesh, side);
    ASSERT_EQ(places.size(), 1u) << side;
    EXPECT_EQ(places[0].hexes.size(), mesh.topology().num_hexes());
    EXPECT_EQ(places[0].side, side);
  }
}

// The 7-hex pillow (side 03) has 18 interior quads: 6 between the inner hex and the six around it, and 12
// between neighbours around it (each of the six meets 4 others). Each has an edge of the inner hex, which
// has 3 hexes, so the (0,2) side put there would meet a neighbour in more than one face. Side 20 occurs at
// each of the 18 pairs and is refused at each, with the reason; in a grid, where every pair of hexes across
// a quad is a place, nothing is refused.
TEST(FlipPlace, APairThatOccursButFailsTheConditionsIsRefusedWithTheReason) {
  const HexMesh pillow = make_bern_flip_side("03");
  const FlipPlaces found = find_flip_places_and_refusals(pillow, "20");
  EXPECT_TRUE(found.places.empty());
  EXPECT_TRUE(find_flip_places(pillow, "20").empty());
  std::size_t inner_pairs = 0;
  for (const QuadHandle q : pillow.topology().quads()) inner_pairs += pillow.topology().num_quad_hexes(q) == 2;
  EXPECT_EQ(inner_pairs, 6u + 12u);
  ASSERT_EQ(found.refused.size(), inner_pairs);
  for (const RefusedFlipPlace& r : found.refused) {
    EXPECT_EQ(r.place.hexes.size(), 2u);
    EXPECT_NE(r.reason.find("no common face"), std::string::npos) << r.reason;
  }
  const FlipPlaces in_grid = find_flip_places_and_refusals(grid(3), "20");
  EXPECT_EQ(in_grid.places.size(), 54u);
  EXPECT_TRUE(in_grid.refused.empty());
}

TEST(FlipPlace, ThePlaceMapsCornersOntoCorners) {
  // A row of three hexes: 3 axes times 3 x 3 lines in a 3^3 grid (a 2^3 grid has none).
  const HexMesh g = grid(3);
  const std::vector<FlipPlace> places = find_flip_places(g, "21");
  ASSERT_EQ(places.size(), 27u);
  for (const FlipPlace& place : places) {
    const HexMesh side = make_bern_flip_side("21");
    for (HexHandle h : side.topology().hexes()) {
      std::set<VertexHandle> image, corners;
      for (VertexHandle v : side.topology().hex_vertices(h)) image.insert(place.vertices[v.index()]);
      for (VertexHandle v : g.topology().hex_vertices(place.hexes[h.index()])) corners.insert(v);
      EXPECT_EQ(image, corners);
    }
  }
}

TEST(FlipPlace, ContainingRestrictsThePlaces) {
  const HexMesh g = grid(3);
  const HexHandle centre(13);  // x = y = z = 1
  const HexHandle c[] = {centre};
  // The centre hex is in 6 face-pairs, and in 3 rows of three as the middle (the ends are on the boundary).
  EXPECT_EQ(find_flip_places(g, "20", c).size(), 6u);
  EXPECT_EQ(find_flip_places(g, "21", c).size(), 3u);
  EXPECT_EQ(find_flip_places(g, "30", c).size(), 1u);
  const HexHandle corner_and_centre[] = {HexHandle(0), centre};
  EXPECT_TRUE(find_flip_places(g, "20", corner_and_centre).empty());
}

TEST(FlipPlace, UnknownSideIsRefused) {
  EXPECT_THROW((void)find_flip_places(grid(1), "44"), std::invalid_argument);
}

}  // namespace
}  // namespace hexdual
