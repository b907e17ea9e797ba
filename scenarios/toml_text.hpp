#pragma once
// Reading the project's TOML files (scenarios, specs): the whole file, a guard in front
// of toml++, parse errors as one line with the line and column, unknown keys with the
// closest known one, and TomlReader, on which each format's reader is built.
//
// The guard:
//
// Debian's toml++ 3.3 reaches __builtin_unreachable() (undefined behaviour, found by
// fuzz/spec_fuzzer) when it tests some non-ASCII characters for whitespace between
// tokens, including on its error path, which scans a bad token up to the next white
// space. So the project's TOML files are ASCII, except in comments whose '#' starts the
// line or follows white space (unreachable by that scan): this check reports any other
// non-ASCII byte as "<what> <source>:<line>:<column>: ...", and the parser never sees it.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <toml++/toml.h>

namespace swarmbench {

// Throws Error unless every non-ASCII byte of `text` lies in such a comment.
void check_toml_text(std::string_view text, const std::string& what, const std::string& source);

// check_toml_text, then toml++; throws Error("<what> <source>:<line>:<column>: ...").
toml::table parse_toml(const std::string& text, const std::string& what, const std::string& source);

// The whole file; throws Error("<field>: cannot read <path>"). A path that is not a
// regular file (a FIFO, a directory, a device) is refused before it is opened: opening a
// FIFO with no writer would block for ever.
std::string read_text_file(const std::string& path, const std::string& field);

// "a number", "a string", "a table", ...: a TOML value's type, for "expected X, found Y".
std::string toml_type_name(const toml::node& n);

class Error;

// Unknown keys of one file, gathered table by table and refused together.
class UnknownKeys {
 public:
  // `schema`: every key of the file's format, as dotted fields ("world.robots"); a
  // typo's suggestion is searched in its own table's keys, then in all of them.
  UnknownKeys(std::string what, std::string source, std::vector<std::string> schema)
      : what_(std::move(what)), source_(std::move(source)), schema_(std::move(schema)) {}

  // Notes each key of `t` not in `allowed`; `prefix` is the table's field ("world.").
  void check(const toml::table& t, const std::vector<std::string>& allowed, const std::string& prefix);

  // Throws one Error, a line per unknown key with its line and column, if there is any.
  void throw_if_any() const;

 private:
  std::string suggestion(const std::string& key, const std::vector<std::string>& allowed) const;

  std::string what_;
  std::string source_;
  std::vector<std::string> schema_;
  std::vector<std::string> lines_;
};

// The one reader of the project's TOML files, which a format's reader builds on (the
// spec's in experiments/spec_toml.hpp, the scenario's in scenario_file.cpp): the file's
// format and name, the place of a value, and every way of refusing one. Each refusal
// throws Error, whose message starts "<what> <source>" and, where the value's place is
// given, ":<line>:<column>".
class TomlReader {
 public:
  // `what` names the format in messages ("spec", "scenario"); `source`, the file.
  TomlReader(std::string what, std::string source) : what_(std::move(what)), source_(std::move(source)) {}

  const std::string& what() const { return what_; }
  const std::string& source() const { return source_; }

  // "<what> <source>:<line>:<column>": where a value, or a table's header, is.
  std::string place(const toml::source_region& at) const;

  // Error("<what> <source>:<line>:<column>: <field>: <problem>").
  [[noreturn]] void fail(const toml::source_region& at, const std::string& field, const std::string& problem) const;
  [[noreturn]] void fail(const toml::node& at, const std::string& field, const std::string& problem) const {
    fail(at.source(), field, problem);
  }
  // `e` (whose message names its field) placed at `at`, its parts kept.
  [[noreturn]] void fail(const toml::source_region& at, const Error& e) const;
  // Error("<what> <source>: <field>: <problem>"), for a format whose messages name the
  // field alone.
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const;

  // "expected <expected>, found <its type>": the key is there, its value of another type.
  [[noreturn]] void wrong_type(const toml::node& n, const std::string& field, const std::string& expected) const;

  // An UnknownKeys for this file; `schema` as UnknownKeys takes it.
  UnknownKeys unknown_keys(std::vector<std::string> schema) const { return {what_, source_, std::move(schema)}; }

 private:
  std::string what_;
  std::string source_;
};

}  // namespace swarmbench
