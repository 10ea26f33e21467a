// Helpers shared by the C++ tests: where the shared data lives, and small meshes built by hand.
#pragma once

#include <filesystem>
#include <string>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual::test {

/// ../shared/data beside the project, or an empty path when it is absent (tests then skip).
std::filesystem::path shared_data();

/// The bytes of a file; empty when it cannot be read.
std::string file_text(const std::filesystem::path& path);

/// The text of a file of the project, by its path from the repository's root ("data/flips/10.recipe");
/// empty when it cannot be read.
std::string project_file(const std::string& relative_path);

/// One unit cube, corners in VTK order, built through build_hex_mesh.
HexMesh unit_cube();

/// The atomic-pillow state, built by hand with no vertex look-up: the unit cube H, and pillow hexes P1 and
/// P2 on its top face, on the same 8 vertices and sharing 5 quads; Q1 (on H and P1) and Q2 (on P2 only, the
/// boundary) lie on the same 4 vertices and edges.
struct PillowState {
  HexMesh mesh;
  HexHandle cube, p1, p2;
  QuadHandle q1, q2;
};
PillowState pillow_state();

/// The quad hexes a and b share (the first, if several), or an invalid handle.
QuadHandle quad_between(const HexMesh& mesh, HexHandle a, HexHandle b);

}  // namespace hexdual::test

#define HEXDUAL_REQUIRE_SHARED_DATA()                                              \
  do {                                                                             \
    if (::hexdual::test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent"; \
  } while (0)
