#pragma once
// Runs the swarmbench executable in a scratch folder and checks what a user would see.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_scratch_dir("swarmbench-cli-");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path path(const std::string& name) const { return dir_ / name; }

  Result run(const std::string& args) const { return shell(std::string(SWARMBENCH_BIN) + " " + args); }

  // A shell command line, its output captured, no input.
  Result shell(const std::string& line) const {
    const std::string cmd = line + " >" + path("stdout").string() + " 2>" + path("stderr").string() + " </dev/null";
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    r.out = slurp(path("stdout"));
    r.err = slurp(path("stderr"));
    fs::remove(path("stdout"));
    fs::remove(path("stderr"));
    return r;
  }

  // A bad input: non-zero exit, one line on stderr naming `field`, no files left.
  void expect_refused(const std::string& args, const std::string& field) const {
    const Result r = run(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("swarmbench: error: ", 0), 0U) << r.err;
    EXPECT_NE(r.err.find(field), std::string::npos) << args << " -> " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      ADD_FAILURE() << args << " left " << entry.path();
    }
  }

  // The same, but files already in the folder may stay (and must stay unchanged).
  void expect_refused_keeping(const std::string& args, const std::string& field) const {
    const Result r = run(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(field), std::string::npos) << args << " -> " << r.err;
    EXPECT_TRUE(r.out.empty()) << args << " printed " << r.out;
  }

  fs::path dir_;
};

}  // namespace
