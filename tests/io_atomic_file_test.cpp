#include "io/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>
#include "support/scratch_dir.h"

namespace fs = std::filesystem;
using hongsim::io::AtomicOutputFile;
using hongsim::io::write_file_atomically;

namespace {

using hongsim::testing_support::ScratchDir;
using hongsim::testing_support::slurp;

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

}  // namespace

TEST(IoAtomicFile, WritesContentsAndLeavesNoTempFile) {
  ScratchDir dir("writes");
  const fs::path file = dir.path / "out.txt";
  write_file_atomically(file, std::string("hello\n\0binary", 13));
  EXPECT_EQ(slurp(file), std::string("hello\n\0binary", 13));
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{"out.txt"});
}

TEST(IoAtomicFile, CreatesParentDirectoriesAndReplacesExistingFile) {
  ScratchDir dir("parents");
  const fs::path file = dir.path / "a" / "b" / "out.txt";
  write_file_atomically(file, "old contents that are longer");
  write_file_atomically(file, "new");
  EXPECT_EQ(slurp(file), "new");
  EXPECT_EQ(entries(file.parent_path()), std::vector<std::string>{"out.txt"});
}

TEST(IoAtomicFile, FailureLeavesExistingFileUntouched) {
  ScratchDir dir("nonclobber");
  const fs::path file = dir.path / "out.txt";
  write_file_atomically(file, "precious");
  // A directory where the temp file should go makes the write fail (permissions would not:
  // tests may run as root).
  fs::create_directory(hongsim::io::temp_path_for(file));
  try {
    write_file_atomically(file, "replacement");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ": cannot write"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(slurp(file), "precious");
}

TEST(IoAtomicFile, UnwritableLocationNamesThePath) {
  ScratchDir dir("unwritable");
  const fs::path blocker = dir.path / "not_a_dir";
  write_file_atomically(blocker, "x");
  const fs::path file = blocker / "sub" / "out.txt";
  try {
    write_file_atomically(file, "y");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": ", 0), 0u) << e.what();
  }
}

TEST(IoAtomicFile, TempPathIsASiblingWithThePid) {
  EXPECT_EQ(hongsim::io::temp_path_for("/x/y/out.json"),
            fs::path("/x/y/out.json.tmp." + std::to_string(::getpid())));
}

TEST(IoAtomicOutputFile, CommitPublishesWholeFileOnlyAtTheEnd) {
  ScratchDir dir("stream_commit");
  const fs::path file = dir.path / "sub" / "table.csv";
  write_file_atomically(file, "old");
  {
    AtomicOutputFile out(file);
    out.stream() << "a,b\n";
    out.stream() << "1,2\n";
    out.stream().flush();
    EXPECT_EQ(slurp(file), "old");  // readers still see the previous version
    out.commit();
    EXPECT_THROW(out.commit(), std::runtime_error);
  }
  EXPECT_EQ(slurp(file), "a,b\n1,2\n");
  EXPECT_EQ(entries(file.parent_path()), std::vector<std::string>{"table.csv"});
}

TEST(IoAtomicOutputFile, DestructionWithoutCommitDiscardsTempFile) {
  ScratchDir dir("stream_abandon");
  const fs::path file = dir.path / "table.csv";
  write_file_atomically(file, "old");
  try {
    AtomicOutputFile out(file);
    out.stream() << "half a tab";
    throw std::runtime_error("simulated failure while producing the output");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(slurp(file), "old");
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{"table.csv"});

  { AtomicOutputFile never_committed(dir.path / "new.csv"); }
  EXPECT_FALSE(fs::exists(dir.path / "new.csv"));
  EXPECT_EQ(entries(dir.path), std::vector<std::string>{"table.csv"});
}
