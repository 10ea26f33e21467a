// Tests of the Exodus II reader and writer. The input files are made here through the netCDF C API
// directly, variable by variable (not by hexdual's writer), so the reader is checked against the format's
// layout as the Exodus II documentation gives it; the writer is checked by round trips here and by meshio
// and VTK in tests/cli/test_exodus_oracles.py.
#include "hexdual/io/exodus.h"

#include <gtest/gtest.h>
#include <unistd.h>
#include <netcdf.h>

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "io_test_helpers.h"
#include "test_support.h"

namespace hexdual {
namespace {

namespace fs = std::filesystem;

// A fresh folder of this process's own: CTest runs the tests in parallel processes.
fs::path scratch_folder(const std::string& name) {
  static int made = 0;
  const fs::path folder = fs::temp_directory_path() /
                          ("hexdual_exodus_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(made++));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// A netCDF file defined dimension by dimension and variable by variable; bytes() ends the definitions,
// writes the data given and returns the file.
class NetcdfFile {
 public:
  explicit NetcdfFile(int mode = NC_CLOBBER) : folder_(scratch_folder("build")) {
    EXPECT_EQ(nc_create((folder_ / "f.nc").c_str(), mode, &id_), NC_NOERR);
  }
  ~NetcdfFile() { fs::remove_all(folder_); }

  int dim(const std::string& name, std::size_t length) {
    int d = -1;
    EXPECT_EQ(nc_def_dim(id_, name.c_str(), length, &d), NC_NOERR) << name;
    return d;
  }
  int var(const std::string& name, nc_type type, const std::vector<int>& dims) {
    int v = -1;
    EXPECT_EQ(nc_def_var(id_, name.c_str(), type, static_cast<int>(dims.size()), dims.data(), &v), NC_NOERR) << name;
    return v;
  }
  void text(int var, const std::string& name, const std::string& value) {
    EXPECT_EQ(nc_put_att_text(id_, var, name.c_str(), value.size(), value.c_str()), NC_NOERR);
  }
  int ints(const std::string& name, const std::vector<int>& dims, std::vector<int> values) {
    const int v = var(name, NC_INT, dims);
    data_.push_back([this, v, values] { EXPECT_EQ(nc_put_var_int(id_, v, values.data()), NC_NOERR); });
    return v;
  }
  [[nodiscard]] int id() const { return id_; }
  // One name per row of `width` characters, NUL-padded.
  void names(const std::string& name, const std::vector<int>& dims, const std::vector<std::string>& rows, std::size_t width) {
    const int v = var(name, NC_CHAR, dims);
    std::string text(rows.size() * width, '\0');
    for (std::size_t i = 0; i < rows.size(); ++i) text.replace(i * width, rows[i].size(), rows[i]);
    data_.push_back([this, v, text] { EXPECT_EQ(nc_put_var_text(id_, v, text.data()), NC_NOERR); });
  }
  void doubles(const std::string& name, const std::vector<int>& dims, std::vector<double> values, nc_type type = NC_DOUBLE) {
    const int v = var(name, type, dims);
    data_.push_back([this, v, values] { EXPECT_EQ(nc_put_var_double(id_, v, values.data()), NC_NOERR); });
  }
  std::string bytes() {
    EXPECT_EQ(nc_enddef(id_), NC_NOERR);
    for (const auto& put : data_) put();
    EXPECT_EQ(nc_close(id_), NC_NOERR);
    return test::file_text(folder_ / "f.nc");
  }

 private:
  fs::path folder_;
  int id_ = -1;
  std::vector<std::function<void()>> data_;
};

// Two unit cubes in a row along x: nodes 1-8 the first cube, 9-12 the far side of the second.
const std::vector<double> xs{0, 1, 1, 0, 0, 1, 1, 0, 2, 2, 2, 2};
const std::vector<double> ys{0, 0, 1, 1, 0, 0, 1, 1, 0, 1, 0, 1};
const std::vector<double> zs{0, 0, 0, 0, 1, 1, 1, 1, 0, 0, 1, 1};
const std::vector<int> hex1{1, 2, 3, 4, 5, 6, 7, 8};
const std::vector<int> hex2{2, 9, 10, 3, 6, 11, 12, 7};

struct Parts {
  int num_dim = 3;
  bool coordz = true;
  bool single_coord = false;  // the old `coord` variable, as float
  std::vector<int> block_ids{10};
  std::vector<std::vector<int>> connectivity{[] {
    std::vector<int> both = hex1;
    both.insert(both.end(), hex2.begin(), hex2.end());
    return both;
  }()};
  std::vector<std::string> types{"HEX8"};
  std::vector<int> nodes_per_element{8};
  // side sets and node sets: id, then entries
  std::vector<std::pair<int, std::vector<std::array<int, 2>>>> side_sets;
  std::vector<std::pair<int, std::vector<int>>> node_sets;
  bool nodal_variable = false;
  int mode = NC_CLOBBER;
  std::vector<std::string> block_names, side_set_names, node_set_names;  // none when empty
  std::vector<int> node_num_map, elem_num_map;                           // none when empty
};

// An Exodus II file of `parts`, the layout of the Exodus II documentation.
std::string exodus_file(const Parts& p) {
  NetcdfFile f(p.mode);
  const float version = 8.0F;
  const int word_size = 8;
  EXPECT_EQ(nc_put_att_float(f.id(), NC_GLOBAL, "api_version", NC_FLOAT, 1, &version), NC_NOERR);
  EXPECT_EQ(nc_put_att_float(f.id(), NC_GLOBAL, "version", NC_FLOAT, 1, &version), NC_NOERR);
  EXPECT_EQ(nc_put_att_int(f.id(), NC_GLOBAL, "floating_point_word_size", NC_INT, 1, &word_size), NC_NOERR);
  f.dim("len_string", 33);
  const int len_name = f.dim("len_name", 33);
  f.dim("four", 4);
  const int time_step = f.dim("time_step", NC_UNLIMITED);
  const int num_dim = f.dim("num_dim", static_cast<std::size_t>(p.num_dim));
  const int num_nodes = f.dim("num_nodes", xs.size());
  std::size_t elements = 0;
  for (std::size_t b = 0; b < p.connectivity.size(); ++b) elements += p.connectivity[b].size() / p.nodes_per_element[b];
  const int num_elem = f.dim("num_elem", elements);
  const int num_el_blk = f.dim("num_el_blk", p.connectivity.size());
  f.var("time_whole", NC_DOUBLE, {time_step});
  f.var("coor_names", NC_CHAR, {num_dim, len_name});
  if (p.single_coord) {
    std::vector<double> all = xs;
    all.insert(all.end(), ys.begin(), ys.end());
    if (p.num_dim == 3) all.insert(all.end(), zs.begin(), zs.end());
    f.doubles("coord", {num_dim, num_nodes}, all, NC_FLOAT);
  } else {
    f.doubles("coordx", {num_nodes}, xs);
    f.doubles("coordy", {num_nodes}, ys);
    if (p.coordz) f.doubles("coordz", {num_nodes}, zs);
  }
  if (!p.block_ids.empty()) f.ints("eb_prop1", {num_el_blk}, p.block_ids);
  f.ints("eb_status", {num_el_blk}, std::vector<int>(p.connectivity.size(), 1));
  if (!p.block_names.empty()) f.names("eb_names", {num_el_blk, len_name}, p.block_names, 33);
  for (std::size_t b = 0; b < p.connectivity.size(); ++b) {
    const std::string k = std::to_string(b + 1);
    const int count = f.dim("num_el_in_blk" + k, p.connectivity[b].size() / p.nodes_per_element[b]);
    const int nodes = f.dim("num_nod_per_el" + k, p.nodes_per_element[b]);
    f.text(f.ints("connect" + k, {count, nodes}, p.connectivity[b]), "elem_type", p.types[b]);
  }
  if (!p.side_sets.empty()) {
    const int num = f.dim("num_side_sets", p.side_sets.size());
    std::vector<int> ids;
    for (const auto& set : p.side_sets) ids.push_back(set.first);
    f.ints("ss_prop1", {num}, ids);
    if (!p.side_set_names.empty()) f.names("ss_names", {num, len_name}, p.side_set_names, 33);
    for (std::size_t s = 0; s < p.side_sets.size(); ++s) {
      const std::string k = std::to_string(s + 1);
      const int count = f.dim("num_side_ss" + k, p.side_sets[s].second.size());
      std::vector<int> elements_of, sides_of;
      for (const auto& entry : p.side_sets[s].second) {
        elements_of.push_back(entry[0]);
        sides_of.push_back(entry[1]);
      }
      f.ints("elem_ss" + k, {count}, elements_of);
      f.ints("side_ss" + k, {count}, sides_of);
    }
  }
  if (!p.node_sets.empty()) {
    const int num = f.dim("num_node_sets", p.node_sets.size());
    std::vector<int> ids;
    for (const auto& set : p.node_sets) ids.push_back(set.first);
    f.ints("ns_prop1", {num}, ids);
    if (!p.node_set_names.empty()) f.names("ns_names", {num, len_name}, p.node_set_names, 33);
    for (std::size_t s = 0; s < p.node_sets.size(); ++s) {
      const std::string k = std::to_string(s + 1);
      const int count = f.dim("num_nod_ns" + k, p.node_sets[s].second.size());
      f.ints("node_ns" + k, {count}, p.node_sets[s].second);
    }
  }
  if (!p.node_num_map.empty()) f.ints("node_num_map", {num_nodes}, p.node_num_map);
  if (!p.elem_num_map.empty()) f.ints("elem_num_map", {num_elem}, p.elem_num_map);
  if (p.nodal_variable) {
    const int num = f.dim("num_nod_var", 2);
    f.var("name_nod_var", NC_CHAR, {num, len_name});
  }
  return f.bytes();
}

std::string two_hexes() { return exodus_file(Parts{}); }

void expect_error(const std::string& bytes, const std::string& fragment) {
  try {
    (void)read_exodus(bytes, "test.exo");
    ADD_FAILURE() << "no ParseError; expected '" << fragment << "'";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.line(), 0u);
    EXPECT_EQ(error.source(), "test.exo");
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

std::array<std::uint32_t, 4> sorted(std::array<std::uint32_t, 4> a) {
  std::sort(a.begin(), a.end());
  return a;
}

TEST(Exodus, ReadsTwoHexesWithTheirCoordinatesCornersAndBlockId) {
  const ReadResult result = read_exodus(two_hexes(), "two.exo");
  EXPECT_EQ(result.report.format, "exodus");
  const HexTopology& t = result.mesh.topology();
  ASSERT_EQ(t.num_vertices(), 12u);
  ASSERT_EQ(t.num_hexes(), 2u);
  for (std::uint32_t v = 0; v < 12; ++v) EXPECT_EQ(result.mesh.position(VertexHandle(v)), Vec3(xs[v], ys[v], zs[v]));
  const std::array<std::vector<int>, 2> expected{hex1, hex2};
  for (std::uint32_t h = 0; h < 2; ++h) {
    const auto corners = t.hex_vertices(HexHandle(h));
    for (int c = 0; c < 8; ++c) EXPECT_EQ(corners[c].index() + 1, static_cast<std::uint32_t>(expected[h][c]));
    EXPECT_EQ(result.mesh.hex_label(HexHandle(h)), 10);
  }
  EXPECT_EQ(t.num_quads(), 11u);  // the shared face once
  EXPECT_TRUE(result.report.skipped.empty());
  EXPECT_TRUE(result.report.findings.empty());
}

TEST(Exodus, BlockIdsLabelHexesAndAMissingOrZeroIdIsAFreeId) {
  Parts p;
  p.connectivity = {hex1, hex2};
  p.types = {"HEX8", "hexahedron"};
  p.nodes_per_element = {8, 8};
  p.block_ids = {7, 3};
  ReadResult result = read_exodus(exodus_file(p), "blocks.exo");
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 7);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(1)), 3);
  p.block_ids = {0, 3};
  result = read_exodus(exodus_file(p), "zero.exo");
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 1);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(1)), 3);
  // meshio writes ids 0 and 1: the 0 must not become the other block's 1. Two blocks, two labels.
  p.block_ids = {0, 1};
  result = read_exodus(exodus_file(p), "meshio.exo");
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 2);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(1)), 1);
  ASSERT_EQ(result.report.findings.size(), 1u);
  EXPECT_EQ(result.report.findings[0].code, "exodus-id-0");
  EXPECT_NE(result.report.findings[0].message.find("element block 1 has id 0; it is read as id 2"), std::string::npos)
      << result.report.findings[0].message;
  p.block_ids = {};
  result = read_exodus(exodus_file(p), "none.exo");
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 1);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(1)), 2);
}

// A TETRA block first (element 1), then a block of each hex (elements 2 and 3).
Parts tet_block_then_two_hex_blocks() {
  Parts p;
  p.connectivity = {{1, 2, 3, 5}, hex1, hex2};
  p.types = {"TETRA", "HEX", "HEX8"};
  p.nodes_per_element = {4, 8, 8};
  p.block_ids = {1, 2, 3};
  return p;
}

// The tets are skipped and counted, and so is a side-set side on a tet; global element numbers run across
// the blocks.
TEST(Exodus, OtherElementTypesAreSkippedAndCounted) {
  Parts p = tet_block_then_two_hex_blocks();
  p.side_sets = {{4, {{1, 1}, {3, 2}}}};
  const ReadResult result = read_exodus(exodus_file(p), "mixed.exo");
  EXPECT_EQ(result.mesh.topology().num_hexes(), 2u);
  EXPECT_EQ(result.mesh.hex_label(HexHandle(0)), 2);
  EXPECT_EQ(result.report.skipped.at("exodus element type TETRA4"), 1u);
  EXPECT_EQ(result.report.skipped.at("exodus side set sides on elements that are not hexes"), 1u);
  // Element 3 is the second hex; its side 2 is its nodes 2 3 7 6: 9 10 12 11, 0-based 8 9 11 10.
  const std::map<std::array<std::uint32_t, 4>, int> expected{{{8, 9, 10, 11}, 4}};
  EXPECT_EQ(test::face_labels_by_vertices(result.mesh), expected);
  Parts shells = p;
  shells.types = {"SHELL4", "HEX8", "HEX20"};
  shells.connectivity = {{1, 2, 3, 4}, hex1, std::vector<int>(20, 1)};
  shells.nodes_per_element = {4, 8, 20};
  shells.side_sets = {};
  const ReadResult other = read_exodus(exodus_file(shells), "shells.exo");
  EXPECT_EQ(other.mesh.topology().num_hexes(), 1u);
  EXPECT_EQ(other.report.skipped.at("exodus element type SHELL4"), 1u);
  EXPECT_EQ(other.report.skipped.at("exodus element type HEX20"), 1u);
}

// Nodes and elements are numbered from 1 across the blocks, or as node_num_map and elem_num_map say.
TEST(Exodus, NodesAndElementsAreNumberedAsTheFileNumbersThem) {
  Parts p = tet_block_then_two_hex_blocks();
  const ReadResult positions = read_exodus(exodus_file(p), "mixed.exo");
  EXPECT_EQ(positions.report.hex_numbers.name(0), "element 2");  // the tet is element 1
  EXPECT_EQ(positions.report.hex_numbers.name(1), "element 3");
  EXPECT_EQ(positions.report.vertex_numbers.name(11), "node 12");
  p.node_num_map = {101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112};
  p.elem_num_map = {70, 80, 90};
  const ReadResult mapped = read_exodus(exodus_file(p), "mapped.exo");
  EXPECT_EQ(mapped.report.hex_numbers.name(0), "element 80");
  EXPECT_EQ(mapped.report.hex_numbers.name(1), "element 90");
  EXPECT_EQ(mapped.report.vertex_numbers.name(0), "node 101");
  // A map that cannot number (a 0, a number twice) only names things: it is ignored with a warning.
  for (const std::vector<int>& bad : {std::vector<int>{70, 0, 90}, std::vector<int>{70, 90, 90}}) {
    p.elem_num_map = bad;
    const ReadResult ignored = read_exodus(exodus_file(p), "bad-map.exo");
    EXPECT_EQ(ignored.mesh.topology().num_hexes(), 2u);
    EXPECT_EQ(ignored.report.hex_numbers.name(0), "element 2");
    ASSERT_EQ(ignored.report.findings.size(), 1u);
    EXPECT_EQ(ignored.report.findings[0].code, "exodus-number-map-ignored");
    EXPECT_EQ(ignored.report.findings[0].severity, Severity::warning);
    EXPECT_EQ(ignored.report.vertex_numbers.name(0), "node 101");  // the node map still holds
  }
}

// Side sets label the quads named by (element, side) through the Exodus hex side table.
TEST(Exodus, SideSetsLabelTheQuadsOfTheirSides) {
  Parts p;
  // Set 21: element 1 side 1 (nodes 1 2 6 5) and side 4 (nodes 1 5 8 4); set 22: element 2 side 5 (its
  // nodes 1 4 3 2: 2 3 10 9) and side 6 (its nodes 5 6 7 8: 6 11 12 7).
  p.side_sets = {{21, {{1, 1}, {1, 4}}}, {22, {{2, 5}, {2, 6}}}};
  const ReadResult result = read_exodus(exodus_file(p), "sides.exo");
  const std::map<std::array<std::uint32_t, 4>, int> expected{{sorted({0, 1, 5, 4}), 21},
                                                             {sorted({0, 4, 7, 3}), 21},
                                                             {sorted({1, 2, 9, 8}), 22},
                                                             {sorted({5, 10, 11, 6}), 22}};
  EXPECT_EQ(test::face_labels_by_vertices(result.mesh), expected);
  EXPECT_TRUE(result.report.findings.empty());
  // The other four sides of the first hex, one set each.
  p.side_sets = {{1, {{1, 2}}}, {2, {{1, 3}}}, {3, {{1, 5}}}, {4, {{1, 6}}}};
  const ReadResult rest = read_exodus(exodus_file(p), "rest.exo");
  const std::map<std::array<std::uint32_t, 4>, int> others{
      {sorted({1, 2, 6, 5}), 1}, {sorted({2, 3, 7, 6}), 2}, {sorted({0, 3, 2, 1}), 3}, {sorted({4, 5, 6, 7}), 4}};
  EXPECT_EQ(test::face_labels_by_vertices(rest.mesh), others);
}

TEST(Exodus, NodeSetsLabelVerticesAndALaterSetWins) {
  Parts p;
  p.node_sets = {{3, {1, 2}}, {4, {2, 12}}};
  const ReadResult result = read_exodus(exodus_file(p), "nodes.exo");
  EXPECT_EQ(result.mesh.vertex_label(VertexHandle(0)), 3);
  EXPECT_EQ(result.mesh.vertex_label(VertexHandle(1)), 4);
  EXPECT_EQ(result.mesh.vertex_label(VertexHandle(11)), 4);
  EXPECT_EQ(result.mesh.vertex_label(VertexHandle(5)), 0);
  ASSERT_EQ(result.report.findings.size(), 1u);
  EXPECT_EQ(result.report.findings[0].code, "node-in-several-node-sets");
  EXPECT_EQ(result.report.findings[0].severity, Severity::warning);
  EXPECT_NE(result.report.findings[0].message.find("1 node(s)"), std::string::npos) << result.report.findings[0].message;
}

// Names of blocks and sets go into ReadReport::named_labels with their labels; the names hexdual's writer
// gives (block_<id>, ...) and empty ones do not.
TEST(Exodus, NamesOfBlocksAndSetsAreReportedWithTheirLabels) {
  Parts p;
  p.connectivity = {hex1, hex2};
  p.types = {"HEX8", "HEX8"};
  p.nodes_per_element = {8, 8};
  p.block_ids = {7, 3};
  p.block_names = {"steel", "block_3"};
  p.side_sets = {{21, {{1, 1}}}, {22, {{2, 2}}}};
  p.side_set_names = {"inlet", ""};
  p.node_sets = {{5, {1}}};
  p.node_set_names = {"fixed"};
  const ReadResult result = read_exodus(exodus_file(p), "names.exo");
  const std::map<std::string, int> expected{
      {"element block steel (hexes)", 7}, {"side set inlet (quads)", 21}, {"node set fixed (vertices)", 5}};
  EXPECT_EQ(result.report.named_labels, expected);
}

TEST(Exodus, ReadsTheOldSingleCoordVariableInFloatAndCountsResults) {
  Parts p;
  p.single_coord = true;
  p.nodal_variable = true;
  const ReadResult result = read_exodus(exodus_file(p), "coord.exo");
  ASSERT_EQ(result.mesh.topology().num_vertices(), 12u);
  EXPECT_EQ(result.mesh.position(VertexHandle(8)), Vec3(2, 0, 0));
  EXPECT_EQ(result.report.skipped.at("exodus nodal variables"), 2u);
}

// netCDF-4 (HDF5), 64-bit offset and CDF-5 files as well as classic ones (the other tests' files).
TEST(Exodus, ReadsNetcdf4And64BitOffsetAndCdf5Files) {
  for (const int format : {NC_NETCDF4, NC_64BIT_OFFSET, NC_64BIT_DATA}) {
    Parts p;
    p.mode = NC_CLOBBER | format;
    p.side_sets = {{21, {{1, 1}}}};
    p.node_sets = {{3, {1, 2}}};
    const ReadResult result = read_exodus(exodus_file(p), "formats.exo");
    EXPECT_EQ(result.mesh.topology().num_hexes(), 2u) << format;
    EXPECT_EQ(result.mesh.position(VertexHandle(11)), Vec3(2, 1, 1)) << format;
    EXPECT_EQ(test::face_labels_by_vertices(result.mesh).size(), 1u) << format;
    EXPECT_EQ(result.mesh.vertex_label(VertexHandle(1)), 3) << format;
  }
}

TEST(Exodus, ConnectivityOutOfRangeIsAnErrorNamingBlockAndElement) {
  Parts p;
  p.connectivity[0][12] = 13;  // element 2, corner 5
  expect_error(exodus_file(p), "element block 1 (id 10), element 2 of the block (element 2 of the file): node 13 is not in 1..12");
  p.connectivity[0][12] = 0;
  expect_error(exodus_file(p), "node 0 is not in 1..12");
}

TEST(Exodus, BadSideSetsAndNodeSetsAreErrors) {
  Parts p;
  p.side_sets = {{5, {{3, 1}}}};
  expect_error(exodus_file(p), "side set 1 (id 5), entry 1: element 3 is not in 1..2");
  p.side_sets = {{5, {{1, 7}}}};
  expect_error(exodus_file(p), "side 7 of hex element 1 is not in 1..6");
  p.side_sets = {};
  p.node_sets = {{6, {4, 13}}};
  expect_error(exodus_file(p), "node set 1 (id 6), entry 2: node 13 is not in 1..12");
}

TEST(Exodus, MissingCoordzIsAnError) {
  Parts p;
  p.coordz = false;
  expect_error(exodus_file(p), "no variable coordz");
}

TEST(Exodus, TwoDimensionsAreRefused) {
  Parts p;
  p.num_dim = 2;
  p.coordz = false;
  expect_error(exodus_file(p), "num_dim is 2: a hex mesh needs 3 coordinates");
}

TEST(Exodus, GarbageEmptyAndTruncatedFilesAreErrors) {
  expect_error("", "the file is empty");
  expect_error("solid cube\nfacet normal 0 0 1\n", "not a netCDF file");
  expect_error(std::string("CDF\x01", 4), "the netCDF header is cut short");
  const std::string whole = two_hexes();
  for (const std::size_t keep : {std::size_t{8}, std::size_t{100}, whole.size() / 2, whole.size() - 8}) {
    try {
      (void)read_exodus(whole.substr(0, keep), "cut.exo");
      ADD_FAILURE() << "a file cut to " << keep << " of " << whole.size() << " bytes was read";
    } catch (const ParseError& error) {
      EXPECT_EQ(error.source(), "cut.exo");
    }
  }
  Parts netcdf4;
  netcdf4.mode = NC_CLOBBER | NC_NETCDF4;
  const std::string hdf5 = exodus_file(netcdf4);
  for (const std::size_t keep : {std::size_t{8}, std::size_t{600}, hdf5.size() / 2, hdf5.size() - 8})
    EXPECT_THROW((void)read_exodus(hdf5.substr(0, keep), "cut.exo"), ParseError) << keep;
}

// A header whose num_nodes claims far more nodes than the file holds: refused before anything is allocated.
TEST(Exodus, ACountTheFileCannotHoldIsRefused) {
  std::string bytes = two_hexes();
  const std::string name("num_nodes\0\0\0", 12);  // names are padded to 4 bytes
  const std::size_t at = bytes.find(name);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at + 12, 4, std::string("\x10\x00\x00\x00", 4));  // 268 million nodes, big-endian
  expect_error(bytes, "");
}

// Inputs that crash or hang libnetcdf 4.9.0's classic-header parser (found by fuzzing; see
// tests/io/data/exodus_libnetcdf_crashes/README.md): the reader's own header check refuses them first.
TEST(Exodus, HeadersThatCrashLibnetcdfAreRefusedBeforeItSeesThem) {
  const fs::path folder = fs::path(HEXDUAL_SOURCE_DIR) / "tests/io/data/exodus_libnetcdf_crashes";
  const std::map<std::string, std::string> expected{
      {"huge_dimension_count.exo", "claims 788529169 entries in its dimension list, more than the file can hold"},
      {"hang_dimension_count.exo", "claims 100663313 entries in its dimension list"},
      {"huge_variable_count.exo", "claims 1342177299 entries in its variable list"},
      {"huge_variable_count_free.exo", "claims 1634756959 entries in its variable list"},
      {"negative_dimension_count.exo", "the netCDF header has a negative dimension list"}};
  for (const auto& [name, fragment] : expected) {
    const std::string bytes = test::file_text(folder / name);
    ASSERT_FALSE(bytes.empty()) << name;
    expect_error(bytes, fragment);
  }
}

// The header check's other refusals, on a sound file changed by hand.
TEST(Exodus, TheClassicHeaderCheckRefusesBadNamesTypesAndOffsets) {
  const std::string whole = two_hexes();
  const auto patched = [&](const std::string& find, const std::string& replacement, std::size_t skip = 0) {
    std::string bytes = whole;
    const std::size_t at = bytes.find(find);
    EXPECT_NE(at, std::string::npos) << find;
    bytes.replace(at + skip, replacement.size(), replacement);
    return bytes;
  };
  // A second dimension named like the first.
  expect_error(patched("len_name", "num_elem"), "two dimensions in the netCDF header are named num_elem");
  // A name with a NUL byte.
  expect_error(patched("four", std::string("fo\0r", 4)), "holds a NUL byte");
  // coordx's offset beyond the end of the file: its begin (4 bytes in CDF-1) follows its type (double, 6)
  // and its size (12 doubles).
  const std::string coordx_tail = std::string("\0\0\0\x06\0\0\0\x60", 8);
  std::string far = whole;
  const std::size_t name_at = far.find("coordx");
  ASSERT_NE(name_at, std::string::npos);
  const std::size_t type_at = far.find(coordx_tail, name_at);
  ASSERT_NE(type_at, std::string::npos);
  far.replace(type_at + 8, 4, std::string("\x7f\0\0\0", 4));
  expect_error(far, "variable coordx lies beyond the end of the file");
}

// hexes as sets of corner positions, each with its label
std::map<std::set<std::array<double, 3>>, int> hexes_by_corners(const HexMesh& mesh) {
  std::map<std::set<std::array<double, 3>>, int> out;
  for (HexHandle h : mesh.topology().hexes()) {
    std::set<std::array<double, 3>> corners;
    for (VertexHandle v : mesh.topology().hex_vertices(h)) {
      const Vec3 p = mesh.position(v);
      corners.insert({p.x(), p.y(), p.z()});
    }
    out[corners] = mesh.hex_label(h);
  }
  return out;
}

TEST(Exodus, RoundTripKeepsPointsHexesAndAllThreeKindsOfLabels) {
  const fs::path folder = scratch_folder("round");
  HexMesh mesh = test::grid_with_face_labels();
  // Interleave the hex labels so that blocks reorder the hexes, and leave one hex unlabelled.
  mesh.set_hex_label(HexHandle(0), 9);
  mesh.set_hex_label(HexHandle(3), 0);
  std::vector<std::string> warnings;
  WriteOptions options;
  options.warning = [&](const std::string& message) { warnings.push_back(message); };
  write_mesh(folder / "grid.exo", mesh, options);
  EXPECT_EQ(warnings, std::vector<std::string>{"the hexes without a label (1) are written with label 1 (Exodus II puts "
                                               "every element into a block with a positive id); they read back with it"});
  warnings.clear();  // a mesh without any hex label is one block, quietly
  write_mesh(folder / "plain.exo", test::unit_cube(), options);
  EXPECT_TRUE(warnings.empty());
  fs::remove(folder / "plain.exo");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);  // no temporary left
  const ReadResult back = read_mesh(folder / "grid.exo");
  EXPECT_EQ(back.report.format, "exodus");
  EXPECT_TRUE(back.report.findings.empty());
  EXPECT_TRUE(back.report.skipped.empty());
  const HexTopology& t = back.mesh.topology();
  ASSERT_EQ(t.num_vertices(), mesh.topology().num_vertices());
  for (std::uint32_t v = 0; v < t.num_vertices(); ++v) {
    EXPECT_EQ(back.mesh.position(VertexHandle(v)), mesh.position(VertexHandle(v)));
    EXPECT_EQ(back.mesh.vertex_label(VertexHandle(v)), mesh.vertex_label(VertexHandle(v))) << v;
  }
  // The unlabelled hex is in the block with the smallest free id: 1 (labels are 9, 2, 3).
  std::map<std::set<std::array<double, 3>>, int> expected = hexes_by_corners(mesh);
  for (auto& entry : expected)
    if (entry.second == 0) entry.second = 1;
  EXPECT_EQ(hexes_by_corners(back.mesh), expected);
  EXPECT_EQ(test::face_labels_by_vertices(back.mesh), test::face_labels_by_vertices(mesh));
  // Hexes are in block order: ids 1, 2, 3, 9.
  EXPECT_EQ(back.mesh.hex_label(HexHandle(0)), 1);
  EXPECT_EQ(back.mesh.hex_label(HexHandle(3)), 9);
  fs::remove_all(folder);
}

// A labelled quad inside the mesh is a side of two hexes: it is written once, as a side of one of them,
// and read back on the same quad.
TEST(Exodus, RoundTripKeepsALabelOnAnInteriorQuad) {
  const fs::path folder = scratch_folder("interior");
  HexMesh mesh = test::labelled_grid();
  const QuadHandle between = test::quad_between(mesh, HexHandle(0), HexHandle(1));
  ASSERT_TRUE(between.is_valid());
  mesh.set_quad_label(between, 77);
  write_exodus(folder / "inner.exo", mesh);
  const ReadResult back = read_mesh(folder / "inner.exo");
  EXPECT_EQ(test::face_labels_by_vertices(back.mesh), test::face_labels_by_vertices(mesh));
  EXPECT_TRUE(back.report.findings.empty());
  fs::remove_all(folder);
}

TEST(Exodus, RoundTripKeepsAnUnchangedOrderWhenLabelsAreInOrder) {
  const fs::path folder = scratch_folder("order");
  const HexMesh mesh = test::labelled_grid();  // hex labels 1..4 in hex order
  for (const char* name : {"m.exo", "m.e", "m.ex2", "m.g"}) {
    write_exodus(folder / name, mesh);
    test::expect_same_mesh(mesh, read_mesh(folder / name).mesh);
  }
  fs::remove_all(folder);
}

TEST(Exodus, WritesAndReadsAnEmptyMesh) {
  const fs::path folder = scratch_folder("empty");
  write_mesh(folder / "empty.exo", HexMesh());
  const ReadResult back = read_mesh(folder / "empty.exo");
  EXPECT_EQ(back.mesh.topology().num_vertices(), 0u);
  EXPECT_EQ(back.mesh.topology().num_hexes(), 0u);
  fs::remove_all(folder);
}

// Exodus stores raw doubles: a NaN or an infinity among the coordinates is refused as the text readers
// refuse them, naming the node, not passed on to writers that cannot hold it.
TEST(Exodus, ANonFiniteCoordinateIsRefused) {
  const fs::path folder = scratch_folder("nan");
  write_mesh(folder / "cube.exo", test::unit_cube());
  const std::string good = test::file_text(folder / "cube.exo");
  const std::string one("\x3f\xf0\0\0\0\0\0\0", 8);  // 1.0 as the big-endian double netCDF stores
  ASSERT_NE(good.find(one), std::string::npos);
  for (const char* bad : {"\x7f\xf8\0\0\0\0\0\0", "\x7f\xf0\0\0\0\0\0\0"}) {  // NaN, +inf
    std::string text = good;
    text.replace(text.find(one), 8, std::string(bad, 8));
    try {
      (void)read_exodus(text, "nan.exo");
      ADD_FAILURE() << "a non-finite coordinate was read";
    } catch (const ParseError& error) {
      EXPECT_NE(std::string(error.what()).find("has a coordinate that is not finite"), std::string::npos) << error.what();
    }
  }
  fs::remove_all(folder);
}

// Blocks are named by WriteOptions::label_names only for labels that are on hexes: the unlabelled hexes'
// block takes a free id, which must not borrow the name of a set no hex has any more.
TEST(Exodus, BlockNamesAreOnlyThoseOfLabelsOnHexes) {
  const fs::path folder = scratch_folder("names");
  WriteOptions options;
  options.label_names.hexes = {{1, "CORE"}, {7, "SHELL"}};
  HexMesh mesh = test::unit_cube();  // its hex unlabelled
  write_mesh(folder / "core.exo", mesh, options);
  EXPECT_TRUE(read_mesh(folder / "core.exo").report.label_names.hexes.empty());
  mesh.set_hex_label(HexHandle(0), 7);
  write_mesh(folder / "shell.exo", mesh, options);
  const ReadResult back = read_mesh(folder / "shell.exo");
  EXPECT_EQ(back.report.label_names.hexes, (std::map<int, std::string>{{7, "SHELL"}}));
  fs::remove_all(folder);
}

// A name longer than Exodus's 32 characters, or one that another block has, is written as block_ID, with a
// warning that says why; the file is still written.
TEST(Exodus, NamesExodusCannotHoldAreWarnedAbout) {
  const fs::path folder = scratch_folder("long_names");
  WriteOptions options;
  const std::string long_name(33, 'x');
  options.label_names.hexes = {{1, long_name}, {2, std::string(32, 'y')}, {3, "block_4"}};
  std::vector<std::string> warnings;
  options.warning = [&](const std::string& message) { warnings.push_back(message); };
  write_mesh(folder / "names.exo", test::labelled_grid(), options);  // hexes labelled 1..4
  const std::vector<std::string> expected{
      "the element block with id 1 is named '" + long_name + "', but it is longer than Exodus's 32 characters: "
      "written as block_1",
      "the element block with id 3 is named 'block_4', but another one has it too: written as block_3"};
  EXPECT_EQ(warnings, expected);
  const ReadResult back = read_mesh(folder / "names.exo");
  EXPECT_EQ(back.report.label_names.hexes, (std::map<int, std::string>{{2, std::string(32, 'y')}}));
  fs::remove_all(folder);
}

// A number above Exodus's 32-bit integers cannot go into a number map: the map is left out (positions
// stand), with a warning naming the number; the other map is still written.
TEST(Exodus, NumbersAbove32BitsAreAWarning) {
  const fs::path folder = scratch_folder("big_numbers");
  WriteOptions options;
  options.hex_numbers = FileNumbers{"element", 0, {3000000000ULL}};
  options.vertex_numbers = FileNumbers{"node", 101, {}};
  std::vector<std::string> warnings;
  options.warning = [&](const std::string& message) { warnings.push_back(message); };
  write_mesh(folder / "big.exo", test::unit_cube(), options);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "element 3000000000 is larger than Exodus's 32-bit numbers hold: the elements are "
                         "numbered 1, 2, ... in the file order instead");
  const ReadResult back = read_mesh(folder / "big.exo");
  EXPECT_EQ(back.report.hex_numbers.name(0), "element 1");
  EXPECT_EQ(back.report.vertex_numbers.name(0), "node 101");
  fs::remove_all(folder);
}

TEST(Exodus, AnAtomicPillowIsRefusedBeforeAnyFileIsMade) {
  const fs::path folder = scratch_folder("pillow");
  const test::PillowState s = test::pillow_state();
  try {
    write_mesh(folder / "p.exo", s.mesh);
    ADD_FAILURE() << "no UnrepresentableError";
  } catch (const UnrepresentableError& error) {
    EXPECT_NE(std::string(error.what()).find("Exodus II"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("lie on the same vertices"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(fs::is_empty(folder));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace hexdual
