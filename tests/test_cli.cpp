// The swarmbench executable as a user meets it: exit codes, one-line errors naming the
// field, no partial output, and byte-identical files for identical runs.
#include <fstream>
#include <string>

#include "cli_fixture.hpp"

namespace {

TEST_F(Cli, HelpExplainsEveryFlag) {
  const Result top = run("--help");
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.out.find("simulate"), std::string::npos);
  const Result sim = run("simulate --help");
  EXPECT_EQ(sim.code, 0);
  for (const char* flag : {"--problem", "--run", "--algorithm", "--seed", "--mode", "--trajectory",
                           "--svg", "--scenario", "--save-scenario", "--robots", "--obstacles",
                           "--speed", "--horizon", "--budget-per-robot", "--screen-cost"}) {
    EXPECT_NE(sim.out.find(flag), std::string::npos) << flag;
  }
}

TEST_F(Cli, SimulatePrintsItsMetrics) {
  const Result r = run("simulate --problem 7 --run 2 --algorithm greedy");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* what : {"problem 7, run 2, algorithm greedy", "n = 10 robots, m = 20 boxes",
                           "TPD", "AUTD", "collisions", "evaluations"}) {
    EXPECT_NE(r.out.find(what), std::string::npos) << what << "\n" << r.out;
  }
}

TEST_F(Cli, SimulatePrintsWhatThePlanningCost) {
  const Result r = run("simulate --problem 7 --run 2 --algorithm hbmo-tabu --screen-cost 0.5");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* what : {"screen calls", "each charged 0.5 of an evaluation", "thread CPU", "wall clock"}) {
    EXPECT_NE(r.out.find(what), std::string::npos) << what << "\n" << r.out;
  }
  const Result free = run("simulate --problem 7 --run 2 --algorithm aco");
  ASSERT_EQ(free.code, 0) << free.err;
  EXPECT_NE(free.out.find("screen calls 0 "), std::string::npos) << free.out;
}

TEST_F(Cli, SameSeedSameTrajectoryBytes) {
  const std::string common = "simulate --problem 4 --run 3 --algorithm random --seed 17 --trajectory ";
  ASSERT_EQ(run(common + path("a.csv").string()).code, 0);
  ASSERT_EQ(run(common + path("b.csv").string()).code, 0);
  const std::string a = slurp(path("a.csv"));
  EXPECT_GT(a.size(), 1000U);
  EXPECT_EQ(a, slurp(path("b.csv")));
  ASSERT_EQ(run("simulate --problem 4 --run 3 --algorithm random --seed 18 --trajectory " +
                path("c.csv").string()).code, 0);
  EXPECT_NE(a, slurp(path("c.csv")));
}

TEST_F(Cli, SavedScenarioReplaysTheIdenticalEpisode) {
  ASSERT_EQ(run("simulate --problem 9 --run 1 --algorithm random --save-scenario " +
                path("w.toml").string() + " --trajectory " + path("a.csv").string()).code, 0);
  // Same optimizer seed: --problem/--run/--seed still derive it when --scenario is given.
  const Result replay = run("simulate --problem 9 --run 1 --algorithm random --scenario " +
                            path("w.toml").string() + " --trajectory " + path("b.csv").string());
  ASSERT_EQ(replay.code, 0) << replay.err;
  EXPECT_EQ(slurp(path("a.csv")), slurp(path("b.csv")));
}

TEST_F(Cli, WritesAReadableSvg) {
  ASSERT_EQ(run("simulate --problem 1 --svg " + path("e.svg").string()).code, 0);
  const std::string svg = slurp(path("e.svg"));
  EXPECT_EQ(svg.rfind("<svg ", 0), 0U);
  EXPECT_NE(svg.find("problem 1, run 1, greedy"), std::string::npos);
}

TEST_F(Cli, BadNumbersAreRefused) {
  expect_refused("simulate --screen-cost 1.5", "--screen-cost");
  expect_refused("simulate --screen-cost -0.1", "--screen-cost");
  expect_refused("simulate --speed -1", "world.robot_speed");
  expect_refused("simulate --speed nan", "world.robot_speed");
  expect_refused("simulate --speed inf", "world.robot_speed");
  expect_refused("simulate --robots -3", "scenario.robots");
  expect_refused("simulate --robots 0", "scenario.robots");
  expect_refused("simulate --obstacles -1", "scenario.obstacles");
  expect_refused("simulate --horizon 0", "world.horizon");
  expect_refused("simulate --problem 26", "--problem");
  expect_refused("simulate --run 0", "--run");
  expect_refused("simulate --budget-per-robot 0", "problem.budget_per_robot");
  expect_refused("simulate --robots abc", "--robots");
  expect_refused("simulate --mode sideways", "--mode");
}

TEST_F(Cli, ImpossiblePlacementIsRefused) {
  expect_refused("simulate --robots 1000 --trajectory " + path("t.csv").string(), "scenario.placement");
}

TEST_F(Cli, UnknownAlgorithmSuggestsTheClosest) {
  expect_refused("simulate --algorithm gredy", "did you mean 'greedy'");
}

TEST_F(Cli, BadScenarioFilesAreRefused) {
  { std::ofstream(path("bad.toml")) << "format = \"swarmbench-scenario\"\nversion = = 1\n"; }
  {
    std::ofstream(path("cut.toml")) << "format = \"swarmbench-scenario\"\nversion = 1\n[world]\n"
                                       "robots = 2\nobstacles = 0\nwidth = 500.0\nrobot_radius = 5.0\n"
                                       "robot_speed = 16.0\nhorizon = 150\nsensing_range = 80.0\n"
                                       "[[robots]]\nstart = [100.0, 100.0]\ngoal = [400.0, 400.0]\n"
                                       "goal_velocity = [0.0, 0.0]\n";
  }
  const std::string bad = path("bad.toml").string();
  const std::string cut = path("cut.toml").string();

  expect_refused_keeping("simulate --scenario " + bad + " --trajectory " + path("t.csv").string(), "bad.toml:2:");
  expect_refused_keeping("simulate --scenario " + cut + " --trajectory " + path("t.csv").string(), "truncated");
  expect_refused_keeping("simulate --scenario " + path("none.toml").string(), "--scenario: cannot read");
  expect_refused_keeping("simulate --scenario " + cut + " --robots 3", "--robots: cannot be combined");
  EXPECT_FALSE(fs::exists(path("t.csv")));
}

TEST_F(Cli, UnwritableOutputLeavesNoPartialFile) {
  expect_refused("simulate --svg " + path("ok.svg").string() + " --trajectory /nonexistent-dir/t.csv",
                 "--trajectory: cannot write /nonexistent-dir/t.csv");
  expect_refused("simulate --trajectory " + dir_.string(), "--trajectory");
  expect_refused("simulate --svg " + path("same").string() + " --trajectory " + path("same").string(),
                 "already another output");
}

TEST_F(Cli, ListsAlgorithmsWithTheirParameters) {
  const Result a = run("algorithms");
  EXPECT_EQ(a.code, 0);
  for (const char* name : {"hbmo-tabu  (searcher)", "hbmo  (searcher)", "aco  (searcher)", "pso  (searcher)",
                           "greedy  (local policy)", "orca  (local policy)", "random  (searcher)",
                           "oracle  (ideal pursuer)"}) {
    EXPECT_NE(a.out.find(std::string(name) + "\n"), std::string::npos) << name;
  }
  for (const char* line : {"alpha             0.9       (0, 1)", "spermatheca       10        [1, 10000], integer",
                           "xi                0.85", "chi               0.7298"}) {
    EXPECT_NE(a.out.find(line), std::string::npos) << line << "\n" << a.out;
  }
}

TEST_F(Cli, BadAlgorithmParametersAreRefused) {
  expect_refused("simulate --algorithm hbmo-tabu --param alpha=1.5", "hbmo-tabu.alpha: 1.5 is out of range; allowed (0, 1)");
  expect_refused("simulate --algorithm hbmo-tabu --param alpah=0.5", "did you mean 'alpha'");
  expect_refused("simulate --algorithm pso --param chi=nan", "pso.chi");
  expect_refused("simulate --algorithm hbmo-tabu --param spermatheca=100", "hbmo-tabu.spermatheca: 100");
  expect_refused("simulate --algorithm aco --param archive=81", "aco.archive: 81");
  expect_refused("simulate --algorithm aco --param archive", "--param: 'archive' is not of the form name=value");
  expect_refused("simulate --algorithm aco --param q=1 --param q=2", "--param: q is given twice");
}

TEST_F(Cli, HbmoTabuRunsTheLargestPaperProblem) {
  const Result r = run("simulate --algorithm hbmo-tabu --problem 25 --param alpha=0.8");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("n = 25 robots, m = 50 boxes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("parameters   alpha=0.8"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("AUTD"), std::string::npos);
}

TEST_F(Cli, ListsProblems) {
  const Result p = run("problems");
  EXPECT_EQ(p.code, 0);
  EXPECT_NE(p.out.find("     25      25         50"), std::string::npos) << p.out;
}

}  // namespace
