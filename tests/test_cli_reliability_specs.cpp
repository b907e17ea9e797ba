// Bad specs and scenario files as a user meets them: refused with exit 1 or 2 (never 3,
// an internal error), by messages that name the spec's own keys and lines, every
// unknown key of a file at once.
#include <sys/stat.h>

#include <algorithm>
#include <vector>

#include "cli_fixture.hpp"

namespace {

const char* good_spec = R"(name = "bad"
runs = 1
[world]
robots = 3
obstacles = 2
horizon = 20
[[algorithms]]
name = "random"
[[algorithms]]
name = "pso"
)";

class CliReliabilitySpecs : public Cli {
 protected:
  // `good_spec` with `from` replaced by `to`, written to spec.toml; its path.
  std::string spec_with(const std::string& from, const std::string& to) const {
    std::string text = good_spec;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    std::ofstream(path("spec.toml")) << text;
    return path("spec.toml").string();
  }

  // `run` on a spec: refused as a user's error, with `what` in its message.
  Result refused_run(const std::string& spec, const std::string& what) const {
    const Result r = run("run " + spec + " --db " + path("r.db").string() + " --quiet");
    EXPECT_TRUE(r.code == 1 || r.code == 2) << r.code << " " << r.err;
    EXPECT_EQ(r.err.rfind("swarmbench: error: ", 0), 0U) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("r.db"))) << "a refused spec made a database";
    return r;
  }

  static int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }
};

// Case 8: 0 meant "unset" inside, so density = 0 ran a default world.
TEST_F(CliReliabilitySpecs, DensityZeroOrNotPositiveIsRefusedAtItsLine) {
  for (const char* value : {"0", "0.0", "-1", "inf", "nan", "[25, 0]"}) {
    const Result r = refused_run(spec_with("horizon = 20", std::string("horizon = 20\ndensity = ") + value),
                                 "spec.toml:7:11: world.density: ");
    EXPECT_NE(r.err.find("is out of range; allowed (0, 1000000]"), std::string::npos) << value << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
  }
}

// Case 10: a FIFO with no writer blocked for ever; `timeout` guards the test.
TEST_F(CliReliabilitySpecs, PathsThatAreNotRegularFilesAreRefusedWithoutReading) {
  ASSERT_EQ(::mkfifo(path("spec.fifo").c_str(), 0600), 0);
  fs::create_directory(path("spec.d"));
  const std::string bin = std::string("timeout 20 ") + SWARMBENCH_BIN;
  struct Case {
    std::string args;
    std::string what;
  };
  const std::vector<Case> cases{
      {"run " + path("spec.fifo").string(), "spec: cannot read " + path("spec.fifo").string() + ": it is a FIFO"},
      {"run " + path("spec.d").string(), "spec: cannot read " + path("spec.d").string() + ": it is a directory"},
      {"run /dev/zero", "spec: cannot read /dev/zero: it is a device"},
      {"simulate --scenario " + path("spec.fifo").string(),
       "--scenario: cannot read " + path("spec.fifo").string() + ": it is a FIFO"},
      {"simulate --scenario /dev/zero", "--scenario: cannot read /dev/zero: it is a device"},
  };
  for (const auto& c : cases) {
    const std::string cmd = bin + " " + c.args + " >/dev/null 2>" + path("stderr").string() + " </dev/null";
    const int status = std::system(cmd.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    const std::string err = slurp(path("stderr"));
    EXPECT_TRUE(code == 1 || code == 2) << c.args << ": exit " << code << " (124: it hung) " << err;
    EXPECT_EQ(lines(err), 1) << err;
    EXPECT_NE(err.find(c.what), std::string::npos) << c.args << " -> " << err;
  }
  EXPECT_TRUE(fs::is_fifo(path("spec.fifo")));
}

// Case 13: a key that is there with a value of the wrong type says so; it is not "missing".
TEST_F(CliReliabilitySpecs, AKeyOfTheWrongTypeIsNamedWithItsLineAndTheTypeExpected) {
  const std::vector<std::pair<std::pair<std::string, std::string>, std::string>> cases{
      {{"name = \"bad\"", "name = 5"}, "spec.toml:1:8: name: expected a string (it names results/<name>.db), found an integer"},
      {{"runs = 1", "runs = \"1\""}, "spec.toml:2:8: runs: expected an integer in [1, 100000], found a string"},
      {{"runs = 1", "runs = 1\nmaster_seed = 1.5"}, "spec.toml:3:15: master_seed: expected an integer"},
      {{"runs = 1", "runs = 1\ndescription = 3"}, "spec.toml:3:15: description: expected a string, found an integer"},
      {{"runs = 1", "runs = 1\ntable = true"}, "spec.toml:3:9: table: expected a string"},
      {{"robots = 3", "robots = true"}, "spec.toml:4:10: world.robots: expected a number, found a boolean"},
      {{"robots = 3", "robots = [3, \"four\"]"}, "spec.toml:4:14: world.robots: expected a number, found a string"},
      {{"name = \"random\"", "name = 7"}, "spec.toml:8:8: algorithms[0].name: expected a string"},
      {{"[world]\nrobots = 3\nobstacles = 2\nhorizon = 20", "world = 3"},
       "spec.toml:3:9: world: expected a table [world], found an integer"},
  };
  for (const auto& [edit, what] : cases) {
    const Result r = refused_run(spec_with(edit.first, edit.second), what);
    EXPECT_EQ(r.err.find("missing"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
  }
}

// Case 17: the registry's message names the CLI flag; in a spec the key is named.
TEST_F(CliReliabilitySpecs, AnUnknownAlgorithmNamesTheSpecKeyNeverAFlag) {
  const Result r = refused_run(spec_with("name = \"pso\"", "name = \"psoo\""),
                               "spec.toml:10:8: algorithms[1].name: unknown algorithm 'psoo'; did you mean 'pso'?");
  EXPECT_EQ(r.err.find("--"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

// Case 18: the suggestion is searched among every key of the format, not only the
// typo's table, and a shortened key finds its whole name.
TEST_F(CliReliabilitySpecs, DidYouMeanSearchesTheWholeSchema) {
  Result r = refused_run(spec_with("[[algorithms]]", "[planner]\nbudget = 80\n[[algorithms]]"),
                         "spec.toml:8:1: planner.budget: unknown key; did you mean 'budget_per_robot'?");
  EXPECT_EQ(lines(r.err), 1) << r.err;
  r = refused_run(spec_with("horizon = 20", "horizon = 20\nmode = \"decentralized\""),
                  "world.mode: unknown key; did you mean 'planner.mode'?");
  r = refused_run(spec_with("runs = 1", "runs = 1\nrobots = 3"), "robots: unknown key; did you mean 'world.robots'?");
}

// Case 19: every unknown key of one file in one error, a line each with its line.
TEST_F(CliReliabilitySpecs, EveryUnknownKeyOfASpecIsReportedAtOnce) {
  std::string text = good_spec;
  text.replace(text.find("runs = 1"), 8, "runz = 1");
  text.replace(text.find("robots = 3"), 10, "robtos = 3");
  text.replace(text.find("horizon = 20"), 12, "horizon = 20\nspeed = { from = 1, to = 2, stpe = 1 }");
  text += "parms = { particles = 8 }\n";
  std::ofstream(path("spec.toml")) << text;
  const Result r = refused_run(path("spec.toml").string(), "4 unknown keys");
  EXPECT_EQ(lines(r.err), 5) << r.err;
  for (const char* line :
       {"spec.toml:2:1: runz: unknown key; did you mean 'runs'?", "spec.toml:4:1: world.robtos: unknown key; did you mean 'robots'?",
        "spec.toml:7:29: world.speed.stpe: unknown key; did you mean 'step'?",
        "spec.toml:12:1: algorithms[1].parms: unknown key; did you mean 'params'?"}) {
    EXPECT_NE(r.err.find(line), std::string::npos) << line << "\n" << r.err;
  }
}

TEST_F(CliReliabilitySpecs, EveryUnknownKeyOfAScenarioIsReportedAtOnce) {
  ASSERT_EQ(run("simulate --save-scenario " + path("s.toml").string()).code, 0);
  std::string text = slurp(path("s.toml"));
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"horizon = ", "horizn = "},
                                 {"goal_velocity = ", "goal_velocty = "}, {"side = ", "sides = "}}) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  std::ofstream(path("s.toml")) << text;
  const Result r = run("simulate --scenario " + path("s.toml").string());
  EXPECT_TRUE(r.code == 1 || r.code == 2) << r.code << " " << r.err;
  EXPECT_NE(r.err.find("scenario " + path("s.toml").string() + ": 3 unknown keys"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 4) << r.err;
  for (const char* what : {"world.horizn: unknown key; did you mean 'horizon'?",
                                  "robots[0].goal_velocty: unknown key; did you mean 'goal_velocity'?",
                                  "boxes[0].sides: unknown key; did you mean 'side'?"}) {
    EXPECT_NE(r.err.find(what), std::string::npos) << what << "\n" << r.err;
  }
}

}  // namespace
