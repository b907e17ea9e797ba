#pragma once
// Reading the project's TOML files (scenarios, specs): the whole file, a guard in front
// of toml++, and parse errors as one line with the line and column.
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

}  // namespace swarmbench
