#include "test_support.h"

#include <fstream>
#include <iterator>

#include "hexdual/mesh/build_hex_mesh.h"
#include "hexdual/topology/hex_reference_element.h"

namespace hexdual::test {

std::filesystem::path shared_data() {
  std::filesystem::path path(HEXDUAL_SHARED_DATA);
  return std::filesystem::is_directory(path) ? path : std::filesystem::path();
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string project_file(const std::string& relative_path) {
  return file_text(std::filesystem::path(HEXDUAL_SOURCE_DIR) / relative_path);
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

PillowState pillow_state() {
  PillowState s;
  HexMesh& m = s.mesh;
  std::array<VertexHandle, 12> v;
  for (int i = 0; i < 12; ++i)
    v[i] = m.add_vertex(Vec3((i % 4 == 1 || i % 4 == 2) ? 1 : 0, (i % 4 >= 2) ? 1 : 0, i / 4));
  auto edge = [&](int a, int b) { return m.add_edge(v[a], v[b]); };
  std::array<EdgeHandle, 12> ce;
  for (int i = 0; i < 12; ++i) ce[i] = edge(reference_hex::edge_corners[i][0], reference_hex::edge_corners[i][1]);
  auto quad_of = [&](std::array<int, 4> c, std::array<EdgeHandle, 4> e) {
    return m.add_quad({v[c[0]], v[c[1]], v[c[2]], v[c[3]]}, e);
  };
  std::array<QuadHandle, 6> cq;
  cq[0] = quad_of({0, 4, 7, 3}, {ce[8], ce[7], ce[11], ce[3]});
  cq[1] = quad_of({1, 2, 6, 5}, {ce[1], ce[10], ce[5], ce[9]});
  cq[2] = quad_of({0, 1, 5, 4}, {ce[0], ce[9], ce[4], ce[8]});
  cq[3] = quad_of({3, 7, 6, 2}, {ce[11], ce[6], ce[10], ce[2]});
  cq[4] = quad_of({0, 3, 2, 1}, {ce[3], ce[2], ce[1], ce[0]});
  cq[5] = quad_of({4, 5, 6, 7}, {ce[4], ce[5], ce[6], ce[7]});
  s.q1 = cq[5];
  s.cube = m.add_hex({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]}, cq);
  s.q2 = quad_of({4, 5, 6, 7}, {ce[4], ce[5], ce[6], ce[7]});
  std::array<EdgeHandle, 4> up{edge(4, 8), edge(5, 9), edge(6, 10), edge(7, 11)};
  std::array<EdgeHandle, 4> inner{edge(8, 9), edge(9, 10), edge(10, 11), edge(11, 8)};
  const QuadHandle top = quad_of({8, 9, 10, 11}, inner);
  const QuadHandle x0 = quad_of({4, 8, 11, 7}, {up[0], inner[3], up[3], ce[7]});
  const QuadHandle x1 = quad_of({5, 6, 10, 9}, {ce[5], up[2], inner[1], up[1]});
  const QuadHandle y0 = quad_of({4, 5, 9, 8}, {ce[4], up[1], inner[0], up[0]});
  const QuadHandle y1 = quad_of({7, 11, 10, 6}, {up[3], inner[2], up[2], ce[6]});
  s.p1 = m.add_hex({v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]}, {x0, x1, y0, y1, s.q1, top});
  s.p2 = m.add_hex({v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]}, {x0, x1, y0, y1, s.q2, top});
  return s;
}

}  // namespace hexdual::test
