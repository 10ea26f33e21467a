#include "hexdual/dual/dual_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "hexdual/generate/bern_flip.h"
#include "hexdual/dual/sheet_diagram.h"
#include "hexdual/generate/grid.h"
#include "hexdual/ops/atomic_pillow.h"
#include "hexdual/ops/face_shrink.h"

namespace hexdual {
namespace {

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++count;
  return count;
}

// The whitespace-separated values of the DataArray named `name`.
std::vector<long long> data_array(const std::string& vtu, const std::string& name) {
  const std::size_t tag = vtu.find("Name=\"" + name + "\"");
  if (tag == std::string::npos) return {};
  const std::size_t begin = vtu.find('>', tag) + 1;
  const std::size_t end = vtu.find("</DataArray>", begin);
  std::istringstream in(vtu.substr(begin, end - begin));
  std::vector<long long> values;
  for (long long v = 0; in >> v;) values.push_back(v);
  return values;
}

// The points of a VTU piece, as (x, y, z).
std::vector<std::array<double, 3>> points_of(const std::string& vtu) {
  const std::size_t section = vtu.find("<Points>");
  if (section == std::string::npos) return {};
  const std::size_t begin = vtu.find('>', vtu.find("<DataArray", section)) + 1;
  std::istringstream in(vtu.substr(begin, vtu.find("</DataArray>", begin) - begin));
  std::vector<std::array<double, 3>> points;
  for (std::array<double, 3> p{}; in >> p[0] >> p[1] >> p[2];) points.push_back(p);
  return points;
}

template <class Write>
std::string written(Write write, const HexMesh& mesh, const HexDual& dual) {
  std::ostringstream out;
  write(out, mesh, dual);
  return out.str();
}

HexMesh unit_cube() { return make_grid(GridOptions{}); }

TEST(DualExport, SingleHexHasThreeSheetsAndThreeChords) {
  const HexMesh mesh = unit_cube();
  const HexDual dual = HexDual::build(mesh.topology());
  const std::string hexes = written(write_dual_mesh_vtu, mesh, dual);
  EXPECT_NE(hexes.find("NumberOfPoints=\"8\" NumberOfCells=\"1\""), std::string::npos);
  const std::set<long long> sheets{data_array(hexes, "sheet_0")[0], data_array(hexes, "sheet_1")[0],
                                   data_array(hexes, "sheet_2")[0]};
  EXPECT_EQ(sheets, (std::set<long long>{0, 1, 2}));

  const std::string surfaces = written(write_sheet_surfaces_vtu, mesh, dual);
  EXPECT_NE(surfaces.find("NumberOfPoints=\"12\" NumberOfCells=\"3\""), std::string::npos);  // 12 edge midpoints
  EXPECT_EQ(data_array(surfaces, "types"), (std::vector<long long>{9, 9, 9}));
  const auto sheet_ids = data_array(surfaces, "sheet");
  EXPECT_EQ(std::set<long long>(sheet_ids.begin(), sheet_ids.end()), (std::set<long long>{0, 1, 2}));

  const std::string curves = written(write_chord_curves_vtu, mesh, dual);
  EXPECT_NE(curves.find("NumberOfPoints=\"9\" NumberOfCells=\"6\""), std::string::npos);  // quad, hex, quad each
  EXPECT_EQ(data_array(curves, "chord"), (std::vector<long long>{0, 0, 1, 1, 2, 2}));
  EXPECT_EQ(data_array(curves, "types"), (std::vector<long long>(6, 3)));
}

TEST(DualExport, SheetQuadsAreTheMidSurfaceOfEachHex) {
  const HexMesh mesh = unit_cube();
  const HexDual dual = HexDual::build(mesh.topology());
  const std::string surfaces = written(write_sheet_surfaces_vtu, mesh, dual);
  // Direction d: the quad through the midpoints of the 4 edges along d lies in the plane x_d = 0.5, its
  // corners taking the values 0 and 1 in both other coordinates.
  const auto directions = data_array(surfaces, "direction");
  const auto connectivity = data_array(surfaces, "connectivity");
  const auto points = points_of(surfaces);
  EXPECT_EQ(directions, (std::vector<long long>{0, 1, 2}));
  ASSERT_EQ(connectivity.size(), 12U);
  ASSERT_EQ(points.size(), 12U);
  for (std::size_t cell = 0; cell < 3; ++cell) {
    const auto d = static_cast<std::size_t>(directions[cell]);
    std::set<std::array<double, 2>> others;
    for (std::size_t corner = 0; corner < 4; ++corner) {
      const std::array<double, 3>& p = points.at(static_cast<std::size_t>(connectivity[4 * cell + corner]));
      EXPECT_DOUBLE_EQ(p[d], 0.5) << "cell " << cell;
      others.insert({p[(d + 1) % 3], p[(d + 2) % 3]});
    }
    EXPECT_EQ(others, (std::set<std::array<double, 2>>{{0, 0}, {0, 1}, {1, 0}, {1, 1}})) << "cell " << cell;
  }
}

TEST(DualExport, PillowCountsAndClosedChords) {
  const HexMesh mesh = make_bern_flip_side("03");
  const HexDual dual = HexDual::build(mesh.topology());
  EXPECT_EQ(occurrences(written(write_dual_mesh_vtu, mesh, dual), "<DataArray"), 8U);  // 4 cell data, points, 3 cells
  const std::string surfaces = written(write_sheet_surfaces_vtu, mesh, dual);
  EXPECT_EQ(data_array(surfaces, "sheet").size(), 21U);  // 7 hexes x 3 directions
  // 3 open chords through the inner cube (4 quads, 3 hexes: 6 segments each) and 3 closed rings of 4
  // frustums around it (4 quads, 4 hexes: 8 segments each): 18 + 24.
  EXPECT_EQ(data_array(written(write_chord_curves_vtu, mesh, dual), "chord").size(), 42U);
}

TEST(DualExport, PathsFromAPrefix) {
  const DualExportPaths paths = dual_export_paths("out/cube.vtu");
  EXPECT_EQ(paths.mesh, std::filesystem::path("out/cube.vtu"));
  EXPECT_EQ(paths.sheets, std::filesystem::path("out/cube_sheets.vtu"));
  EXPECT_EQ(paths.chords, std::filesystem::path("out/cube_chords.vtu"));
  EXPECT_EQ(dual_export_paths("cube").sheets, std::filesystem::path("cube_sheets.vtu"));
}

TEST(DualExport, UnwritablePathThrows) {
  const HexMesh mesh = unit_cube();
  const HexDual dual = HexDual::build(mesh.topology());
  EXPECT_THROW(write_dual_vtu("/nonexistent-dir/x", mesh, dual), std::runtime_error);
}

// A dual built before an edit and not updated names dead entities: export and sheet diagrams refuse it,
// writing nothing, where they used to read past the kernel's arrays (review: a crash).
TEST(DualExport, ADualNotUpdatedAfterAnEditIsRefused) {
  HexMesh mesh = make_grid({.nx = 1, .ny = 1, .nz = 2});
  const HexDual before = HexDual::build(mesh.topology());
  const QuadHandle middle = mesh.topology().hex_quads(HexHandle(0))[5];
  (void)face_shrink(mesh, middle);
  const auto dir = std::filesystem::temp_directory_path() / "hexdual_stale_dual";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  try {
    (void)write_dual_vtu(dir / "stale", mesh, before);
    ADD_FAILURE() << "a stale dual was written";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("write_dual_vtu: the dual names quad " + std::to_string(middle.index())),
              std::string::npos)
        << error.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  const ChordId through = before.chord_of(middle);
  bool refused = false;
  for (const Sheet& sheet : before.sheets()) {
    if (std::find(sheet.quads.begin(), sheet.quads.end(), middle) == sheet.quads.end()) continue;
    EXPECT_THROW((void)build_sheet_diagram(mesh.topology(), before, sheet.id), std::invalid_argument);
    refused = true;
  }
  EXPECT_TRUE(refused && through.is_valid());
  // Face shrink adds edges and quads the old dual has not heard of: a dual that only names live entities
  // but misses some is refused too.
  HexMesh grown = make_grid({.nx = 1, .ny = 1, .nz = 2});
  const HexDual of_grown = HexDual::build(grown.topology());
  (void)atomic_pillow(grown, grown.topology().hex_quads(HexHandle(0))[0]);  // deletes nothing of the dual's
  EXPECT_THROW((void)write_dual_vtu(dir / "grown", grown, of_grown), std::invalid_argument);
  // Built again, both are written.
  EXPECT_NO_THROW((void)write_dual_vtu(dir / "fresh", mesh, HexDual::build(mesh.topology())));
  std::filesystem::remove_all(dir);
}

TEST(DualExport, MeshioReadsTheThreeFiles) {
  if (std::system("/usr/bin/python3 -c 'import meshio' >/dev/null 2>&1") != 0) GTEST_SKIP() << "meshio is absent";
  GridOptions options;
  options.nx = 3;
  options.ny = 2;
  options.nz = 2;
  const HexMesh mesh = make_grid(options);
  const HexDual dual = HexDual::build(mesh.topology());
  const auto dir = std::filesystem::temp_directory_path() / "hexdual_dual_export";
  std::filesystem::create_directories(dir);
  const DualExportPaths paths = write_dual_vtu(dir / "grid", mesh, dual);
  // Each file: the cell counts by type and the cell data names meshio sees.
  const std::string script =
      "import meshio, sys\n"
      "m = meshio.read(sys.argv[1]); assert [(c.type, len(c.data)) for c in m.cells] == [('hexahedron', 12)], m.cells\n"
      "assert sorted(m.cell_data) == ['label', 'sheet_0', 'sheet_1', 'sheet_2'], m.cell_data.keys()\n"
      "s = meshio.read(sys.argv[2]); assert [(c.type, len(c.data)) for c in s.cells] == [('quad', 36)], s.cells\n"
      "assert sorted(s.cell_data) == ['direction', 'hex', 'sheet']\n"
      "c = meshio.read(sys.argv[3]); assert [c0.type for c0 in c.cells] == ['line'], c.cells\n"
      "assert sorted(c.cell_data) == ['chord', 'closed', 'step']\n";
  const auto script_path = dir / "check.py";
  std::ofstream(script_path) << script;
  const std::string command = "/usr/bin/python3 '" + script_path.string() + "' '" + paths.mesh.string() + "' '" +
                              paths.sheets.string() + "' '" + paths.chords.string() + "'";
  EXPECT_EQ(std::system(command.c_str()), 0);
}

}  // namespace
}  // namespace hexdual
