// Property test: thousands of random operations and inverses on random places of jittered grids. After
// every success the incidences are consistent and the hex count kept its parity; every refusal is an
// OperationError that left the mesh exactly as it was (full fingerprint).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <random>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/generate/grid.h"
#include "hexdual/io/mesh_io.h"
#include "hexdual/ops/all_or_nothing.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/dice_sheet.h"
#include "hexdual/ops/extract_sheet.h"
#include "hexdual/ops/face_shrink.h"
#include "hexdual/ops/open_collapse.h"
#include "hexdual/ops/open_collapse_candidates.h"
#include "hexdual/ops/operation_call.h"
#include "hexdual/ops/operation_error.h"
#include "hexdual/ops/pillow.h"
#include "ops_test_support.h"
#include "test_support.h"

namespace hexdual {
namespace {

template <class H, class Range>
H random_live(const Range& range, std::mt19937_64& rng) {
  std::vector<H> live(range.begin(), range.end());
  return live[std::uniform_int_distribution<std::size_t>(0, live.size() - 1)(rng)];
}

// One random operation at a random place, and what it changed.
TopologyChange random_change(HexMesh& mesh, std::mt19937_64& rng) {
  const HexTopology& t = mesh.topology();
  const int kind = std::uniform_int_distribution<int>(0, 5)(rng);
  switch (kind) {
    case 0: return atomic_pillow(mesh, random_live<QuadHandle>(t.quads(), rng));
    case 1: return face_shrink(mesh, random_live<QuadHandle>(t.quads(), rng));
    case 2: return atomic_pillow_inverse(mesh, random_live<HexHandle>(t.hexes(), rng));
    case 3: return face_shrink_inverse(mesh, random_live<QuadHandle>(t.quads(), rng));
    default: {
      // Two quads around a random edge (opposite, or neighbours): every OC form gets tried.
      const EdgeStar star = t.edge_star(random_live<EdgeHandle>(t.edges(), rng));
      if (star.quads.size() < 2) throw OperationError("test", "no-pair", "edge with one quad");
      const std::size_t i = std::uniform_int_distribution<std::size_t>(0, star.quads.size() - 1)(rng);
      const std::size_t j = std::uniform_int_distribution<std::size_t>(0, star.quads.size() - 1)(rng);
      return open_collapse(mesh, star.quads[i], star.quads[j]);
    }
  }
}

// One random operation at a random place; returns whether it was applied.
bool random_operation(HexMesh& mesh, std::mt19937_64& rng) {
  (void)random_change(mesh, rng);
  return true;
}

TEST(RandomOperations, KeepIncidencesConsistentAndRefusalsChangeNothing) {
  std::mt19937_64 rng(20261213);
  int applied = 0;
  int refused = 0;
  for (int round = 0; round < 40; ++round) {
    HexMesh mesh = round % 4 == 3 ? make_bern_flip_side("03")
                                  : make_grid({.nx = 2 + round % 3, .ny = 2, .nz = 2, .jitter = 0.1,
                                               .seed = static_cast<std::uint64_t>(round)});
    for (int step = 0; step < 50; ++step) {
      const std::string before = test::fingerprint(mesh);
      const std::size_t parity = mesh.topology().num_hexes() % 2;
      try {
        random_operation(mesh, rng);
        ++applied;
      } catch (const OperationError&) {
        ++refused;
        ASSERT_EQ(test::fingerprint(mesh), before) << "a refused operation changed the mesh";
        continue;
      }
      ASSERT_EQ(mesh.topology().num_hexes() % 2, parity) << "an operation changed the parity";
      const auto broken = test::broken_incidences(mesh);
      ASSERT_TRUE(broken.empty()) << broken.front();
      for (VertexHandle v : mesh.topology().vertices()) ASSERT_TRUE(mesh.position(v).allFinite());
    }
  }
  // Both outcomes must actually occur for the test to mean anything.
  EXPECT_GT(applied, 200);
  EXPECT_GT(refused, 200);
}

// Every boundary quad labelled (its own label) and some interior ones (internal surfaces). No operation
// changes the boundary's geometry (open-collapse never merges two boundary entities, and a pillow's new
// boundary quad lies on the old one's corners), so each boundary position keeps its label and no boundary
// label is lost; an interior label is carried or counted as lost, never copied.
TEST(RandomOperations, CarryQuadLabelsOrCountThemAsLost) {
  std::mt19937_64 rng(20261218);
  int applied = 0, lost = 0;
  const auto labelled = [](const HexMesh& mesh) {
    std::size_t n = 0;
    for (QuadHandle q : mesh.topology().quads()) n += mesh.quad_label(q) != 0;
    return n;
  };
  const auto boundary_labels = [](const HexMesh& mesh) {
    std::map<std::array<long, 3>, int> labels;
    for (QuadHandle q : mesh.topology().boundary_quads()) {
      const Vec3 c = mesh.centroid(q) * 1e6;
      labels[{std::lround(c.x()), std::lround(c.y()), std::lround(c.z())}] = mesh.quad_label(q);
    }
    return labels;
  };
  for (int round = 0; round < 30; ++round) {
    HexMesh mesh = make_grid({.nx = 2 + round % 3, .ny = 2, .nz = 2, .jitter = 0.1,
                              .seed = static_cast<std::uint64_t>(round)});
    int label = 0;
    for (QuadHandle q : mesh.topology().quads())
      if (mesh.topology().is_boundary(q) || q.index() % 7 == 0) mesh.set_quad_label(q, ++label);
    const auto boundary = boundary_labels(mesh);
    for (int step = 0; step < 40; ++step) {
      const std::string before = test::fingerprint(mesh);
      const std::size_t labelled_before = labelled(mesh);
      TopologyChange change;
      try {
        change = random_change(mesh, rng);
      } catch (const OperationError&) {
        ASSERT_EQ(test::fingerprint(mesh), before);
        continue;
      }
      ++applied;
      lost += static_cast<int>(change.lost_quad_labels.size());
      const std::size_t labelled_after = labelled(mesh);
      ASSERT_LE(labelled_after, labelled_before) << "a label was copied";
      ASSERT_GE(labelled_after + change.lost_quad_labels.size(), labelled_before) << "a label vanished uncounted";
      ASSERT_EQ(boundary_labels(mesh), boundary) << "round " << round << " step " << step;
      ASSERT_TRUE(test::broken_incidences(mesh).empty());
    }
  }
  EXPECT_GT(applied, 200);
  EXPECT_GT(lost, 0);  // interior labels on quads that a face shrink removes
}

// The operations above mixed with pillows of random sets (grown through faces or vertices, with or without
// the boundary), extractions and dicings of random sheets, on grids whose every boundary quad is labelled. Both
// change the boundary (a pillow's sheet can end on it), so the invariant is weaker than above: the
// incidences stay consistent, refusals change nothing, and no boundary quad is left without a label.
TEST(RandomOperations, WithPillowsAndSheetExtractions) {
  std::mt19937_64 rng(20261224);
  int pillows = 0, extractions = 0, dicings = 0, refused = 0;
  for (int round = 0; round < 16; ++round) {
    HexMesh mesh = make_grid({.nx = 3, .ny = 2 + round % 2, .nz = 2, .jitter = 0.1, .seed = static_cast<std::uint64_t>(round)});
    int label = 0;
    for (QuadHandle q : mesh.topology().boundary_quads()) mesh.set_quad_label(q, ++label);
    for (int step = 0; step < 25; ++step) {
      const HexTopology& t = mesh.topology();
      const std::string before = test::fingerprint(mesh);
      const int kind = std::uniform_int_distribution<int>(0, 4)(rng);
      try {
        if (kind == 0) {
          std::vector<HexHandle> set{random_live<HexHandle>(t.hexes(), rng)};
          for (int grow = 0; grow < 4; ++grow) {
            const std::vector<HexHandle> around = t.hexes_at_vertex(t.hex_vertices(set.back())[rng() % 8]);
            const HexHandle next = around[rng() % around.size()];
            if (std::find(set.begin(), set.end(), next) == set.end()) set.push_back(next);
          }
          (void)pillow(mesh, set, rng() % 2 ? PillowSurface::with_boundary : PillowSurface::toward_other_hexes);
          ++pillows;
        } else if (kind == 1) {
          (void)extract_sheet(mesh, random_live<EdgeHandle>(t.edges(), rng));
          ++extractions;
        } else if (kind == 2 && t.num_hexes() < 300) {
          (void)dice_sheet(mesh, random_live<EdgeHandle>(t.edges(), rng), 2);
          ++dicings;
        } else {
          (void)random_change(mesh, rng);
        }
      } catch (const OperationError&) {
        ++refused;
        ASSERT_EQ(test::fingerprint(mesh), before) << "round " << round << " step " << step;
        continue;
      }
      const auto broken = test::broken_incidences(mesh);
      ASSERT_TRUE(broken.empty()) << "round " << round << " step " << step << ": " << broken.front();
      for (QuadHandle q : mesh.topology().boundary_quads())
        ASSERT_NE(mesh.quad_label(q), 0) << "round " << round << " step " << step << ": quad " << q.index();
      for (VertexHandle v : mesh.topology().vertices()) ASSERT_TRUE(mesh.position(v).allFinite());
    }
  }
  EXPECT_GT(pillows, 20);
  EXPECT_GT(extractions, 20);
  EXPECT_GT(dicings, 20);
  EXPECT_GT(refused, 20);
}

// A quad sharing three edges with q (what an atomic pillow leaves, the case oc-inverse takes), or none.
std::optional<QuadHandle> quad_sharing_three_edges(const HexTopology& t, QuadHandle q) {
  const auto edges = t.quad_edges(q);
  for (EdgeHandle e : edges)
    for (QuadHandle p : t.edge_star(e).quads) {
      if (p == q) continue;
      const auto others = t.quad_edges(p);
      const auto shared = std::count_if(edges.begin(), edges.end(), [&](EdgeHandle f) {
        return std::find(others.begin(), others.end(), f) != others.end();
      });
      if (shared == 3) return p;
    }
  return std::nullopt;
}

// A patch open-collapse line: mostly a 2+2 candidate (legal or not, check_open_collapse_patch decides),
// now and then two random groups, which the checks must refuse cleanly.
std::string random_patch_line(const HexTopology& t, std::mt19937_64& rng) {
  const auto id = [](QuadHandle q) { return "quad:" + std::to_string(q.index()); };
  const std::vector<OpenCollapsePatch> candidates = two_by_two_patch_candidates(t);
  if (candidates.empty() || rng() % 5 == 0) {
    const auto quad = [&] { return id(random_live<QuadHandle>(t.quads(), rng)); };
    return "oc-patch " + quad() + " " + quad() + " / " + quad() + " " + quad();
  }
  const OpenCollapsePatch& patch = candidates[rng() % candidates.size()];
  return "oc-patch " + id(patch.kept[0]) + " " + id(patch.kept[1]) + " / " + id(patch.merged[0]) + " " +
         id(patch.merged[1]);
}

// A random operation line by ids: the dual operations (the two-quad, inverse and patch forms of OC
// included), extractions, dicings (straight or curved), pillows of a hex and its neighbour, and now and then
// a refinement while the mesh is small.
std::string random_line(const HexMesh& mesh, std::mt19937_64& rng) {
  const HexTopology& t = mesh.topology();
  const auto id = [](auto handle) { return std::to_string(handle.index()); };
  const auto quad = [&] { return "quad:" + id(random_live<QuadHandle>(t.quads(), rng)); };
  const auto edge = [&] { return "edge:" + id(random_live<EdgeHandle>(t.edges(), rng)); };
  switch (std::uniform_int_distribution<int>(0, 12)(rng)) {
    case 0: return "ap " + quad();
    case 1: return "fs " + quad();
    case 2: return "ap-inverse hex:" + id(random_live<HexHandle>(t.hexes(), rng));
    case 3: return "fs-inverse " + quad();
    case 4: {
      const EdgeStar star = t.edge_star(random_live<EdgeHandle>(t.edges(), rng));
      return "oc quad:" + id(star.quads[rng() % star.quads.size()]) + " quad:" + id(star.quads[rng() % star.quads.size()]);
    }
    case 5: return "extract-sheet " + edge();
    case 6: return t.num_hexes() < 200 ? "dice-sheet " + edge() + (rng() % 2 ? " 2" : " 2 curved") : "extract-sheet " + edge();
    case 7: {
      const HexHandle h = random_live<HexHandle>(t.hexes(), rng);
      const std::vector<HexHandle> around = t.hexes_at_vertex(t.hex_vertices(h)[rng() % 8]);
      return std::string(rng() % 2 ? "pillow" : "pillow-boundary") + " hex:" + id(h) + " hex:" + id(around[rng() % around.size()]);
    }
    case 8: return t.num_hexes() < 40 ? (rng() % 2 ? "refine 2" : "refine 2 curved") : "ap " + quad();
    case 9: {  // the pair of quads an atomic pillow left, if there is one
      std::vector<QuadHandle> quads(t.quads().begin(), t.quads().end());
      std::shuffle(quads.begin(), quads.end(), rng);
      for (QuadHandle q : quads)
        if (const std::optional<QuadHandle> p = quad_sharing_three_edges(t, q))
          return "oc-inverse quad:" + id(q) + " quad:" + id(*p);
      return "oc-inverse " + quad() + " " + quad();
    }
    case 10:
    case 11: return random_patch_line(t, rng);
    default: return "oc " + quad() + " " + quad();
  }
}

// Labels are carried at the end of each run, from its edits: a script run as one step in steps
// (all_or_nothing_in_steps, as Mesh.apply_script runs) must give what its lines give one by one, labels
// and lost labels included. (Carried once over all the edits, some labels come out otherwise.)
TEST(RandomOperations, AScriptInStepsGivesWhatItsLinesGiveOneByOne) {
  std::mt19937_64 rng(20261225);
  int lines = 0, lost = 0;
  std::map<std::string, int> applied;
  for (int round = 0; round < 60; ++round) {
    const GridOptions grid{.nx = 2 + round % 2, .ny = 2, .nz = 1 + round % 2, .jitter = 0.1,
                           .seed = static_cast<std::uint64_t>(round), .label_sides = true};
    HexMesh one_by_one = make_grid(grid);
    int label = 10;
    for (QuadHandle q : one_by_one.topology().quads())
      if (!one_by_one.topology().is_boundary(q) && q.index() % 3 == 0) one_by_one.set_quad_label(q, ++label);
    const HexMesh start = one_by_one;
    std::vector<std::string> script;
    std::size_t lost_one_by_one = 0;
    for (int step = 0; step < 12; ++step) {
      const std::string line = random_line(one_by_one, rng);
      const std::string before = test::fingerprint(one_by_one);
      try {
        lost_one_by_one += apply_operation(one_by_one, parse_operation(line)).lost_quad_labels.size();
        script.push_back(line);
        ++applied[line.substr(0, line.find(' '))];
      } catch (const OperationError&) {
        ASSERT_EQ(test::fingerprint(one_by_one), before) << "round " << round << ": refused " << line << " changed the mesh";
        continue;
      }
      const auto broken = test::broken_incidences(one_by_one);
      ASSERT_TRUE(broken.empty()) << "round " << round << " after " << line << ": " << broken.front();
    }
    HexMesh in_steps = start;
    const std::size_t lost_in_steps = all_or_nothing_in_steps(in_steps, [&] {
      std::size_t n = 0;
      for (const std::string& line : script) n += apply_operation(in_steps, parse_operation(line)).lost_quad_labels.size();
      return n;
    });
    std::string text;
    for (const std::string& line : script) text += line + "\n";
    ASSERT_EQ(test::fingerprint(in_steps), test::fingerprint(one_by_one)) << "round " << round << ":\n" << text;
    ASSERT_EQ(lost_in_steps, lost_one_by_one) << "round " << round << ":\n" << text;
    lines += static_cast<int>(script.size());
    lost += static_cast<int>(lost_one_by_one);
  }
  EXPECT_GT(lines, 200);
  EXPECT_GT(lost, 0);
  // Every form must actually be applied somewhere for the comparison to cover it.
  for (const char* name : {"ap", "fs", "oc", "oc-inverse", "oc-patch", "dice-sheet", "refine", "pillow"})
    EXPECT_GT(applied[name], 0) << name;
}

TEST(RandomOperations, OnTheRealMeshes) {
  HEXDUAL_REQUIRE_SHARED_DATA();
  std::mt19937_64 rng(7);
  for (const auto& [name, steps] : {std::pair{"fichera.vtk", 200}, std::pair{"beam-hex.vtk", 200},
                                    std::pair{"Cylinder.ovm", 100}, std::pair{"rockerarm.mesh", 20}}) {
    HexMesh mesh = read_mesh(test::shared_data() / "real" / name).mesh;
    int applied = 0;
    for (int step = 0; step < steps; ++step) {
      const std::size_t hexes = mesh.topology().num_hexes();
      try {
        random_operation(mesh, rng);
        ++applied;
      } catch (const OperationError&) {
        ASSERT_EQ(mesh.topology().num_hexes(), hexes) << name;
        continue;
      }
      ASSERT_EQ(mesh.topology().num_hexes() % 2, hexes % 2) << name;
    }
    const auto broken = test::broken_incidences(mesh);
    EXPECT_TRUE(broken.empty()) << name << ": " << (broken.empty() ? "" : broken.front());
    EXPECT_GT(applied, 0) << name;
  }
}

}  // namespace
}  // namespace hexdual
