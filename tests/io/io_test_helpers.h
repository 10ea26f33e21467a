// Helpers for the vertex-list format tests: a small labelled mesh, mesh comparison, and file text.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>

#include "test_support.h"
#include "hexdual/io/mesh_io.h"
#include "hexdual/mesh/build_hex_mesh.h"

namespace hexdual::test {

/// 2 x 2 x 1 hexes with non-integer coordinates and labels on vertices and hexes.
inline HexMesh labelled_grid() {
  HexMeshSource source;
  auto id = [](int i, int j, int k) { return static_cast<std::uint32_t>(i + 3 * (j + 3 * k)); };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        source.points.emplace_back(i + 0.1 * j + 1.0 / 3.0, j - 1e-17 * i, 0.7 * k + 1e10 * (i == 2 && j == 2));
        source.point_labels.push_back(i * 10 + j + k);
      }
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      source.hexes.push_back({id(i, j, 0), id(i + 1, j, 0), id(i + 1, j + 1, 0), id(i, j + 1, 0), id(i, j, 1),
                              id(i + 1, j, 1), id(i + 1, j + 1, 1), id(i, j + 1, 1)});
      source.hex_labels.push_back(1 + i + 2 * j);
    }
  return build_hex_mesh(source).mesh;
}

/// Same points, hexes (by corner indices) and hex labels; vertex labels too when `vertex_labels`.
inline void expect_same_mesh(const HexMesh& expected, const HexMesh& actual, bool vertex_labels = true) {
  const HexTopology& a = expected.topology();
  const HexTopology& b = actual.topology();
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  ASSERT_EQ(a.num_hexes(), b.num_hexes());
  EXPECT_EQ(a.num_quads(), b.num_quads());
  EXPECT_EQ(a.num_edges(), b.num_edges());
  for (std::uint32_t v = 0; v < a.num_vertices(); ++v) {
    EXPECT_EQ(expected.position(VertexHandle(v)), actual.position(VertexHandle(v))) << "vertex " << v;
    if (vertex_labels) EXPECT_EQ(expected.vertex_label(VertexHandle(v)), actual.vertex_label(VertexHandle(v)));
  }
  for (std::uint32_t h = 0; h < a.num_hexes(); ++h) {
    const auto va = a.hex_vertices(HexHandle(h));
    const auto vb = b.hex_vertices(HexHandle(h));
    EXPECT_TRUE(std::equal(va.begin(), va.end(), vb.begin())) << "hex " << h;
    EXPECT_EQ(expected.hex_label(HexHandle(h)), actual.hex_label(HexHandle(h))) << "hex " << h;
  }
}

/// labelled_grid() with labels on some of its boundary quads: three distinct labels (one negative), and
/// some boundary quads left unlabelled.
inline HexMesh grid_with_face_labels() {
  HexMesh mesh = labelled_grid();
  const std::vector<QuadHandle> boundary = mesh.topology().boundary_quads();
  for (std::size_t i = 0; i < boundary.size(); ++i)
    if (i % 3 != 0) mesh.set_quad_label(boundary[i], std::array<int, 3>{7, 30, -2}[i % 3 == 1 ? 0 : (i / 3) % 2 + 1]);
  return mesh;
}

/// The nonzero quad labels of `mesh` by the sorted vertex indices of their quads.
inline std::map<std::array<std::uint32_t, 4>, int> face_labels_by_vertices(const HexMesh& mesh) {
  std::map<std::array<std::uint32_t, 4>, int> labels;
  for (QuadHandle q : mesh.topology().quads()) {
    if (mesh.quad_label(q) == 0) continue;
    std::array<std::uint32_t, 4> key;
    const auto vertices = mesh.topology().quad_vertices(q);
    for (int i = 0; i < 4; ++i) key[i] = vertices[i].index();
    std::sort(key.begin(), key.end());
    labels[key] = mesh.quad_label(q);
  }
  return labels;
}

/// `text` with line `number` (from 1) replaced by `replacement`.
inline std::string replace_line(const std::string& text, std::size_t number, const std::string& replacement) {
  std::istringstream in(text);
  std::string line, out;
  for (std::size_t i = 1; std::getline(in, line); ++i) out += (i == number ? replacement : line) + "\n";
  return out;
}

/// Runs `read` on `text` and expects a ParseError at `line` whose message contains `fragment`.
template <class Read>
void expect_parse_error(Read read, const std::string& text, std::size_t line, const std::string& fragment) {
  try {
    (void)read(text, "test", ReadOptions{});
    ADD_FAILURE() << "no ParseError; expected line " << line << " with '" << fragment << "'";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.line(), line) << error.what();
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

}  // namespace hexdual::test
