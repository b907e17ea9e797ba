// The key walk: every setting a spec's [world] and [planner] tables take is part of the
// experiment's identity. Left out of the canonical text, a setting would let a database
// answer for a world it was not made in.
#include "experiments/spec_settings.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "scratch_dir.hpp"

#include "core/error.hpp"
#include "experiments/store.hpp"

namespace swarmbench::spec_detail {
namespace {

std::string spec_text(const SpecSetting& s, bool planner, const std::string& value) {
  return fmt::format("name = \"walk\"\nruns = 1\n[world]\n{}{} = {}\n[[algorithms]]\nname = \"random\"\n",
                     planner ? "[planner]\n" : "", s.key, value);
}

std::optional<ExperimentSpec> parsed(const std::string& text) {
  try {
    return parse_spec(text, "walk.toml");
  } catch (const Error&) {
    return std::nullopt;
  }
}

// Two valid values of `s`, as TOML: its default and the first of a few others that a
// spec with nothing else set accepts.
std::pair<std::string, std::string> two_values(const SpecSetting& s, bool planner) {
  if (s.text) return {"\"centralized\"", "\"decentralized\""};
  if (s.key == "paper_problem") return {"1", "2"};
  if (s.key == "density") return {"10", "20"};
  const double d = std::stod(s.info.default_text);
  for (const double v : {d * 1.25, d * 0.8, d + 1.0, d - 1.0, d + 0.25}) {
    const double value = s.integer ? std::round(v) : v;
    const std::string text = s.integer ? fmt::format("{}", value) : fmt::format("{:.17g}", value);
    if (value != d && parsed(spec_text(s, planner, text))) return {s.info.default_text, text};
  }
  ADD_FAILURE() << s.key << ": no second value a spec accepts";
  return {s.info.default_text, s.info.default_text};
}

bool refused(const std::string& db, const ExperimentSpec& spec) {
  try {
    Store store(db, spec);
    return false;
  } catch (const Error&) {
    return true;
  }
}

TEST(SpecSettings, EveryKeyChangesTheHashAndTheConditionAndIsRefusedOnTheOthersDatabase) {
  const std::filesystem::path dir = fresh_scratch_dir("swarmbench-spec-settings-");
  int walked = 0;
  for (const bool planner : {false, true}) {
    for (const SpecSetting& s : planner ? spec_planner_settings() : spec_world_settings()) {
      SCOPED_TRACE(s.key);
      const auto [a_value, b_value] = two_values(s, planner);
      const auto a = parsed(spec_text(s, planner, a_value));
      const auto b = parsed(spec_text(s, planner, b_value));
      ASSERT_TRUE(a && b) << a_value << " / " << b_value;
      EXPECT_NE(a->hash, b->hash);
      // The condition's own text, which the stored conditions keep and the defaults line
      // of the hash is made of: where a setting is left out, these two are equal.
      EXPECT_NE(a->condition(0).canonical, b->condition(0).canonical);
      const std::string db_a = (dir / (s.key + "-a.db")).string();
      const std::string db_b = (dir / (s.key + "-b.db")).string();
      { Store store(db_a, *a); }
      { Store store(db_b, *b); }
      EXPECT_TRUE(refused(db_a, *b));
      EXPECT_TRUE(refused(db_b, *a));
      ++walked;
    }
  }
  EXPECT_EQ(walked, static_cast<int>(spec_world_settings().size() + spec_planner_settings().size()));
  std::filesystem::remove_all(dir);
}

// A setting at its default leaves form 2's text, and so every stored hash, as it was.
TEST(SpecSettings, ASettingAtItsDefaultKeepsTheFormTwoText) {
  const auto spec = parse_spec("name = \"d\"\n[world]\nrobots = 3\n[[algorithms]]\nname = \"random\"\n", "d.toml");
  const std::string& text = spec.condition(0).canonical;
  for (const auto* table : {&spec_world_settings(), &spec_planner_settings()}) {
    for (const SpecSetting& s : *table) {
      if (!s.form2) {
        EXPECT_EQ(text.find(" " + s.key + "="), std::string::npos) << s.key;
      }
    }
  }
}

TEST(SpecSettings, EverySettingIsDocumented) {
  for (const SettingInfo& s : spec_settings_reference()) {
    EXPECT_FALSE(s.default_text.empty() || s.allowed.empty() || s.meaning.empty()) << s.key;
  }
}

}  // namespace
}  // namespace swarmbench::spec_detail
