#pragma once
// A spec's TOML: its schema (every key it may hold) and the reading of the values any
// setting may take (a value, a list, a range), zip groups included.
#include <cstddef>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "experiments/spec_grid.hpp"
#include "scenarios/toml_text.hpp"

namespace swarmbench::spec_detail {

// Reads one spec file; every refusal is an Error at the value's line and column
// ("spec <source>:<line>:<column>: <field>: <problem>").
class SpecReader : public TomlReader {
 public:
  // `max_tasks`: the most tasks the spec may expand to (see parse_spec).
  SpecReader(std::string source, std::size_t max_tasks) : TomlReader("spec", std::move(source)), max_tasks_(max_tasks) {}

  std::size_t max_tasks() const { return max_tasks_; }

  // A number, a word or a boolean (as 0 or 1); refuses a table, a list or a date.
  Value scalar(const toml::node& n, const std::string& field) const;

  // A setting's values: one value, a non-empty list, a range table {from, to, step} or an
  // integer range "a..b", at most 100000 values. Types are the caller's to check.
  Axis axis(const std::string& key, const toml::node& n, const std::string& field) const;

  // t[key], which must be a finite number; `field` is t's own.
  double number(const toml::table& t, const std::string& key, const std::string& field) const;

  // t's `zip`: groups of at least two keys among `axes`, each in one group only, whose
  // lists are as long as each other. `prefix` is t's field ("world.").
  std::vector<std::vector<std::string>> zips(const toml::table& t, const std::vector<Axis>& axes,
                                             const std::string& prefix) const;

 private:
  std::size_t max_tasks_;
};

// "a..b" with integers a and b (spaces allowed around them).
bool integer_range(const std::string& text, long& lo, long& hi);

// Every unknown key of the file, refused together before anything else is read, so one
// run shows every typo, each with the closest key of the format. (An algorithm's
// parameters are checked by the algorithm.)
void refuse_unknown_keys(const SpecReader& in, const toml::table& root);

}  // namespace swarmbench::spec_detail
