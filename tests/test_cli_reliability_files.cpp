// Output files that cannot destroy anything: temporaries
// of their own, reports all or nothing, a user's error exits 1 naming the path, never 3.
// Every file there before a command is checked by hash afterwards.
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <map>
#include <vector>

#include "cli_experiments_fixture.hpp"

namespace {

// FNV-1a, 64 bits: enough to tell a changed file.
std::string hash_of(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ULL;
  return fmt::format("{:016x}:{}", h, bytes.size());
}

class CliFiles : public CliExperiments {
 protected:
  // Every entry under `root` (the scratch folder by default): files by hash, links by target.
  std::map<std::string, std::string> hashes(const fs::path& root = {}) const {
    std::map<std::string, std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(root.empty() ? dir_ : root)) {
      const std::string key = e.path().string();
      if (e.is_symlink()) {
        out[key] = "-> " + fs::read_symlink(e.path()).string();
      } else if (e.is_directory()) {
        out[key] = "/";
      } else {
        out[key] = hash_of(slurp(e.path()));
      }
    }
    return out;
  }

  // Every entry of `before` is still there, unchanged, and no temporary is left.
  void expect_kept(const std::map<std::string, std::string>& before, const std::string& what) const {
    const auto after = hashes();
    for (const auto& [name, hash] : before) {
      const auto it = after.find(name);
      EXPECT_TRUE(it != after.end() && it->second == hash) << what << ": " << name << " changed or went away";
    }
    for (const auto& [name, hash] : after) {
      const std::string leaf = fs::path(name).filename().string();
      if (!before.count(name) && (leaf.rfind(".", 0) == 0 || leaf.find(".partial") != std::string::npos)) {
        ADD_FAILURE() << what << " left " << name;
      }
    }
  }

  // A command line run in the scratch folder.
  Result shell(const std::string& line) const { return Cli::shell("cd " + dir_.string() + " && " + line); }

  // A user's error: exit 1, one line naming `what`.
  static void expect_user_error(const Result& r, const std::string& what, const std::string& args) {
    EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("swarmbench: error: ", 0), 0U) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << args << " -> " << r.err;
  }

  std::string complete_db(const std::string& name) const {
    const std::string db = path(name).string();
    EXPECT_EQ(run("run " + path("spec.toml").string() + " --db " + db + " --quiet").code, 0);
    return db;
  }

  // The commands that write one file, each writing `out` from the database `db`.
  static std::vector<std::string> writers(const std::string& db, const std::string& out) {
    return {"export " + db + " --output " + out, "replay " + db + " 3 --svg " + out,
            "replay " + db + " 3 --trajectory " + out, "replay " + db + " 3 --html " + out, "simulate --svg " + out, "simulate --trajectory " + out};
  }
};

// Case 1: a database named like the old fixed temporary of the output.
TEST_F(CliFiles, ADatabaseNamedLikeTheOutputsTemporaryIsNeverTouched) {
  const std::string db = complete_db("data.partial");
  for (const std::string& args : writers(db, path("data").string())) {
    const auto before = hashes();
    const Result r = run(args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    expect_kept(before, args);
    EXPECT_TRUE(fs::is_regular_file(path("data"))) << args;
    fs::remove(path("data"));
  }
  // The report's own files: DIR/index.html.partial is the database.
  fs::create_directories(path("out"));
  fs::rename(db, path("out/index.html.partial"));
  const auto before = hashes();
  const Result r = run("report " + path("out/index.html.partial").string() + " -o " + path("out").string());
  EXPECT_EQ(r.code, 0) << r.err;
  expect_kept(before, "report");
  EXPECT_TRUE(fs::is_regular_file(path("out/index.html")));
}

// Case 2: a user's own file at the old temporary's name.
TEST_F(CliFiles, AUsersFileAtTheOldTemporarysNameStaysAsItWas) {
  const std::string db = complete_db("r.db");
  for (const std::string& args : writers(db, path("out.csv").string())) {
    std::ofstream(path("out.csv.partial")) << "a user's own file";
    std::ofstream(path(".out.csv.partial")) << "another";
    const auto before = hashes();
    const Result r = run(args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    expect_kept(before, args);
    EXPECT_NE(slurp(path("out.csv")), "a user's own file") << args;
    EXPECT_FALSE(slurp(path("out.csv")).empty()) << args;
    fs::remove(path("out.csv"));
  }
  fs::create_directories(path("out"));
  for (const char* name : {"index.md.partial", "index.html.partial", ".index.html.partial"}) {
    std::ofstream(path("out") / name) << "a user's " << name;
  }
  const auto before = hashes();
  const Result r = run("report " + db + " -o " + path("out").string());
  EXPECT_EQ(r.code, 0) << r.err;
  expect_kept(before, "report");
}

// Case 3: a link at the old temporary's name is never followed.
TEST_F(CliFiles, ALinkAtTheOldTemporarysNameIsNeverFollowed) {
  const std::string db = complete_db("r.db");
  std::ofstream(path("keep.txt")) << "keep me";
  for (const std::string& args : writers(db, path("e.svg").string())) {
    fs::create_symlink(path("keep.txt"), path("e.svg.partial"));
    const auto before = hashes();
    const Result r = run(args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    expect_kept(before, args);
    EXPECT_EQ(slurp(path("keep.txt")), "keep me") << args;
    EXPECT_FALSE(fs::is_symlink(path("e.svg"))) << args;
    fs::remove(path("e.svg"));
    fs::remove(path("e.svg.partial"));
  }
  fs::create_directories(path("out"));
  for (const char* name : {"index.md.partial", "index.html.partial"}) fs::create_symlink(path("keep.txt"), path("out") / name);
  const auto before = hashes();
  const Result r = run("report " + db + " -o " + path("out").string());
  EXPECT_EQ(r.code, 0) << r.err;
  expect_kept(before, "report");
  EXPECT_FALSE(fs::is_symlink(path("out/index.md")));
}

// Case 5: a folder where the report puts a file, inside an old experiment's folder: the
// old folder is replaced whole (docs/experiments.md), nothing else in DIR changes.
TEST_F(CliFiles, AReportReplacesAnExperimentsOldFolderWhole) {
  const std::string db = complete_db("r.db");
  fs::create_directories(path("out/killable/summary.md/deep"));
  std::ofstream(path("out/killable/summary.md/deep/x")) << "x";
  std::ofstream(path("out/notes.txt")) << "a user's notes";
  fs::create_directories(path("out/other"));
  std::ofstream(path("out/other/keep.md")) << "another experiment";
  auto before = hashes();
  for (auto it = before.begin(); it != before.end();) {
    it = it->first.find("/out/killable") != std::string::npos ? before.erase(it) : std::next(it);
  }
  const Result r = run("report " + db + " -o " + path("out").string());
  EXPECT_EQ(r.code, 0) << r.err;
  expect_kept(before, "report");
  EXPECT_TRUE(fs::is_regular_file(path("out/killable/summary.md")));
  EXPECT_FALSE(fs::exists(path("out/killable/summary.md/deep")));
  for (const auto& e : fs::directory_iterator(path("out"))) {
    EXPECT_NE(e.path().filename().string().rfind(".swarmbench", 0), 0U) << "left " << e.path();
  }
}

// Cases 5 and 7: a failure at each step of a report leaves DIR byte-identical: a file in
// the way of a folder, a folder in the way of a file, a failure while drawing (no gnuplot).
TEST_F(CliFiles, AFailedReportLeavesTheFolderByteIdentical) {
  const std::string db = complete_db("r.db");
  ASSERT_EQ(run("report " + db + " -o " + path("out").string()).code, 0);  // an old report to keep
  std::ofstream(path("out/notes.txt")) << "a user's notes";
  const std::string out = path("out").string();
  const auto check = [&](const std::string& line, const std::string& what) {
    const auto before = hashes();
    const Result r = shell(line);
    expect_user_error(r, what, line);
    EXPECT_EQ(hashes(), before) << line;
  };
  const std::string bin = SWARMBENCH_BIN;
  // No gnuplot: the staging fails half-way.
  check("PATH=/nonexistent " + bin + " report " + db + " -o " + out, "gnuplot not found");
  // Case 7: DIR/<exp> is a regular file.
  fs::rename(path("out/killable"), path("old-killable"));
  std::ofstream(path("out/killable")) << "a file";
  check(bin + " report " + db + " -o " + out, path("out/killable").string() + " is not a folder");
  fs::remove(path("out/killable"));
  fs::rename(path("old-killable"), path("out/killable"));
  // DIR/index.html is a directory.
  fs::remove(path("out/index.html"));
  fs::create_directories(path("out/index.html/x"));
  check(bin + " report " + db + " -o " + out, path("out/index.html").string() + " is a directory");
  fs::remove_all(path("out/index.html"));
  std::ofstream(path("out/index.html")) << "an old page";
  // DIR is a regular file, or under one.
  std::ofstream(path("file")) << "a file";
  check(bin + " report " + db + " -o " + path("file").string(), path("file").string());
  check(bin + " report " + db + " -o " + path("file/sub").string(), path("file/sub").string());
  // DIR holds the database inside the folder the report would replace.
  fs::copy_file(db, path("out/killable/r.db"));
  check(bin + " report " + path("out/killable/r.db").string() + " -o " + out, "an input of the report");
}

// Case 6: a DIR that cannot be written is a user's error (exit 1 naming it), as root too.
TEST_F(CliFiles, AnUnwritableReportFolderExitsOneNamingIt) {
  const std::string db = complete_db("r.db");
  // Where even root cannot create anything.
  for (const std::string& dir : {std::string("/proc"), std::string("/sys/swarmbench-report"), std::string("/proc/self")}) {
    const auto before = hashes();
    expect_user_error(run("report " + db + " -o " + dir), dir, dir);
    EXPECT_EQ(hashes(), before);
  }
  // Permission denied, as a user without root's powers.
  fs::create_directories(path("rodir"));
  fs::permissions(path("rodir"), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                     fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(dir_, fs::perms::all);  // the database's folder: a reader may need its -shm
  const std::string bin = SWARMBENCH_BIN;
  const std::string as_user = ::geteuid() == 0 ? "setpriv --reuid=nobody --regid=nogroup --clear-groups " : "";
  for (const std::string& args : {"report " + db + " -o " + path("rodir").string(),
                                  "report " + db + " -o " + path("rodir/sub").string(),
                                  "export " + db + " --output " + path("rodir/x.csv").string()}) {
    const auto before = hashes();
    const Result r = shell(as_user + bin + " " + args);
    expect_user_error(r, path("rodir").string(), args);
    EXPECT_NE(r.err.find("Permission denied"), std::string::npos) << r.err;
    EXPECT_EQ(hashes(), before) << args;
  }
}

// Case 14: a write that fails (a full disk, a file-size limit) names the file.
TEST_F(CliFiles, AFailedExportWriteNamesTheFile) {
  const std::string db = complete_db("r.db");
  const std::string bin = SWARMBENCH_BIN;
  // A file-size limit fails the write (EFBIG) where a full disk would (ENOSPC), anywhere.
  for (const char* format : {"csv", "json"}) {
    const auto before = hashes();
    const std::string line = "trap '' XFSZ; ulimit -f 4; " + bin + " export " + db + " --table steps --format " +
                             format + " --output " + path("big.out").string();
    expect_user_error(shell(line), "--output: cannot write " + path("big.out").string() + ": File too large", line);
    expect_kept(before, line);
    EXPECT_FALSE(fs::exists(path("big.out")));
  }
  // A full disk itself: a small tmpfs, where one can be mounted (root, outside most sandboxes).
  fs::create_directories(path("small"));
  if (::mount("tmpfs", path("small").c_str(), "tmpfs", 0, "size=16k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "); the file-size limit above stands in";
  }
  const std::string target = path("small/out.csv").string();
  const Result r = run("export " + db + " --table steps --output " + target);
  const bool left = fs::exists(target);
  ::umount(path("small").c_str());
  expect_user_error(r, "--output: cannot write " + target + ": No space left on device", "full tmpfs");
  EXPECT_FALSE(left);
}

}  // namespace
