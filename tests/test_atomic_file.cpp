#include "core/atomic_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace swarmbench {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("swarmbench-atomic-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(AtomicFile, CommitWritesTheWholeFile) {
  const fs::path p = scratch("a.txt");
  {
    AtomicFile f(p, "--out");
    f.stream() << "hello\n";
    EXPECT_FALSE(fs::exists(p));  // nothing visible before commit
    f.commit();
  }
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "hello\n");
  EXPECT_FALSE(fs::exists(p.string() + ".partial"));
}

TEST(AtomicFile, NoCommitLeavesNothingAndKeepsTheOldFile) {
  const fs::path p = scratch("b.txt");
  { std::ofstream(p) << "old"; }
  {
    AtomicFile f(p, "--out");
    f.stream() << "new";
  }
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "old");
  EXPECT_FALSE(fs::exists(p.string() + ".partial"));
}

TEST(AtomicFile, UnwritablePathFailsAtOnceNamingTheField) {
  try {
    AtomicFile f("/nonexistent-dir/x.csv", "--trajectory");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--trajectory: cannot write /nonexistent-dir/x.csv"),
              std::string::npos);
  }
  EXPECT_THROW(AtomicFile(fs::temp_directory_path(), "--svg"), Error);  // a directory
}

}  // namespace
}  // namespace swarmbench
