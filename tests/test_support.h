// Helpers shared by the C++ tests: where the shared data lives, and small meshes built by hand.
#pragma once

#include <filesystem>
#include <string>

#include "hexdual/mesh/hex_mesh.h"

namespace hexdual::test {

/// ../shared/data beside the project, or an empty path when it is absent (tests then skip).
std::filesystem::path shared_data();

/// One unit cube, corners in VTK order, built through build_hex_mesh.
HexMesh unit_cube();

/// The quad hexes a and b share (the first, if several), or an invalid handle.
QuadHandle quad_between(const HexMesh& mesh, HexHandle a, HexHandle b);

}  // namespace hexdual::test

#define HEXDUAL_REQUIRE_SHARED_DATA()                                              \
  do {                                                                             \
    if (::hexdual::test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent"; \
  } while (0)
