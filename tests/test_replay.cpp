// Replay: a stored run re-run from its database's spec reproduces every value bit for
// bit, and a value that does not reproduce is reported, never hidden.
#include "experiments/replay.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "run_spec.hpp"
#include "scratch_dir.hpp"

#include "core/error.hpp"
#include "experiments/run_columns.hpp"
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

// 2 tasks of a crowded world, stored with trajectories: greedy runs into boxes and
// other robots.
const char* crowded_text = R"(name = "crowded"
runs = 2
master_seed = 1
[world]
robots = 4
obstacles = 12
horizon = 30
[[algorithms]]
name = "greedy"
)";

class Replay : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_scratch_dir("swarmbench-replay-");
    db_ = (dir_ / "r.db").string();
    store(spec_text, false);
  }
  void store(const char* text, bool trajectories) {
    ASSERT_EQ(run_spec_into(text, db_, 2, trajectories).completed, parse_spec(text, "spec.toml").task_count());
  }
  void TearDown() override { fs::remove_all(dir_); }
  void execute(const std::string& sql) {
    sql::Database db(db_, sql::Database::Mode::read_write_create);
    db.exec(sql);
  }

  // The names of the values of task `id` that differ, in the report's order.
  std::vector<std::string> differing(std::size_t id) {
    sql::Database db(db_, sql::Database::Mode::read_only);
    std::vector<std::string> out;
    for (const ReplayedValue& v : replay_task(db, id).values) {
      if (!v.equal) out.push_back(v.name);
    }
    return out;
  }

  fs::path dir_;
  std::string db_;
};

class ReplayTrajectories : public Replay {
 protected:
  void SetUp() override {
    dir_ = fresh_scratch_dir("swarmbench-replay-");
    db_ = (dir_ / "r.db").string();
    store(crowded_text, true);
  }
  // Moves one stored trajectory value by one ulp, by its column and row.
  void nudge(const std::string& column, int t, const std::string& kind, int id) {
    sql::Database db(db_, sql::Database::Mode::read_write_create);
    const std::string where = " FROM trajectories WHERE task_id = 0 AND t = ? AND kind = ? AND id = ?";
    sql::Statement q(db, "SELECT " + column + where);
    q.bind(1, std::int64_t{t}).bind(2, kind).bind(3, std::int64_t{id});
    ASSERT_TRUE(q.step() && !q.is_null(0)) << column << " t=" << t << " " << kind << "[" << id << "]";
    const double v = q.real(0);
    sql::Statement u(db, "UPDATE trajectories SET " + column + " = ? WHERE task_id = 0 AND t = ? AND kind = ? AND id = ?");
    u.bind(1, std::nextafter(v, std::numeric_limits<double>::infinity())).bind(2, std::int64_t{t}).bind(3, kind).bind(4, std::int64_t{id}).run();
  }
  // The name replay gives the collision row of task 0 at `rank` in key order.
  std::string collision(int rank) {
    sql::Database db(db_, sql::Database::Mode::read_only);
    sql::Statement q(db, "SELECT step, robot, kind, other FROM collisions WHERE task_id = 0 ORDER BY step, robot, kind, "
                         "other LIMIT 1 OFFSET ?");
    q.bind(1, std::int64_t{rank});
    EXPECT_TRUE(q.step()) << rank;
    return fmt::format("collisions[step={}].robot[{}].{}[{}].blocked", q.integer(0), q.integer(1), q.text(2),
                       q.integer(3));
  }
};

std::size_t runs_compared() { return run_table("runs").reproducible_columns().size(); }

TEST_F(Replay, EveryStoredTaskReproducesBitForBit) {
  sql::Database db(db_, sql::Database::Mode::read_only);
  for (std::size_t id = 0; id < 8; ++id) {
    const ReplayReport rep = replay_task(db, id);
    EXPECT_EQ(rep.differing(), 0U) << rep.label;
    // seeds (3), runs (its reproducible columns), robots (3 x 7 + count), steps (31 x 3 + count)
    EXPECT_EQ(rep.values.size(), 3U + runs_compared() + 22U + 94U) << rep.label;
    EXPECT_FALSE(rep.trajectories);  // stored without them
    ASSERT_TRUE(rep.result.recording.has_value());
  }
}

// An experiment at numerics 1 replays bit for bit (the replay runs at the numerics its
// spec names; the fixture `Replay` holds numerics 2's), and its episodes are not
// numerics 2's.
TEST(ReplayNumerics, ARunAtNumerics1ReplaysBitForBitAndIsNotANumerics2Run) {
  const fs::path dir = fresh_scratch_dir("swarmbench-replay-");
  const std::string db = (dir / "v1.db").string();
  const std::string v1 = std::string("numerics = 1\n") + spec_text;
  ASSERT_EQ(run_spec_into(v1, db, 2, false).completed, 8U);
  {
    sql::Database d(db, sql::Database::Mode::read_only);
    for (std::size_t id = 0; id < 8; ++id) EXPECT_EQ(replay_task(d, id).differing(), 0U) << id;
  }
  int differ = 0;
  for (std::size_t id = 0; id < 8; ++id) {
    const TaskResult a = run_task(parse_spec(v1, "a.toml"), id, false);
    const TaskResult b = run_task(parse_spec(spec_text, "b.toml"), id, false);
    differ += a.metrics.path_length != b.metrics.path_length ? 1 : 0;
  }
  EXPECT_GE(differ, 6);
  fs::remove_all(dir);
}

// A database stored before numerics 2 became the default: its spec text names no
// numerics and its hash is numerics 1's. It replays bit for bit (read back at 1), and
// growing it from the same text, now numerics 2, is refused with the way to do it.
TEST(ReplayNumerics, ADatabaseFromBeforeTheKeyReplaysAtNumerics1AndIsNotGrownAt2) {
  const fs::path dir = fresh_scratch_dir("swarmbench-replay-");
  const std::string db = (dir / "old.db").string();
  const ExperimentSpec old = at_numerics(parse_spec(spec_text, "spec.toml"), Numerics::v1);
  {
    Store store(db, old);
    for (std::size_t id = 0; id < old.task_count(); ++id) store.save(run_task(old, id, false));
  }
  {
    sql::Database d(db, sql::Database::Mode::read_only);
    EXPECT_EQ(stored_spec(d).numerics, Numerics::v1);
    for (std::size_t id = 0; id < 8; ++id) EXPECT_EQ(replay_task(d, id).differing(), 0U) << id;
  }
  try {
    Store grown(db, parse_spec(spec_text, "spec.toml"));
    ADD_FAILURE() << "grown at numerics 2";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("it ran at numerics 1 and this spec at numerics 2"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("add `numerics = 1` to the spec to grow it"), std::string::npos) << e.what();
  }
  // With the key it is the same experiment again.
  EXPECT_NO_THROW(Store(db, parse_spec(std::string("numerics = 1\n") + spec_text, "spec.toml")));
  fs::remove_all(dir);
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

TEST_F(ReplayTrajectories, EveryStoredFrameAndCollisionReproducesBitForBit) {
  sql::Database db(db_, sql::Database::Mode::read_only);
  for (std::size_t id = 0; id < 2; ++id) {
    const ReplayReport rep = replay_task(db, id);
    EXPECT_EQ(rep.differing(), 0U) << rep.label;
    EXPECT_TRUE(rep.trajectories);
    const Recording& rec = *rep.result.recording;
    ASSERT_GE(rec.collisions.size(), 3U) << "the test needs a run with collisions";
    const std::size_t rows = rec.frames.size() * (4 + 4 + 12);
    // seeds, runs, robots (4 x 7 + count), steps (3 per frame + count), 10 per
    // trajectory row and a count, one per collision and a count
    EXPECT_EQ(rep.values.size(), 3U + runs_compared() + 29U + (3 * rec.frames.size() + 1) + (10 * rows + 1) + (rec.collisions.size() + 1))
        << rep.label;
  }
}

TEST_F(ReplayTrajectories, OneUlpInAnyTrajectoryValueIsADifference) {
  nudge("x", 0, "robot", 1);
  nudge("heading", 3, "robot", 2);
  nudge("to_y", 3, "robot", 2);
  nudge("vx", 5, "goal", 0);
  nudge("side", 7, "box", 4);
  EXPECT_EQ(differing(0), (std::vector<std::string>{"trajectories[t=0].robot[1].x", "trajectories[t=3].robot[2].heading",
                                                    "trajectories[t=3].robot[2].to_y", "trajectories[t=5].goal[0].vx",
                                                    "trajectories[t=7].box[4].side"}));
  EXPECT_EQ(differing(1), std::vector<std::string>{});  // the other task still reproduces
  // A NULL given a value (a decision in the last frame), and a row gone.
  int last = 0;
  {
    sql::Database db(db_, sql::Database::Mode::read_write_create);
    db.exec("UPDATE trajectories SET heading = 0 WHERE task_id = 1 AND kind = 'robot' AND id = 0 AND t = (SELECT "
            "max(t) FROM trajectories WHERE task_id = 1); DELETE FROM trajectories WHERE task_id = 1 AND t = 2 AND "
            "kind = 'goal' AND id = 3");
    sql::Statement q(db, "SELECT max(t) FROM trajectories WHERE task_id = 1");
    ASSERT_TRUE(q.step());
    last = static_cast<int>(q.integer(0));
  }
  EXPECT_EQ(differing(1),
            (std::vector<std::string>{"trajectories[t=2].goal[3].x", "trajectories[t=2].goal[3].y",
                                      "trajectories[t=2].goal[3].captured", "trajectories[t=2].goal[3].vx",
                                      "trajectories[t=2].goal[3].vy",
                                      fmt::format("trajectories[t={}].robot[0].heading", last), "trajectories.count"}));
}

TEST_F(ReplayTrajectories, AMissingChangedOrExtraCollisionIsADifference) {
  const std::string first = collision(0);
  const std::string second = collision(1);
  sql::Database(db_, sql::Database::Mode::read_write_create)
      .exec("DELETE FROM collisions WHERE rowid = (SELECT rowid FROM collisions WHERE task_id = 0 ORDER BY step, robot, "
            "kind, other LIMIT 1); UPDATE collisions SET blocked = 1 - blocked WHERE rowid = (SELECT rowid FROM "
            "collisions WHERE task_id = 0 ORDER BY step, robot, kind, other LIMIT 1)");
  EXPECT_EQ(differing(0), (std::vector<std::string>{first, second, "collisions.count"}));
  sql::Database(db_, sql::Database::Mode::read_write_create)
      .exec("INSERT INTO collisions VALUES (1, 999, 0, 'wall', -1, 1)");
  EXPECT_EQ(differing(1), (std::vector<std::string>{"collisions[step=999].robot[0].wall[-1].blocked", "collisions.count"}));
}

// 2 runs of 2 searchers with anytime traces every 5th step.
const char* traced_text = R"(name = "traced"
runs = 2
master_seed = 3
[world]
robots = 3
obstacles = 4
horizon = 25
[record]
convergence_every = 5
[[algorithms]]
name = "hbmo-tabu"
[[algorithms]]
name = "pso"
)";

class ReplayConvergence : public Replay {
 protected:
  void SetUp() override {
    dir_ = fresh_scratch_dir("swarmbench-replay-");
    db_ = (dir_ / "r.db").string();
    store(traced_text, false);
  }
};

// Every point of every trace reproduces; one ulp or a missing point is a difference,
// named by its key.
TEST_F(ReplayConvergence, EveryPointOfTheTracesReproducesAndADifferenceIsNamed) {
  {
    sql::Database db(db_, sql::Database::Mode::read_only);
    sql::Statement q(db, "SELECT count(DISTINCT solver), count(*) FROM convergence WHERE task_id = 2");
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.integer(0), 2);  // its own solves and the other searcher's
    EXPECT_GT(q.integer(1), 10);
  }
  for (std::size_t id = 0; id < 4; ++id) EXPECT_EQ(differing(id), std::vector<std::string>{}) << id;
  std::string name;
  {
    sql::Database db(db_, sql::Database::Mode::read_write_create);
    sql::Statement q(db, "SELECT step, part, solver, evaluations, screens, best_f FROM convergence WHERE task_id = 2 "
                         "ORDER BY step DESC, solver LIMIT 1");
    ASSERT_TRUE(q.step());
    name = fmt::format("convergence[step={}].part[{}].solver[{}].at[{}+{}].", q.integer(0), q.integer(1),
                       q.integer(2), q.integer(3), q.integer(4));
    sql::Statement u(db, "UPDATE convergence SET best_f = ? WHERE task_id = 2 AND step = ? AND part = ? AND solver = ? "
                         "AND evaluations = ? AND screens = ?");
    u.bind(1, std::nextafter(q.real(5), std::numeric_limits<double>::infinity()));
    for (int c = 0; c < 5; ++c) u.bind(2 + c, q.integer(c));
    u.run();
  }
  EXPECT_EQ(differing(2), std::vector<std::string>{name + "best_f"});
  execute("DELETE FROM convergence WHERE task_id = 3 AND step = 0 AND solver = 0 AND evaluations = 1");
  const std::vector<std::string> gone = differing(3);
  ASSERT_EQ(gone.size(), 3U);
  EXPECT_EQ(gone.back(), "convergence.count");
}

}  // namespace
}  // namespace swarmbench
