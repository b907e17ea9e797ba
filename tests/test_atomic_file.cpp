#include "core/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/report_publish.hpp"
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

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every entry under `dir` (links by their target, files by their bytes), to compare before and after.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string key = e.path().lexically_relative(dir).string();
    if (e.is_symlink()) {
      out[key] = "-> " + fs::read_symlink(e.path()).string();
    } else if (e.is_directory()) {
      out[key] = "/";
    } else {
      out[key] = read(e.path());
    }
  }
  return out;
}

fs::path fresh(const std::string& name) {
  const fs::path d = scratch(name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(AtomicFile, AFileNamedLikeTheOldTemporaryIsNeverTouched) {
  const fs::path d = fresh("partial");
  std::ofstream(d / "out.csv.partial") << "mine";
  std::ofstream(d / "out.csv") << "old";
  {
    AtomicFile f(d / "out.csv", "--output");
    f.stream() << "new";
    f.commit();
  }
  EXPECT_EQ(read(d / "out.csv"), "new");
  EXPECT_EQ(read(d / "out.csv.partial"), "mine");
  { AtomicFile f(d / "out.csv", "--output"); }  // no commit: the user's file stays too
  EXPECT_EQ(read(d / "out.csv.partial"), "mine");
  EXPECT_EQ(tree(d).size(), 2U);  // no temporary left
}

TEST(AtomicFile, TheTemporaryIsHiddenBesideTheTargetAndNeverALink) {
  const fs::path d = fresh("links");
  std::ofstream(d / "keep.txt") << "keep";
  // Links at every name a temporary might have had, before or now.
  fs::create_symlink(d / "keep.txt", d / "e.svg.partial");
  fs::create_symlink(d / "keep.txt", d / ".e.svg.partial");
  {
    AtomicFile f(d / "e.svg", "--svg");
    bool hidden = false;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string n = e.path().filename().string();
      if (!e.is_symlink() && n.rfind(".e.svg.", 0) == 0) hidden = fs::is_regular_file(e.path());
    }
    EXPECT_TRUE(hidden) << "the temporary is .e.svg.<random>, a regular file of its own";
    f.stream() << "<svg/>";
    f.commit();
  }
  EXPECT_EQ(read(d / "keep.txt"), "keep");
  EXPECT_FALSE(fs::is_symlink(d / "e.svg"));
  EXPECT_EQ(read(d / "e.svg"), "<svg/>");
  EXPECT_TRUE(fs::is_symlink(d / "e.svg.partial"));
}

TEST(AtomicFile, TheNewFileHasTheUsualPermissions) {
  const fs::path d = fresh("mode");
  const mode_t mask = ::umask(022);
  {
    AtomicFile f(d / "a.txt", "--output");
    f.commit();
  }
  ::umask(mask);
  EXPECT_EQ(fs::status(d / "a.txt").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
}

TEST(AtomicFile, WritersOnOneTargetAtOnceDoNotCollide) {
  const fs::path d = fresh("two");
  std::vector<std::unique_ptr<AtomicFile>> files;
  for (int i = 0; i < 8; ++i) {
    files.push_back(std::make_unique<AtomicFile>(d / "t.txt", "--output"));
    files.back()->stream() << std::string(100000, static_cast<char>('a' + i));
  }
  EXPECT_EQ(tree(d).size(), 8U);  // eight temporaries of their own
  std::vector<std::thread> threads;
  for (auto& f : files) threads.emplace_back([&f] { f->commit(); });
  for (auto& t : threads) t.join();
  const std::string text = read(d / "t.txt");
  ASSERT_EQ(text.size(), 100000U);
  EXPECT_EQ(text, std::string(100000, text[0]));  // one writer's text whole
  files.clear();
  EXPECT_EQ(tree(d).size(), 1U);
}

TEST(AtomicFile, AFailedWriteNamesTheFileAndLeavesNothing) {
  AtomicFile f("/dev/full", "--output");
  f.stream() << std::string(1 << 17, 'x');
  EXPECT_THROW(f.check(), Error);
  try {
    f.commit();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "--output: cannot write /dev/full: No space left on device");
  }
}

// A report staged in `stage`, replacing an older one in `dir`.
struct Staged {
  fs::path dir;
  fs::path stage;
};

Staged staged_report(const std::string& name) {
  const fs::path root = fresh(name);
  Staged s{root / "out", root / "out" / ".stage"};
  for (const char* exp : {"a", "b"}) {
    fs::create_directories(s.stage / exp);
    std::ofstream(s.stage / exp / "summary.md") << "new " << exp;
    fs::create_directories(s.dir / exp);
    std::ofstream(s.dir / exp / "summary.md") << "old " << exp;
    std::ofstream(s.dir / exp / "extra.txt") << "old extra";
  }
  std::ofstream(s.stage / "index.md") << "new index";
  std::ofstream(s.stage / "index.html") << "new html";
  std::ofstream(s.dir / "index.md") << "old index";
  std::ofstream(s.dir / "notes.txt") << "a user's";
  return s;
}

TEST(ReportPublish, AFailureAtAnyStepLeavesTheFolderAsItWas) {
  for (int fail_at = 0;; ++fail_at) {
    Staged s = staged_report("publish");
    auto before = tree(s.dir);
    for (auto it = before.begin(); it != before.end();) it = it->first.rfind(".stage", 0) == 0 ? before.erase(it) : ++it;
    int step = 0;
    const RenameStep failing = [&](const fs::path& from, const fs::path& to) {
      if (step++ == fail_at) throw Error("--output: injected failure");
      fs::rename(from, to);
    };
    try {
      publish_staged(s.stage, s.dir, {}, failing);
    } catch (const Error&) {
      fs::remove_all(s.stage);
      EXPECT_EQ(tree(s.dir), before) << "failing rename " << fail_at;
      continue;
    }
    // Every step passed: the new report whole, the old folders replaced whole.
    EXPECT_GE(fail_at, 6);
    fs::remove(s.stage);
    EXPECT_EQ(tree(s.dir), (std::map<std::string, std::string>{{"a", "/"},
                                                                {"a/summary.md", "new a"},
                                                                {"b", "/"},
                                                                {"b/summary.md", "new b"},
                                                                {"index.html", "new html"},
                                                                {"index.md", "new index"},
                                                                {"notes.txt", "a user's"}}));
    break;
  }
}

TEST(ReportPublish, AnEntryOfTheWrongKindOrAnInputIsRefusedBeforeAnythingMoves) {
  const auto refused = [](const std::function<void(const Staged&)>& spoil, const std::vector<fs::path>& inputs,
                          const std::string& message) {
    Staged s = staged_report("refuse");
    spoil(s);
    const auto before = tree(s.dir);
    try {
      publish_staged(s.stage, s.dir, inputs);
      ADD_FAILURE() << message;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
    EXPECT_EQ(tree(s.dir), before) << message;
  };
  refused([](const Staged& s) { fs::remove_all(s.dir / "b"); std::ofstream(s.dir / "b") << "a file"; }, {},
          "b is not a folder");
  refused([](const Staged& s) { fs::create_directories(s.dir / "index.html"); }, {}, "index.html is a directory");
  refused([](const Staged& t) { std::ofstream(t.dir / "b" / "r.db") << "db"; }, {scratch("refuse") / "out/b/r.db"},
          "an input of the report");
}

}  // namespace
}  // namespace swarmbench
