// Tests of the format dispatch, atomic writing, and the refusal of states vertex lists cannot hold.
#include "hexdual/io/mesh_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "hexdual/generate/grid.h"
#include "hexdual/topology/hex_reference_element.h"
#include "io_test_helpers.h"
#include "test_support.h"

namespace hexdual {
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder for one test's files.
fs::path scratch_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("hexdual_mesh_io_" + name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// The atomic-pillow state (tests/test_support.h).
HexMesh make_pillow_mesh(QuadHandle& q1, QuadHandle& q2) {
  test::PillowState s = test::pillow_state();
  q1 = s.q1;
  q2 = s.q2;
  return std::move(s.mesh);
}

TEST(MeshIo, FormatForPath) {
  EXPECT_EQ(format_for_path("a/b.mesh"), MeshFormat::medit);
  EXPECT_EQ(format_for_path("b.VTK"), MeshFormat::vtk);
  EXPECT_EQ(format_for_path("b.vtu"), MeshFormat::vtu);
  EXPECT_EQ(format_for_path("b.msh"), MeshFormat::gmsh);
  EXPECT_EQ(format_for_path("c.INP"), MeshFormat::abaqus);
  EXPECT_EQ(format_for_path("b.ovm"), MeshFormat::ovm);
  for (const char* name : {"b.exo", "b.E", "b.ex2", "b.g"}) EXPECT_EQ(format_for_path(name), MeshFormat::exodus) << name;
  EXPECT_TRUE(can_read(MeshFormat::exodus));
  EXPECT_THROW((void)format_for_path("b.stl"), std::invalid_argument);
  EXPECT_THROW((void)format_for_path("noextension"), std::invalid_argument);
  EXPECT_TRUE(can_read(MeshFormat::medit));
  EXPECT_TRUE(can_read(MeshFormat::ovm));
  EXPECT_FALSE(can_read(MeshFormat::vtu));
}

TEST(MeshIo, ParseErrorMessage) {
  const ParseError with_line("a.mesh", 12, "bad thing");
  EXPECT_STREQ(with_line.what(), "a.mesh:12: bad thing");
  EXPECT_EQ(with_line.line(), 12u);
  EXPECT_EQ(with_line.source(), "a.mesh");
  EXPECT_EQ(with_line.message(), "bad thing");
  EXPECT_STREQ(ParseError("a.vtk", 0, "binary junk").what(), "a.vtk: binary junk");
}

// A coordinate that is not finite would give a file no reader takes (each refuses it): refused before the
// file is touched, in every format (review: the .mesh was written, over a good file).
TEST(MeshIo, AVertexThatIsNotFiniteIsNotWritten) {
  HexMesh mesh = make_grid({});
  mesh.set_position(VertexHandle(3), Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  const auto dir = std::filesystem::temp_directory_path() / "hexdual_not_finite";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const char* name : {"a.mesh", "a.vtk", "a.vtu", "a.msh", "a.inp", "a.ovm", "a.exo"}) {
    try {
      write_mesh(dir / name, mesh);
      ADD_FAILURE() << name << " was written";
    } catch (const UnrepresentableError& error) {
      EXPECT_NE(std::string(error.what()).find("vertex 3 has a coordinate that is not finite"), std::string::npos)
          << error.what();
    }
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST(MeshIo, WritesAndReadsEveryVertexListFormatByExtension) {
  const fs::path folder = scratch_folder("roundtrip");
  const HexMesh mesh = test::labelled_grid();
  const std::vector<std::string> names{"m.mesh", "m.vtk", "m.msh", "m.inp"};
  for (const std::string& name : names) {
    write_mesh(folder / name, mesh);
    const ReadResult back = read_mesh(folder / name);
    test::expect_same_mesh(mesh, back.mesh, /*vertex_labels=*/name != "m.msh");
  }
  write_mesh(folder / "m.vtu", mesh);
  EXPECT_TRUE(fs::exists(folder / "m.vtu"));
  EXPECT_THROW((void)read_mesh(folder / "m.vtu"), std::invalid_argument);
  // Only these files and the .vtu: no temporary left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), static_cast<std::ptrdiff_t>(names.size() + 1));
  fs::remove_all(folder);
}

TEST(MeshIo, ReadMeshReportsAMissingFileAndNamesTheSourceInErrors) {
  const fs::path folder = scratch_folder("errors");
  EXPECT_THROW((void)read_mesh(folder / "absent.mesh"), std::runtime_error);
  { std::ofstream(folder / "bad.mesh") << "MeshVersionFormatted 1\nDimension 3\nVertices\n1\n0 0 nan 0\n"; }
  try {
    (void)read_mesh(folder / "bad.mesh");
    ADD_FAILURE() << "no ParseError";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.line(), 5u);
    EXPECT_EQ(error.source(), (folder / "bad.mesh").string());
  }
  fs::remove_all(folder);
}

TEST(MeshIo, AGridIsRepresentable) { EXPECT_TRUE(representable_as_vertex_lists(test::labelled_grid()).empty()); }

TEST(MeshIo, AnAtomicPillowIsNotRepresentableAndNothingIsWritten) {
  QuadHandle q1, q2;
  const HexMesh mesh = make_pillow_mesh(q1, q2);
  const std::vector<std::string> problems = representable_as_vertex_lists(mesh);
  ASSERT_EQ(problems.size(), 1u);
  const std::string expected = "quads " + std::to_string(q1.index()) + " and " + std::to_string(q2.index()) +
                               " lie on the same vertices (4 5 6 7)";
  EXPECT_NE(problems[0].find(expected), std::string::npos) << problems[0];
  EXPECT_NE(problems[0].find(".ovm"), std::string::npos);

  const fs::path folder = scratch_folder("pillow");
  for (const char* name : {"p.mesh", "p.vtk", "p.vtu", "p.msh", "p.inp", "p.exo"}) {
    try {
      write_mesh(folder / name, mesh);
      ADD_FAILURE() << "no UnrepresentableError for " << name;
    } catch (const UnrepresentableError& error) {
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
    }
  }
  EXPECT_TRUE(fs::is_empty(folder));
  fs::remove_all(folder);
}

TEST(MeshIo, OrphanQuadsEdgesAndDuplicateEdgesAreNamed) {
  HexMesh mesh = test::unit_cube();
  const VertexHandle a = mesh.add_vertex(Vec3(5, 0, 0));
  const VertexHandle b = mesh.add_vertex(Vec3(6, 0, 0));
  const EdgeHandle lonely = mesh.add_edge(a, b);
  const EdgeHandle twin = mesh.add_edge(a, b);
  const std::vector<std::string> problems = representable_as_vertex_lists(mesh);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("edge " + std::to_string(lonely.index()) + " (vertices 8 9) is on no quad"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("edge " + std::to_string(twin.index())), std::string::npos) << problems[1];
  EXPECT_NE(problems[2].find("edges " + std::to_string(lonely.index()) + " and " + std::to_string(twin.index()) +
                             " join the same vertices (8 9)"), std::string::npos) << problems[2];

  HexMesh cube = test::unit_cube();
  cube.delete_hex(HexHandle(0));
  const std::vector<std::string> orphans = representable_as_vertex_lists(cube);
  ASSERT_EQ(orphans.size(), 6u);
  EXPECT_NE(orphans[0].find("quad 0 (vertices"), std::string::npos) << orphans[0];
  EXPECT_NE(orphans[0].find("is on no hex"), std::string::npos);
}

// Every writable format, the stream writers and Exodus's netCDF file alike.
TEST(MeshIo, AFailingWriteLeavesNoFile) {
  const fs::path folder = scratch_folder("failing");
  for (const char* name : {"m.mesh", "m.vtk", "m.vtu", "m.msh", "m.inp", "m.ovm", "m.exo"}) {
    EXPECT_THROW(write_mesh(folder / "no_such_dir" / name, test::unit_cube()), std::runtime_error) << name;
    EXPECT_TRUE(fs::is_empty(folder)) << name;
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace hexdual
