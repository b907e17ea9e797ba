// Replay: a stored run re-run from its database's spec reproduces every value bit for
// bit, and a value that does not reproduce is reported, never hidden.
#include "experiments/replay.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"

#include "core/error.hpp"
#include "experiments/runner.hpp"

namespace swarmbench {
namespace {

namespace fs = std::filesystem;

const char* spec_text = R"(name = "replayed"
runs = 2
master_seed = 5
[world]
robots = 3
obstacles = [2, 6]
horizon = 30
[[algorithms]]
name = "hbmo-tabu"
[[algorithms]]
name = "aco"
)";

class Replay : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_scratch_dir("swarmbench-replay-");
    db_ = (dir_ / "r.db").string();
    const ExperimentSpec spec = parse_spec(spec_text, "replayed.toml");
    Store store(db_, spec);
    RunOptions options;
    options.threads = 2;
    options.progress = false;
    const std::atomic<bool> never{false};
    ASSERT_EQ(run_experiment(spec, store, options, never).completed, 8U);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void execute(const std::string& sql) {
    sql::Database db(db_, sql::Database::Mode::read_write_create);
    db.exec(sql);
  }

  fs::path dir_;
  std::string db_;
};

TEST_F(Replay, EveryStoredTaskReproducesBitForBit) {
  sql::Database db(db_, sql::Database::Mode::read_only);
  for (std::size_t id = 0; id < 8; ++id) {
    const ReplayReport rep = replay_task(db, id);
    EXPECT_EQ(rep.differing(), 0U) << rep.label;
    // runs (17), robots (3 x 7 + count), steps (31 x 3 + count)
    EXPECT_EQ(rep.values.size(), 17U + 22U + 94U) << rep.label;
    ASSERT_TRUE(rep.result.recording.has_value());
  }
}

TEST_F(Replay, AValueThatDoesNotReproduceIsReported) {
  execute("UPDATE runs SET tpd = tpd * (1 + 1e-15) WHERE task_id = 3");
  execute("UPDATE steps SET utd = utd + 1 WHERE task_id = 3 AND t = 7");
  execute("UPDATE robots SET capture_step = NULL WHERE task_id = 3 AND robot = 1");
  sql::Database db(db_, sql::Database::Mode::read_only);
  const ReplayReport rep = replay_task(db, 3);
  std::vector<std::string> differing;
  for (const auto& v : rep.values) {
    if (!v.equal) differing.push_back(v.name);
  }
  const bool captured = rep.result.metrics.capture_step[1] >= 0;
  std::vector<std::string> expected{"runs.tpd", "steps[7].utd"};
  if (captured) expected.insert(expected.begin() + 1, "robots[1].capture_step");
  EXPECT_EQ(differing, expected);
  EXPECT_EQ(replay_task(db, 2).differing(), 0U);  // the others still reproduce
}

TEST_F(Replay, RefusesWhatItCannotReplay) {
  execute("DELETE FROM steps WHERE task_id = 5; DELETE FROM robots WHERE task_id = 5; DELETE FROM runs WHERE task_id = 5");
  {
    sql::Database db(db_, sql::Database::Mode::read_only);
    EXPECT_THROW(replay_task(db, 5), Error);   // no stored run
    EXPECT_THROW(replay_task(db, 8), Error);   // out of range
  }
  execute("UPDATE experiment SET spec_hash = '0123456789abcdef'");
  sql::Database db(db_, sql::Database::Mode::read_only);
  try {
    replay_task(db, 0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("code or defaults changed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarmbench
