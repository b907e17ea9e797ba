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

#include <toml++/toml.h>

namespace swarmbench {

// Throws Error unless every non-ASCII byte of `text` lies in such a comment.
void check_toml_text(std::string_view text, const std::string& what, const std::string& source);

// check_toml_text, then toml++; throws Error("<what> <source>:<line>:<column>: ...").
toml::table parse_toml(const std::string& text, const std::string& what, const std::string& source);

// The whole file; throws Error("<field>: cannot read <path>").
std::string read_text_file(const std::string& path, const std::string& field);

}  // namespace swarmbench
