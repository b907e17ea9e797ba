// `swarmbench replay --all` on shipped specs: every task of fig6 (explicit worlds) and 25
// tasks of Table 1 (one per problem, the three algorithms in turn) reproduce every stored
// value bit for bit. Label "long": run in the release presets, left out under the
// sanitizers (the fast replay tests in test_replay.cpp run there).
#include <fmt/format.h>

#include "cli_fixture.hpp"
#include "experiments/runner.hpp"
#include "experiments/spec.hpp"
#include "experiments/store.hpp"

namespace {

using swarmbench::ExperimentSpec;

class ReplayShipped : public Cli {};

TEST_F(ReplayShipped, EveryFig6TaskReplaysBitForBit) {
  const std::string db = path("fig6.db").string();
  const Result run_result = run("reproduce fig6 --quiet --db " + db);
  ASSERT_EQ(run_result.code, 0) << run_result.err;
  const Result r = run("replay " + db + " --all");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("swarmbench replay: 240 tasks,"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("DIFFER"), std::string::npos) << r.out;
}

TEST_F(ReplayShipped, TwentyFiveTable1TasksReplayBitForBit) {
  const std::string db = path("table1.db").string();
  const ExperimentSpec spec = swarmbench::shipped_spec("table1");
  {
    swarmbench::Store store(db, spec);
    for (std::size_t p = 0; p < 25; ++p) {
      const std::size_t id = 15 * p + p % 3;  // problem p + 1, run 1, hbmo-tabu / aco / pso in turn
      store.save(swarmbench::run_task(spec, id, false));
    }
  }
  const Result r = run("replay " + db + " --all");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("swarmbench replay: 25 tasks,"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("DIFFER"), std::string::npos) << r.out;
  const Result one = run("replay " + db + " 360 --svg " + path("t.svg").string());
  EXPECT_EQ(one.code, 0) << one.err;
  EXPECT_NE(one.out.find("problem=25, hbmo-tabu, run 1"), std::string::npos) << one.out;
  EXPECT_GT(slurp(path("t.svg")).size(), 1000U);
}

}  // namespace
