// Reading in a child process: the mesh and report come back as read_mesh gives them, byte for byte, and a
// crash, a hang or a stopped wait in the child is an exception in the caller. The damaged HDF5 files are
// those of tests/io/data/exodus_libnetcdf_crashes/ (README there), on which libhdf5 crashes or runs on.
#include "hexdual/io/read_mesh_isolated.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io_test_helpers.h"
#include "test_support.h"

namespace hexdual {
namespace {

namespace fs = std::filesystem;

fs::path data_folder() { return fs::path(HEXDUAL_SOURCE_DIR) / "tests/io/data/exodus_libnetcdf_crashes"; }

// A fresh folder of this process's own: CTest runs the tests in parallel processes.
class ReadMeshIsolated : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("hexdual_isolated_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path path = folder_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // A damaged HDF5 file of the test data under a name the readers take for Exodus.
  fs::path damaged(const std::string& data_name) const {
    const fs::path path = folder_ / (data_name + ".exo");
    fs::copy_file(data_folder() / (data_name + ".exo.hdf5"), path);
    return path;
  }

  fs::path folder_;
};

// No child left behind: none to reap, none running.
void expect_no_child() {
  errno = 0;
  EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

void expect_same_numbers(const FileNumbers& a, const FileNumbers& b) {
  EXPECT_EQ(a.noun, b.noun);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.numbers, b.numbers);
  EXPECT_EQ(a.count, b.count);
}

// Three bricks with sparse numbers, a fourth that repeats a corner (a finding), set names that are not UTF-8
// (Latin-1 e acute) and a comment line the reader skips.
constexpr const char* deck = R"(*HEADING
bricks
*NODE
1, 0, 0, 0
2, 1, 0, 0
3, 1, 1, 0
4, 0, 1, 0
5, 0, 0, 1
6, 1, 0, 1
7, 1, 1, 1
8, 0, 1, 1
9, 2, 0, 0
10, 2, 1, 0
11, 2, 0, 1
12, 2, 1, 1
*ELEMENT, TYPE=C3D8R, ELSET=ACI)"
                             "\xc9"
                             R"(R
70, 1, 2, 3, 4, 5, 6, 7, 8
1017, 2, 9, 10, 3, 6, 11, 12, 7
5, 2, 9, 10, 10, 6, 11, 12, 7
*NSET, NSET=FIX)"
                             "\xe9"
                             R"(
1, 4, 5, 8
)";

TEST_F(ReadMeshIsolated, TheChildGivesWhatReadMeshGivesByteForByte) {
  const fs::path path = write("bricks.inp", deck);
  const ReadResult here = read_mesh(path);
  const ReadResult there = read_mesh_in_child(path, {}, {});
  expect_no_child();
  test::expect_same_mesh(here.mesh, there.mesh);
  const ReadReport& a = here.report;
  const ReadReport& b = there.report;
  EXPECT_EQ(a.format, b.format);
  EXPECT_EQ(a.skipped, b.skipped);
  EXPECT_EQ(a.named_labels, b.named_labels);
  EXPECT_EQ(a.label_names.vertices, b.label_names.vertices);
  EXPECT_EQ(a.label_names.hexes, b.label_names.hexes);
  EXPECT_EQ(a.label_names.quads, b.label_names.quads);
  ASSERT_EQ(a.label_names.vertices.size(), 1u);
  EXPECT_EQ(b.label_names.vertices.begin()->second, "FIX\xe9");  // as the file spells it, not UTF-8
  EXPECT_EQ(a.hex_element_type, b.hex_element_type);
  EXPECT_EQ(b.hex_element_type, "C3D8R");
  expect_same_numbers(a.vertex_numbers, b.vertex_numbers);
  expect_same_numbers(a.hex_numbers, b.hex_numbers);
  EXPECT_EQ(b.hex_numbers.numbers, (std::vector<std::uint64_t>{70, 1017}));
  EXPECT_EQ(a.vertex_numbers_are_ids, b.vertex_numbers_are_ids);
  EXPECT_EQ(a.hex_numbers_are_ids, b.hex_numbers_are_ids);
  ASSERT_EQ(a.findings.size(), b.findings.size());
  ASSERT_FALSE(b.findings.empty());
  for (std::size_t i = 0; i < a.findings.size(); ++i) {
    EXPECT_EQ(a.findings[i].severity, b.findings[i].severity);
    EXPECT_EQ(a.findings[i].code, b.findings[i].code);
    EXPECT_EQ(a.findings[i].message, b.findings[i].message);
    EXPECT_EQ(a.findings[i].vertices, b.findings[i].vertices);
    EXPECT_EQ(a.findings[i].hexes, b.findings[i].hexes);
    EXPECT_EQ(a.findings[i].file_elements, b.findings[i].file_elements);
  }
  EXPECT_EQ(b.findings[0].file_elements, std::vector<std::uint64_t>{5});
}

TEST_F(ReadMeshIsolated, AParseErrorComesBackWithItsSourceAndLine) {
  const fs::path path = write("bad.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n2\n0 0 0 0\n1 x 0 0\n");
  std::string message_here;
  try {
    (void)read_mesh(path);
  } catch (const ParseError& error) {
    message_here = error.what();
  }
  ASSERT_FALSE(message_here.empty());
  try {
    (void)read_mesh_in_child(path, {}, {});
    FAIL() << "no error";
  } catch (const ParseError& error) {
    EXPECT_EQ(error.what(), message_here);
    EXPECT_EQ(error.line(), 6u);
    EXPECT_EQ(error.source(), path.string());
  }
  expect_no_child();
}

TEST_F(ReadMeshIsolated, ACrashInTheChildIsAnErrorHere) {
  const fs::path path = damaged("hdf5_segfault_one_byte");
  ASSERT_TRUE(is_hdf5_file(path));
  try {
    (void)read_mesh_isolated(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    // A signal ("crashed"), or under AddressSanitizer, which catches the signal, an exit without an answer.
    const std::string message = error.what();
    EXPECT_TRUE(message.find("crashed") != std::string::npos || message.find("gave no answer") != std::string::npos)
        << message;
    EXPECT_EQ(message.rfind(path.string(), 0), 0u) << message;
  }
  expect_no_child();
}

TEST_F(ReadMeshIsolated, AChildThatRunsOnIsKilledAtTheTimeout) {
  const fs::path path = damaged("hdf5_hang_once");
  ChildReadOptions child;
  child.timeout = std::chrono::seconds(1);
  const auto start = std::chrono::steady_clock::now();
  try {
    (void)read_mesh_in_child(path, {}, child);
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("did not finish in 1 s"), std::string::npos) << error.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  expect_no_child();
}

TEST_F(ReadMeshIsolated, AProgressCallbackThatThrowsStopsTheWait) {
  // As Python's Ctrl-C does: the child is killed and reaped, the exception reaches the caller.
  const fs::path path = damaged("hdf5_hang_once");
  ReadOptions options;
  int calls = 0;
  options.progress = [&calls](double fraction) {
    EXPECT_EQ(fraction, 0.0);
    if (++calls == 2) throw std::logic_error("stopped");
  };
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW((void)read_mesh_isolated(path, options), std::logic_error);
  EXPECT_EQ(calls, 2);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  expect_no_child();
}

// The open file descriptors of process `pid`.
std::vector<int> open_files(pid_t pid) {
  std::vector<int> fds;
  for (const auto& entry : fs::directory_iterator(fs::path("/proc") / std::to_string(pid) / "fd"))
    fds.push_back(std::stoi(entry.path().filename().string()));
  std::sort(fds.begin(), fds.end());
  return fds;
}

TEST_F(ReadMeshIsolated, TheChildKeepsNoFileOfTheCallerOpen) {
  // A file of the caller's, open across the read: the child has only the standard streams and its pipe.
  std::ofstream held(folder_ / "held.txt");
  const fs::path path = damaged("hdf5_hang_once");
  std::vector<int> child_files;
  ReadOptions options;
  options.progress = [&child_files](double) {
    std::ifstream children(fs::path("/proc/self/task") / std::to_string(::gettid()) / "children");
    pid_t child = 0;
    ASSERT_TRUE(children >> child);
    child_files = open_files(child);
    throw std::logic_error("seen");
  };
  EXPECT_THROW((void)read_mesh_isolated(path, options), std::logic_error);
  ASSERT_EQ(child_files.size(), 4u);
  EXPECT_EQ(std::vector<int>(child_files.begin(), child_files.begin() + 3), (std::vector<int>{0, 1, 2}));
  EXPECT_GT(open_files(::getpid()).size(), 4u);  // the caller has more: the held file, the test's own
  expect_no_child();
}

TEST_F(ReadMeshIsolated, OtherFilesAreReadHereWithTheirProgress) {
  const fs::path path = write("bricks.inp", deck);
  EXPECT_FALSE(is_hdf5_file(path));
  ReadOptions options;
  std::vector<double> fractions;
  options.progress = [&fractions](double fraction) { fractions.push_back(fraction); };
  const ReadResult read = read_mesh_isolated(path, options);
  EXPECT_EQ(read.mesh.topology().num_hexes(), 2u);
  ASSERT_FALSE(fractions.empty());
  EXPECT_EQ(fractions.back(), 1.0);
  EXPECT_FALSE(is_hdf5_file(data_folder() / "huge_dimension_count.exo"));  // a classic netCDF file
}

}  // namespace
}  // namespace hexdual
