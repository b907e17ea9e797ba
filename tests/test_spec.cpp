#include "experiments/spec.hpp"

#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "core/random.hpp"
#include "scenarios/toml_text.hpp"

namespace swarmbench {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_spec(text, "t.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* minimal = R"(name = "m"
runs = 2
[world]
robots = 3
obstacles = 2
[[algorithms]]
name = "random"
)";

TEST(Spec, ShippedSpecsParseWithTheirSizes) {
  const std::vector<std::pair<std::string, std::size_t>> sizes{
      {"table1", 375}, {"fig6", 240}, {"fig7", 300}, {"fig8", 1500}, {"fig9", 1500}, {"fig10", 300},
      {"fig11", 300}, {"hbmo-sweep", 1440}, {"aco-sweep", 1440}, {"pso-sweep", 1440}, {"velocity-sweep", 90},
      {"ablation", 1000}, {"fairness", 2250}, {"scaling", 60}, {"baselines", 750}, {"orca-sweep", 1440},
      {"pagmo-sweep", 6690}, {"roster", 2500}, {"stress", 64}, {"table1-powered", 2250}, {"anytime", 750}};
  EXPECT_EQ(shipped_spec_names().size(), sizes.size());
  for (const auto& [name, tasks] : sizes) {
    const ExperimentSpec s = shipped_spec(name);
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.task_count(), tasks) << name;
  }
  const ExperimentSpec t = shipped_spec("table1");
  ASSERT_EQ(t.condition_count(), 25U);
  EXPECT_EQ(t.condition(6).problem, 7);
  EXPECT_EQ(t.condition(6).scenario.robots, 10);
  EXPECT_EQ(t.condition(6).scenario.obstacles, 20);
  EXPECT_EQ(t.variant(0).algorithm, "hbmo-tabu");
}

// The anytime spec is "every searcher": a searcher added to the registry belongs in it.
TEST(Spec, TheAnytimeSpecRecordsEveryShippedSearcher) {
  const ExperimentSpec s = shipped_spec("anytime");
  std::vector<std::string> in_spec;
  for (std::size_t v = 0; v < s.variant_count(); ++v) in_spec.push_back(s.variant_algorithm(v));
  std::vector<std::string> searchers;
  for (const AlgorithmInfo& a : algorithms()) {
    if (a.kind == AlgorithmKind::searcher && a.plugin.empty()) searchers.push_back(a.name);
  }
  std::sort(in_spec.begin(), in_spec.end());
  std::sort(searchers.begin(), searchers.end());
  EXPECT_EQ(in_spec, searchers);
  EXPECT_GT(s.convergence_every, 0);
}

TEST(Spec, ListsExpandToTheirProductAndZipsInStep) {
  const ExperimentSpec s = parse_spec(R"(name = "p"
runs = 1
[world]
robots = [2, 3]
obstacles = [1, 2, 3]
speed = { from = 4, to = 8, step = 2 }
zip = [["obstacles", "speed"]]
[[algorithms]]
name = "hbmo"
params = { alpha = [0.5, 0.9], gamma = [0.6, 0.8] }
)", "p.toml");
  ASSERT_EQ(s.condition_count(), 2U * 3U);  // robots x (obstacles, speed) zipped
  EXPECT_EQ(s.condition(0).scenario.obstacles, 1);
  EXPECT_EQ(s.condition(0).scenario.world.robot_speed, 4.0);
  EXPECT_EQ(s.condition(2).scenario.obstacles, 3);
  EXPECT_EQ(s.condition(2).scenario.world.robot_speed, 8.0);
  EXPECT_EQ(s.condition(3).scenario.robots, 3);
  ASSERT_EQ(s.variant_count(), 4U);
  EXPECT_EQ(s.variant(1).params.at("alpha"), 0.5);
  EXPECT_EQ(s.variant(1).params.at("gamma"), 0.8);
  EXPECT_EQ(s.variant(1).label, "hbmo alpha=0.5 gamma=0.8");
  EXPECT_EQ(s.condition(1).label, "robots=2 obstacles=2 speed=6");
}

TEST(Spec, TasksArePairedAndDense) {
  const ExperimentSpec s = shipped_spec("table1");
  std::set<std::tuple<int, int, int>> seen;
  for (std::size_t id = 0; id < s.task_count(); ++id) {
    const Task t = s.task(id);
    EXPECT_TRUE(seen.emplace(t.condition, t.variant, t.run).second);
  }
  EXPECT_EQ(seen.size(), 375U);
  // The variants of one (condition, run) are adjacent: ids 0, 1, 2 are problem 1, run 1.
  for (std::size_t id = 0; id < 3; ++id) {
    EXPECT_EQ(s.task(id).condition, 0);
    EXPECT_EQ(s.task(id).run, 1);
  }
  EXPECT_EQ(s.task(3).run, 2);
}

TEST(Spec, HashIgnoresFormattingButNotContent) {
  const ExperimentSpec a = parse_spec(minimal, "a");
  const ExperimentSpec b = parse_spec(std::string("# a comment\n") + minimal + "\n\n", "b");
  EXPECT_EQ(a.hash, b.hash);
  std::string other = minimal;
  other.replace(other.find("runs = 2"), 8, "runs = 3");
  EXPECT_NE(parse_spec(other, "c").hash, a.hash);
  std::string param = minimal;
  param += "[[algorithms]]\nname = \"pso\"\nparams = { chi = 0.7298 }\n";  // a default, spelled out
  std::string implied = minimal;
  implied += "[[algorithms]]\nname = \"pso\"\n";
  EXPECT_EQ(parse_spec(param, "d").hash, parse_spec(implied, "e").hash);
  EXPECT_EQ(a.hash.size(), 16U);
}

// `numerics` reaches the hash only when not 1, so every experiment stored before the
// setting existed keeps its hash (read back at numerics 1, at_numerics); a spec that
// names none runs at the default, 2.
TEST(Spec, NumericsChangeTheHashOnlyWhenNotOne) {
  const ExperimentSpec plain = parse_spec(minimal, "a");
  const ExperimentSpec one = parse_spec("numerics = 1\n" + std::string(minimal), "b");
  const ExperimentSpec two = parse_spec("numerics = 2\n" + std::string(minimal), "c");
  EXPECT_EQ(plain.numerics, Numerics::v2);
  EXPECT_FALSE(plain.numerics_given);
  EXPECT_TRUE(one.numerics_given);
  EXPECT_EQ(plain.hash, two.hash);
  EXPECT_EQ(one.numerics, Numerics::v1);
  EXPECT_NE(one.hash, two.hash);
  EXPECT_NE(two.canonical.find("\nnumerics 2\n"), std::string::npos) << two.canonical;
  EXPECT_EQ(one.canonical.find("numerics"), std::string::npos) << one.canonical;
  EXPECT_EQ(at_numerics(plain, Numerics::v1).hash, one.hash);
}

// [record] convergence_every reaches the hash only when on: an experiment that records
// no traces keeps the hash it had before the setting existed.
TEST(Spec, RecordingConvergenceChangesTheHashOnlyWhenOn) {
  const ExperimentSpec plain = parse_spec(minimal, "a");
  const ExperimentSpec off = parse_spec(std::string(minimal) + "[record]\nconvergence_every = 0\n", "b");
  const ExperimentSpec on = parse_spec(std::string(minimal) + "[record]\nconvergence_every = 10\n", "c");
  EXPECT_EQ(plain.convergence_every, 0);
  EXPECT_EQ(off.hash, plain.hash);
  EXPECT_EQ(on.convergence_every, 10);
  EXPECT_NE(on.hash, plain.hash);
  EXPECT_NE(on.canonical.find("\nrecord convergence_every=10\n"), std::string::npos) << on.canonical;
}

TEST(Spec, ErrorsNameTheLineColumnAndField) {
  struct Case {
    std::string text;
    std::string expected;
  };
  const std::vector<Case> cases{
      {"name = \"x\"\nruns = = 2\n", "spec t.toml:2:"},
      {std::string(minimal) + "[planner]\nbudget_per_robot = 0\n", "t.toml:9:20: planner.budget_per_robot: 0 is out of range; allowed [1, 1000000]"},
      {std::string(minimal).replace(std::string(minimal).find("robots = 3"), 10, "robots = -3"), "t.toml:4:10"},
      {std::string(minimal).replace(std::string(minimal).find("robots = 3"), 10, "robots = []"), "empty list"},
      {std::string(minimal).replace(std::string(minimal).find("robots = 3"), 10, "robtos = 3"),
       "world.robtos: unknown key; did you mean 'robots'?"},
      {std::string(minimal).replace(std::string(minimal).find("\"random\""), 8, "\"randon\""), "did you mean 'random'"},
      {std::string(minimal) + "params = { alpah = 1 }\n", "t.toml:8:20: algorithms[0]: random: unknown parameter 'alpah'; did you mean"},
      {std::string(minimal).replace(std::string(minimal).find("robots = 3"), 10, "robots = 2.5"), "not an integer"},
      {std::string(minimal).replace(std::string(minimal).find("obstacles = 2"), 13, "speed = nan"),
       "world.speed: 'nan' is not a finite number"},
      {std::string(minimal) + "[planner]\nmode = \"sideways\"\n", "allowed centralized, decentralized"},
      {"runs = 2\n[world]\nrobots = 3\n[[algorithms]]\nname = \"random\"\n", "name: missing"},
      {"name = 5\n[world]\nrobots = 3\n[[algorithms]]\nname = \"random\"\n",
       "t.toml:1:8: name: expected a string (it names results/<name>.db), found an integer"},
      {std::string(minimal).replace(std::string(minimal).find("\"random\""), 8, "\"psoo\""),
       "t.toml:7:8: algorithms[0].name: unknown algorithm 'psoo'; did you mean 'pso'?"},
      {"name = \"x\"\n[world]\nrobots = 3\n", "algorithms: missing"},
      {"name = \"x\"\n[[algorithms]]\nname = \"random\"\n", "missing table [world]"},
      {std::string(minimal).replace(std::string(minimal).find("obstacles = 2"), 13,
                                    "obstacles = [1, 2]\nspeed = [4, 8, 12]\nzip = [[\"obstacles\", \"speed\"]]"),
       "as long as each other"},
      {std::string(minimal).replace(std::string(minimal).find("runs = 2"), 8, "runs = 0"), "runs: out of range"},
      {std::string(minimal) + "params = { spermatheca = 5 }\n", "random: unknown parameter 'spermatheca'"},
      {std::string(minimal) + "[record]\nconvergence_every = -1\n",
       "t.toml:9:21: record.convergence_every: out of range; allowed [0, 100000], integer (0: off)"},
      {std::string(minimal) + "[record]\nconvergence_every = \"10\"\n", "record.convergence_every: expected an integer"},
      {std::string(minimal) + "[record]\nconvergence = 10\n",
       "record.convergence: unknown key; did you mean 'convergence_every'?"},
      {"numerics = 3\n" + std::string(minimal), "t.toml:1:12: numerics: out of range; allowed [1, 2], integer"},
      {"numerics = \"2\"\n" + std::string(minimal), "numerics: expected an integer in [1, 2]"},
      {"numeric = 2\n" + std::string(minimal), "numeric: unknown key; did you mean 'numerics'?"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(c.text);
    EXPECT_NE(e.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in '" << e << "'";
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(Spec, NonAsciiIsOnlyAllowedInComments) {
  EXPECT_NO_THROW(parse_spec(std::string("# caf\xc3\xa9 \xc2\xa7 fine here\n") + minimal + "# and here \xc2\xa7\n", "c"));
  EXPECT_NE(error_of(std::string(minimal) + "x\xc2\xa7 = 1\n").find("t.toml:8:2: non-ASCII character outside a comment"),
            std::string::npos);
  EXPECT_NE(error_of(std::string("name = \"caf\xc3\xa9\"\n") + minimal).find("t.toml:1:12: non-ASCII"),
            std::string::npos);
}

TEST(Spec, SpermathecaTooLargeForTheBudgetIsRefusedAtItsLine) {
  const std::string text = std::string(minimal).replace(std::string(minimal).find("\"random\""), 8, "\"hbmo-tabu\"") +
                           "params = { spermatheca = 70 }\n";
  const std::string e = error_of(text);
  EXPECT_NE(e.find("t.toml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("hbmo-tabu.spermatheca: 70"), std::string::npos) << e;
}

Error spec_error(const std::string& text) {
  try {
    parse_spec(text, "t.toml");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no Error for " << text;
  return Error("none");
}

// A spec's error keeps the parts of the error it points at a line: the spec's field, the
// value as written (not as validation's saturated int saw it) and the range.
TEST(Spec, ErrorsKeepTheirPartsAtTheirLine) {
  const Error robots =
      spec_error(std::string(minimal).replace(std::string(minimal).find("robots = 3"), 10, "robots = 10000000000"));
  EXPECT_STREQ(robots.what(), "spec t.toml:4:10: world.robots: 10000000000 is out of range; allowed [1, 1000]");
  EXPECT_EQ(robots.field(), "world.robots");
  EXPECT_EQ(robots.value(), "10000000000");
  EXPECT_EQ(robots.allowed(), "[1, 1000]");
  const Error budget = spec_error(std::string(minimal) + "[planner]\nbudget_per_robot = 0\n");
  EXPECT_EQ(budget.field(), "planner.budget_per_robot");
  EXPECT_EQ(budget.value(), "0");
  EXPECT_EQ(budget.allowed(), "[1, 1000000]");
  const Error alpha = spec_error(std::string(minimal).replace(std::string(minimal).find("\"random\""), 8, "\"hbmo-tabu\"") +
                                 "params = { alpha = [0.5, 1.5] }\n");
  EXPECT_STREQ(alpha.what(), "spec t.toml:8:20: algorithms[0]: hbmo-tabu.alpha: 1.5 is out of range; allowed (0, 1)");
  EXPECT_EQ(alpha.field(), "hbmo-tabu.alpha");
  EXPECT_EQ(alpha.value(), "1.5");
  EXPECT_EQ(alpha.allowed(), "(0, 1)");
}

// The spec finds the line of a parameter from its error's parts, never from its words:
// an error worded and placed as none of ours are (a plugin's may be: its message does
// not even start with the field) is pointed at the parameter all the same, and an error
// that names the parameter only in words points at its table.
// The algorithm is registered in a child process (a death test), which no other test
// sees.
TEST(SpecDeathTest, ErrorsPointAtTheirLineByTheirPartsWhateverTheirWords) {
  const auto check = [] {
    AlgorithmInfo info;
    info.name = "worded-otherwise";
    info.description = "refuses p or q above 1, in words of its own";
    info.params = {{"p", ParamKind::real, 0.0, Range::closed(0, 10), {}, "p"},
                   {"q", ParamKind::real, 0.0, Range::closed(0, 10), {}, "q"}};
    info.make_searcher = [](const Params& p) -> OptimizerPtr {
      if (p["p"] > 1) {
        throw Error(BadValue{"worded-otherwise.p", fmt::format("{}", p["p"]), "[0, 1]", "no: {value} exceeds {allowed}"})
            .at("in its own words");
      }
      if (p["q"] > 1) throw Error(fmt::format("worded-otherwise.q: {} is out of range; allowed [0, 1]", p["q"]));
      return make_optimizer("random");
    };
    register_algorithm(std::move(info));
    const std::string head = std::string(minimal).replace(std::string(minimal).find("\"random\""), 8, "\"worded-otherwise\"");
    const Error by_parts = spec_error(head + "params = { q = 0.5, p = [0.5, 3] }\n");
    const Error by_words = spec_error(head + "params = { p = 0.5, q = [0.5, 3] }\n");
    const bool ok = std::string(by_parts.what()) ==
                        "spec t.toml:8:25: algorithms[0]: in its own words: worded-otherwise.p: no: 3 exceeds [0, 1]" &&
                    by_parts.field() == "worded-otherwise.p" && by_parts.value() == "3" &&
                    std::string(by_words.what()).rfind("spec t.toml:6:", 0) == 0 &&
                    std::string(by_words.what()).find(": algorithms[0]: worded-otherwise.q: 3 is out of range") != std::string::npos;
    std::fprintf(stderr, "%s\n%s\n", by_parts.what(), by_words.what());
    std::exit(ok ? 0 : 1);
  };
  EXPECT_EXIT(check(), testing::ExitedWithCode(0), "");
}

// The inputs that once overflowed (UBSan) or exhausted memory: each is refused with one
// line naming its field. The fuzzer starts from the same files (scripts/fuzz).
TEST(Spec, RegressionCorpusIsRefusedCleanly) {
  const std::map<std::string, std::string> expected{
      {"float-range-overflow", "world.speed: range needs"},
      {"int-below-int", "world.horizon: -1e+300 is out of range; allowed [1, 1000000]"},
      {"int-beyond-int", "world.robots: 10000000000 is out of range; allowed [1, 1000]"},
      {"name-escapes", "name: '../escaped' is not allowed"},
      {"paper-problem-beyond-int", "world.paper_problem: 1e+19 is out of range; allowed [1, 25]"},
      {"param-range-beyond-long", "algorithms[0].params.tabu_redraws: range \"a..b\" needs"},
      {"planner-int-beyond-int", "planner.budget_per_robot: 3000000000 is out of range; allowed [1, 1000000]"},
      {"product-beyond-limit", "at most 10000000"},
      {"range-beyond-long", "world.robots: range \"a..b\" needs a <= b"},
      {"range-wraps", "world.robots: range \"a..b\" needs a <= b"},
      {"toml-key-first-character", ":4:2: Error while parsing key"},
      {"variants-beyond-limit", "at most 10000000"},
  };
  std::size_t seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SWARMBENCH_SOURCE_DIR "/fuzz/regressions")) {
    const std::string name = entry.path().stem().string();
    ASSERT_EQ(expected.count(name), 1U) << "add the expected message of " << entry.path();
    const std::string e = error_of(read_text_file(entry.path().string(), "spec"));
    EXPECT_NE(e.find(expected.at(name)), std::string::npos) << name << ": " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    ++seen;
  }
  EXPECT_EQ(seen, expected.size());
}

// A sweep is never expanded: 10^5 conditions x 10 variants (10^6 tasks) cost memory for
// their axes only, and every condition and task is a pure function of (spec, id).
TEST(Spec, LargeSweepsDecodeOnDemand) {
  const std::string text = R"(name = "large"
runs = 1
[world]
robots = "1..100"
obstacles = "0..999"
[[algorithms]]
name = "random"
params = { tabu_redraws = "1..10" }
)";
  const std::size_t heap_before = mallinfo2().uordblks;
  const ExperimentSpec s = parse_spec(text, "large.toml");
  const std::size_t heap_after = mallinfo2().uordblks;
  EXPECT_LT(heap_after - std::min(heap_after, heap_before), std::size_t{4} << 20);  // an expanded spec: >100 MB
  ASSERT_EQ(s.condition_count(), 100000U);
  ASSERT_EQ(s.variant_count(), 10U);
  ASSERT_EQ(s.task_count(), 1000000U);
  const Condition last = s.condition(99999);
  EXPECT_EQ(last.scenario.robots, 100);
  EXPECT_EQ(last.scenario.obstacles, 999);
  EXPECT_EQ(s.condition(1234).scenario.robots, 2);  // the first axis varies slowest
  EXPECT_EQ(s.condition(1234).scenario.obstacles, 234);
  EXPECT_EQ(s.variant(7).params.at("tabu_redraws"), 8.0);
  const Task t = s.task(987654);
  EXPECT_EQ(t.condition, 98765U);
  EXPECT_EQ(t.variant, 4U);
  // Another parse, asked in another order, gives the identical tasks.
  const ExperimentSpec again = parse_spec(text, "again.toml");
  EXPECT_EQ(again.hash, s.hash);
  for (const std::size_t id : {std::size_t{999999}, std::size_t{0}, std::size_t{500001}}) {
    EXPECT_EQ(again.condition(again.task(id).condition).canonical, s.condition(s.task(id).condition).canonical);
    EXPECT_EQ(again.variant(again.task(id).variant).label, s.variant(s.task(id).variant).label);
  }
  EXPECT_THROW((void)s.task(1000000), std::out_of_range);
}

// Constant density: the width follows the robot count, so a scaling study to n = 400 can
// be placed; it cannot be combined with an explicit width.
TEST(Spec, DensitySetsTheWidthFromTheRobotCount) {
  const ExperimentSpec s = parse_spec(R"(name = "d"
[world]
robots = [25, 100, 400]
density = 25
[[algorithms]]
name = "random"
)", "d.toml");
  EXPECT_EQ(s.condition(0).scenario.world.width, 500.0);
  EXPECT_EQ(s.condition(1).scenario.world.width, 1000.0);
  EXPECT_EQ(s.condition(2).scenario.world.width, 2000.0);
  EXPECT_EQ(shipped_spec("scaling").condition(4).scenario.world.width, 2000.0);
  const std::string both = std::string(minimal).replace(std::string(minimal).find("obstacles = 2"), 13,
                                                        "obstacles = 2\ndensity = 25\nwidth = 800");
  EXPECT_NE(error_of(both).find("world.density: cannot be combined with world.width"), std::string::npos)
      << error_of(both);
  const std::string negative = std::string(minimal).replace(std::string(minimal).find("obstacles = 2"), 13,
                                                            "obstacles = 2\ndensity = -1");
  EXPECT_NE(error_of(negative).find("world.density: -1 is out of range; allowed (0, 1000000]"), std::string::npos)
      << error_of(negative);
}

// 0 is not "unset": a density is positive, and an unset one keeps the world's width.
TEST(Spec, DensityZeroIsRefusedAndUnsetKeepsTheWidth) {
  for (const std::string value : {"0", "-0.0", "inf", "nan"}) {
    const std::string text = std::string(minimal).replace(std::string(minimal).find("obstacles = 2"), 13,
                                                          "obstacles = 2\ndensity = " + value);
    EXPECT_NE(error_of(text).find("t.toml:6:11: world.density: "), std::string::npos) << value << ": " << error_of(text);
    EXPECT_NE(error_of(text).find("is out of range; allowed (0, 1000000]"), std::string::npos) << error_of(text);
  }
  const ExperimentSpec unset = parse_spec(minimal, "m.toml");
  EXPECT_FALSE(unset.condition(0).density.has_value());
  EXPECT_EQ(unset.condition(0).scenario.world.width, Condition{}.scenario.world.width);
  EXPECT_NE(unset.condition(0).canonical.find(" density=0 "), std::string::npos);  // as before: hashes kept
}

// Every unknown key at once, each suggestion searched over the whole format's keys.
TEST(Spec, UnknownKeysAreReportedTogetherWithSuggestionsFromTheWholeFormat) {
  const std::string text = std::string(minimal) + "[planner]\nbudget = 80\nrobots = 2\n";
  const std::string e = error_of("nmae = \"x\"\n" + text);
  EXPECT_EQ(e.rfind("spec t.toml: 3 unknown keys\n", 0), 0U) << e;
  EXPECT_NE(e.find("\n  spec t.toml:1:1: nmae: unknown key; did you mean 'name'?"), std::string::npos) << e;
  EXPECT_NE(e.find("\n  spec t.toml:10:1: planner.budget: unknown key; did you mean 'budget_per_robot'?"),
            std::string::npos) << e;
  EXPECT_NE(e.find("\n  spec t.toml:11:1: planner.robots: unknown key; did you mean 'world.robots'?"),
            std::string::npos) << e;
}

TEST(Spec, UnknownShippedSpecSuggestsTheClosest) {
  try {
    shipped_spec("tabel1");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'table1'"), std::string::npos) << e.what();
  }
}

// Every shipped experiment keeps its hashes, so its databases stay valid: at numerics 1
// (how a database stored before numerics 2 is read back) and at 2, the default. A change
// of a default, a range or a parameter's name that reaches the canonical form shows here
// (update a pin only on purpose, and say so in the protocol's changes).
TEST(Spec, ShippedSpecsKeepTheirHashes) {
  const std::map<std::string, std::pair<std::string, std::string>> pinned{
      {"ablation", {"e4f0307162555537", "809ddad08327a059"}},
      {"anytime", {"8d7769c83c1c02c9", "103b727cfe60e637"}},
      {"aco-sweep", {"76c8729da653f4a7", "5562f60b060d09a9"}},
      {"baselines", {"861aa1e6a62bb0de", "b03e69388586892e"}},
      {"fairness", {"4da072d964ba8a62", "1d467e07355ca71a"}},
      {"fig10", {"43fba735072d1993", "2c4704d81db2f0fd"}},
      {"fig11", {"1250047ab38ed433", "189fb58d716c4f5d"}},
      {"fig6", {"5146f13968cf79b0", "ff9300f1773b9abc"}},
      {"fig7", {"bc66ac69487c6c46", "0b5f90c2cee12126"}},
      {"fig8", {"df8ff15296b62ed3", "74beabc44fc163bd"}},
      {"fig9", {"df8ff15296b62ed3", "74beabc44fc163bd"}},
      {"hbmo-sweep", {"f797604f04e2abd9", "d8c698c2bb92db67"}},
      {"orca-sweep", {"c7301e1b4749660c", "6c02639138cd9900"}},
      {"pagmo-sweep", {"17f25c584ab27cfb", "021426b88a32f7f5"}},
      {"pso-sweep", {"0e0a6e5b0ff6b986", "029cddf11cb013e6"}},
      {"roster", {"55b36c42734b8572", "0d485e7bd37fc94a"}},
      {"scaling", {"473e3e697190f743", "2e7f2cb03b1745cd"}},
      {"stress", {"b2b8be996798c65a", "c5752b27c296f9e2"}},
      {"table1", {"b2cc67ee2ecbab6d", "66929de03aabf793"}},
      {"table1-powered", {"058c63921f93ff28", "187aa4fcfb1dbf84"}},
      {"velocity-sweep", {"bf3ce1489ef41c40", "bb4d9944e3e0e2ec"}},
  };
  EXPECT_EQ(shipped_spec_names().size(), pinned.size());
  for (const auto& [name, hashes] : pinned) {
    EXPECT_EQ(at_numerics(shipped_spec(name), Numerics::v1).hash, hashes.first) << name;
    EXPECT_EQ(shipped_spec(name).hash, hashes.second) << name;
  }
}

}  // namespace
}  // namespace swarmbench
