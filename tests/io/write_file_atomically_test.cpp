// Tests of write_file_atomically: whole or nothing, symbolic links followed, permission bits kept.
#include "hexdual/io/write_file_atomically.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace hexdual {
namespace {

namespace fs = std::filesystem;

fs::path scratch_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("hexdual_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& path, const std::string& text) {
  write_stream_atomically(path, [&](std::ostream& out) { out << text; });
}

std::ptrdiff_t entries(const fs::path& folder) {
  return std::distance(fs::directory_iterator(folder), fs::directory_iterator());
}

TEST(WriteFileAtomically, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path folder = scratch_folder("failure");
  write_text(folder / "a.txt", "old");
  EXPECT_THROW(write_stream_atomically(folder / "a.txt",
                                       [](std::ostream& out) {
                                         out << "half of the new";
                                         throw std::runtime_error("the writer failed");
                                       }),
               std::runtime_error);
  EXPECT_EQ(contents(folder / "a.txt"), "old");
  EXPECT_EQ(entries(folder), 1);
  fs::remove_all(folder);
}

TEST(WriteFileAtomically, ASymbolicLinkIsFollowedAndStays) {
  const fs::path folder = scratch_folder("link");
  fs::create_directories(folder / "real");
  write_text(folder / "real" / "target.txt", "old");
  fs::create_symlink("real/target.txt", folder / "link.txt");  // relative: resolved from the link's folder
  write_text(folder / "link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(folder / "link.txt")));
  EXPECT_EQ(contents(folder / "real" / "target.txt"), "new");
  // A chain of two links, the last one dangling: the file it names is made.
  fs::create_symlink(folder / "real" / "made.txt", folder / "dangling.txt");
  fs::create_symlink("dangling.txt", folder / "chain.txt");
  write_text(folder / "chain.txt", "made");
  EXPECT_EQ(contents(folder / "real" / "made.txt"), "made");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(folder / "chain.txt")));
  EXPECT_EQ(entries(folder / "real"), 2);  // no temporary left in the target's folder
  EXPECT_EQ(entries(folder), 4);
  fs::remove_all(folder);
}

TEST(WriteFileAtomically, ALinkLoopAndAFolderAreRefusedByName) {
  const fs::path folder = scratch_folder("loop");
  fs::create_symlink("b", folder / "a");
  fs::create_symlink("a", folder / "b");
  try {
    write_text(folder / "a", "x");
    ADD_FAILURE() << "no error for a loop of links";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("symbolic links"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find((folder / "a").string()), std::string::npos) << error.what();
  }
  fs::create_directories(folder / "sub");
  fs::create_symlink("sub", folder / "to_sub");
  EXPECT_THROW(write_text(folder / "to_sub", "x"), std::runtime_error);
  EXPECT_EQ(entries(folder), 4);
  fs::remove_all(folder);
}

TEST(WriteFileAtomically, ASetOfFilesAppearsTogetherOrNotAtAll) {
  const fs::path folder = scratch_folder("set");
  write_text(folder / "b.txt", "old b");
  const auto text = [](std::string content) { return [content](std::ostream& out) { out << content; }; };
  const std::vector<StreamToWrite> failing{
      {folder / "a.txt", text("new a")},
      {folder / "b.txt", text("new b")},
      {folder / "c.txt", [](std::ostream&) { throw std::runtime_error("the third writer failed"); }}};
  EXPECT_THROW(write_streams_atomically(failing), std::runtime_error);
  EXPECT_FALSE(fs::exists(folder / "a.txt"));
  EXPECT_EQ(contents(folder / "b.txt"), "old b");
  EXPECT_EQ(entries(folder), 1);  // no temporaries
  fs::create_directories(folder / "d.txt");  // a folder in the way of the last file: refused before any write
  const std::vector<StreamToWrite> blocked{{folder / "a.txt", text("new a")}, {folder / "d.txt", text("d")}};
  EXPECT_THROW(write_streams_atomically(blocked), std::runtime_error);
  EXPECT_EQ(entries(folder), 2);
  const std::vector<StreamToWrite> fine{{folder / "a.txt", text("new a")}, {folder / "b.txt", text("new b")}};
  write_streams_atomically(fine);
  EXPECT_EQ(contents(folder / "a.txt"), "new a");
  EXPECT_EQ(contents(folder / "b.txt"), "new b");
  EXPECT_EQ(entries(folder), 3);
  fs::remove_all(folder);
}

// A FIFO (as a device or /dev/stdout) is written in place: renaming a file onto it would replace it.
TEST(WriteFileAtomically, APipeIsWrittenInPlace) {
  const fs::path folder = scratch_folder("fifo");
  const fs::path fifo = folder / "pipe.svg";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = contents(fifo); });
  write_text(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(received, "through the pipe");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(entries(folder), 1);
  fs::remove_all(folder);
}

// A file with another hard link keeps its inode (the other name sees the new content); a long name still
// has room for its temporary's.
TEST(WriteFileAtomically, HardLinksStayAndLongNamesFit) {
  const fs::path folder = scratch_folder("links");
  write_text(folder / "a.txt", "old");
  fs::create_hard_link(folder / "a.txt", folder / "b.txt");
  write_text(folder / "a.txt", "new");
  EXPECT_EQ(contents(folder / "b.txt"), "new");
  EXPECT_EQ(fs::hard_link_count(folder / "a.txt"), 2u);
  const fs::path long_name = folder / (std::string(240, 'n') + ".mesh");
  write_text(long_name, "long");
  EXPECT_EQ(contents(long_name), "long");
  EXPECT_EQ(entries(folder), 3);
  fs::remove_all(folder);
}

// A read-only file is refused, as the shell's `>` refuses it (root may write it, as with `>`).
TEST(WriteFileAtomically, AReadOnlyFileIsRefused) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write a read-only file";
  const fs::path folder = scratch_folder("read_only");
  write_text(folder / "r.txt", "old");
  fs::permissions(folder / "r.txt", fs::perms::owner_read, fs::perm_options::replace);
  EXPECT_THROW(write_text(folder / "r.txt", "new"), std::runtime_error);
  EXPECT_EQ(contents(folder / "r.txt"), "old");
  fs::permissions(folder / "r.txt", fs::perms::owner_all, fs::perm_options::replace);
  fs::remove_all(folder);
}

TEST(WriteFileAtomically, AReplacedFileKeepsItsPermissionBits) {
  const fs::path folder = scratch_folder("permissions");
  write_text(folder / "private.txt", "old");
  fs::permissions(folder / "private.txt", fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  write_text(folder / "private.txt", "new");
  EXPECT_EQ(contents(folder / "private.txt"), "new");
  EXPECT_EQ(fs::status(folder / "private.txt").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace hexdual
