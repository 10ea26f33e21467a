// Tests of the VTU writer: the XML holds the points, hexes and labels, and meshio (the independent oracle,
// when Debian's python3 has it) reads it back to the same arrays.
#include "hexdual/io/vtu.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>

#include "io_test_helpers.h"
#include "test_support.h"

namespace hexdual {
namespace {

namespace fs = std::filesystem;

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

TEST(Vtu, WritesPointsCellsAndLabels) {
  std::ostringstream out;
  write_vtu(out, test::labelled_grid());
  const std::string text = out.str();
  EXPECT_NE(text.find("NumberOfPoints=\"18\" NumberOfCells=\"4\""), std::string::npos);
  EXPECT_EQ(count_of(text, "<DataArray"), 6u);
  EXPECT_EQ(count_of(text, "</DataArray>"), 6u);
  EXPECT_NE(text.find("Name=\"connectivity\""), std::string::npos);
  EXPECT_NE(text.find("\n8\n16\n24\n32\n"), std::string::npos);  // offsets
  EXPECT_TRUE(text.ends_with("</VTKFile>\n"));
}

// Labelled quads are quad cells (type 9) after the hexes, with offsets of 4 and labels after the hexes'.
TEST(Vtu, WritesLabelledQuadsAfterTheHexes) {
  std::ostringstream out;
  write_vtu(out, test::grid_with_face_labels());
  const std::string text = out.str();
  EXPECT_NE(text.find("NumberOfPoints=\"18\" NumberOfCells=\"14\""), std::string::npos);
  EXPECT_NE(text.find("\n32\n36\n40\n"), std::string::npos);  // offsets: the first quads after 4 hexes
  EXPECT_NE(text.find("\n12\n12\n12\n12\n9\n"), std::string::npos);  // types
  EXPECT_EQ(count_of(text, "<DataArray"), 6u);
  std::ostringstream plain;
  write_vtu(plain, test::labelled_grid());
  EXPECT_EQ(plain.str().find("\n9\n"), std::string::npos);
}

TEST(Vtu, RefusesAnOrphanQuad) {
  HexMesh mesh = test::unit_cube();
  mesh.delete_hex(HexHandle(0));
  std::ostringstream out;
  EXPECT_THROW(write_vtu(out, mesh), UnrepresentableError);
  EXPECT_TRUE(out.str().empty());
}

TEST(Vtu, MeshioReadsIt) {
  if (std::system("/usr/bin/python3 -c 'import meshio' > /dev/null 2>&1") != 0) GTEST_SKIP() << "no meshio";
  // Names of this process's own: test runs of other builds may run at the same time.
  const std::string unique = std::to_string(::getpid());
  const fs::path path = fs::temp_directory_path() / ("hexdual_vtu_test_" + unique + ".vtu");
  write_mesh(path, test::labelled_grid());
  // meshio must see 18 points, 4 hexahedra with the grid's first hex, and the labels.
  const std::string script =
      "import meshio, sys\n"
      "m = meshio.read(sys.argv[1])\n"
      "assert len(m.points) == 18, len(m.points)\n"
      "assert [c.type for c in m.cells] == ['hexahedron'], m.cells\n"
      "assert m.cells[0].data.shape == (4, 8)\n"
      "assert list(m.cells[0].data[0]) == [0, 1, 4, 3, 9, 10, 13, 12], m.cells[0].data[0]\n"
      "assert list(m.cell_data['label'][0]) == [1, 2, 3, 4]\n"
      "assert int(m.point_data['label'][4]) == 11\n"
      "assert abs(m.points[17][2] - (0.7 + 1e10)) < 1e-3\n";
  const fs::path script_path = fs::temp_directory_path() / ("hexdual_vtu_test_" + unique + ".py");
  { std::ofstream(script_path) << script; }
  const std::string command = "/usr/bin/python3 " + script_path.string() + " " + path.string();
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  fs::remove(path);
  fs::remove(script_path);
}

}  // namespace
}  // namespace hexdual
