#include "scenarios/scenario_file.hpp"

#include <gtest/gtest.h>

#include "algorithms/baselines.hpp"
#include "core/episode.hpp"
#include "core/error.hpp"
#include "scenarios/paper_problems.hpp"

namespace swarmbench {
namespace {

std::string load_error(const std::string& text) {
  try {
    scenario_from_toml(text, "test.toml");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::string valid_text() { return scenario_to_toml(seeded_world(paper_problem(2), 1, 2, 1), std::nullopt); }

TEST(ScenarioFile, RoundTripIsExact) {
  const World w = seeded_world(paper_problem(17), 3, 17, 4);
  const std::string text = scenario_to_toml(w, ScenarioProvenance{17, 4, 3, 99});
  const World back = scenario_from_toml(text, "memory");
  EXPECT_EQ(back.state().robots, w.state().robots);
  for (std::size_t i = 0; i < w.state().goals.size(); ++i) {
    EXPECT_EQ(back.state().goals[i].position, w.state().goals[i].position);
    EXPECT_EQ(back.state().goals[i].velocity, w.state().goals[i].velocity);
  }
  for (std::size_t b = 0; b < w.state().boxes.size(); ++b) {
    EXPECT_EQ(back.state().boxes[b].center, w.state().boxes[b].center);
    EXPECT_EQ(back.state().boxes[b].side, w.state().boxes[b].side);
    EXPECT_EQ(back.state().boxes[b].velocity, w.state().boxes[b].velocity);
  }
  EXPECT_EQ(scenario_to_toml(back, ScenarioProvenance{17, 4, 3, 99}), text);
}

TEST(ScenarioFile, ReloadedScenarioGivesTheIdenticalEpisode) {
  const World w = seeded_world(paper_problem(9), 1, 9, 1);
  const World back = scenario_from_toml(scenario_to_toml(w, std::nullopt), "memory");
  RandomSearch a;
  RandomSearch b;
  Rng ra(5);
  Rng rb(5);
  const Recording x = run_episode(w, a, {}, ra);
  const Recording y = run_episode(back, b, {}, rb);
  ASSERT_EQ(x.frames.size(), y.frames.size());
  for (std::size_t t = 0; t < x.frames.size(); ++t) {
    ASSERT_EQ(x.frames[t].robots, y.frames[t].robots) << "t = " << t;
    ASSERT_EQ(x.frames[t].boxes, y.frames[t].boxes) << "t = " << t;
  }
}

TEST(ScenarioFile, MalformedTomlReportsLineAndColumn) {
  const std::string e = load_error("format = \"swarmbench-scenario\"\nversion = = 1\n");
  EXPECT_NE(e.find("test.toml:2:"), std::string::npos) << e;
}

TEST(ScenarioFile, TruncatedFileIsRefused) {
  const std::string text = valid_text();
  // Cut at a table boundary: valid TOML, but robots or boxes are missing.
  const std::string at_table = text.substr(0, text.rfind("[[boxes]]"));
  EXPECT_NE(load_error(at_table).find("truncated"), std::string::npos) << load_error(at_table);
  // Cut mid-line: not even TOML.
  const std::string mid_line = text.substr(0, text.rfind("velocity = [") + 15);
  EXPECT_NE(load_error(mid_line).find("test.toml:"), std::string::npos) << load_error(mid_line);
  EXPECT_FALSE(load_error("").empty());
}

TEST(ScenarioFile, BadFieldsAreNamed) {
  const std::string text = valid_text();
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_NE(load_error(replaced("robot_speed = 16.0", "robot_speed = nan")).find("world.robot_speed"),
            std::string::npos);
  EXPECT_NE(load_error(replaced("robot_speed = 16.0", "robot_speed = -16.0")).find("world.robot_speed"),
            std::string::npos);
  EXPECT_NE(load_error(replaced("robot_speed = 16.0", "")).find("world.robot_speed: missing"),
            std::string::npos);
  EXPECT_NE(load_error(replaced("robot_speed = 16.0", "robot_speed = \"fast\"")).find("expected a number"),
            std::string::npos);
  EXPECT_NE(load_error(replaced("side = ", "sides = ")).find("boxes[0].sides: unknown key"),
            std::string::npos);
  EXPECT_NE(load_error(replaced("start = [", "start = [1.0, ")).find("robots[0].start"),
            std::string::npos);
  EXPECT_NE(load_error(replaced("version = 1", "version = 2")).find("version"), std::string::npos);
  EXPECT_NE(load_error(replaced("horizon = 150", "horizon = 150.5")).find("world.horizon"),
            std::string::npos);
}

TEST(ScenarioFile, WrongTypesAndEveryUnknownKeyAreNamed) {
  auto replaced = [](std::string t, const std::string& from, const std::string& to) {
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  const std::string text = valid_text();
  EXPECT_NE(load_error(replaced(text, "robot_speed = 16.0", "robot_speed = \"fast\""))
                .find("world.robot_speed: expected a number, found a string"),
            std::string::npos);
  EXPECT_NE(load_error(replaced(text, "horizon = 150", "horizon = \"150\""))
                .find("world.horizon: expected an integer, found a string"),
            std::string::npos);
  const std::string e = load_error(replaced(replaced(text, "side = ", "sides = "), "format = ", "formt = "));
  EXPECT_EQ(e.rfind("scenario test.toml: 2 unknown keys\n", 0), 0U) << e;
  EXPECT_NE(e.find("formt: unknown key; did you mean 'format'?"), std::string::npos) << e;
  EXPECT_NE(e.find("boxes[0].sides: unknown key; did you mean 'side'?"), std::string::npos) << e;
}

TEST(ScenarioFile, MissingFileIsAnError) {
  EXPECT_THROW(load_scenario("/nonexistent/scenario.toml"), Error);
}

}  // namespace
}  // namespace swarmbench
