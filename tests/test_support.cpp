#include "test_support.h"

#include "hexdual/mesh/build_hex_mesh.h"

namespace hexdual::test {

std::filesystem::path shared_data() {
  std::filesystem::path path(HEXDUAL_SHARED_DATA);
  return std::filesystem::is_directory(path) ? path : std::filesystem::path();
}

HexMesh unit_cube() {
  HexMeshSource source;
  source.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  source.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  return build_hex_mesh(source).mesh;
}

QuadHandle quad_between(const HexMesh& mesh, HexHandle a, HexHandle b) {
  for (QuadHandle q : mesh.topology().hex_quads(a))
    if (mesh.topology().local_face(b, q) >= 0) return q;
  return QuadHandle();
}

}  // namespace hexdual::test
