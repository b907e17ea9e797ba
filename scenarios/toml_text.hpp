#pragma once
// A guard in front of toml++ for the project's TOML files (scenarios, specs).
//
// Debian's toml++ 3.3 reaches __builtin_unreachable() (undefined behaviour, found by
// fuzz/spec_fuzzer) when it tests some non-ASCII characters for whitespace between
// tokens, including on its error path, which scans a bad token up to the next white
// space. So the project's TOML files are ASCII, except in comments whose '#' starts the
// line or follows white space (unreachable by that scan): this check reports any other
// non-ASCII byte as "<what> <source>:<line>:<column>: ...", and the parser never sees it.
#include <string>
#include <string_view>

namespace swarmbench {

// Throws Error unless every non-ASCII byte of `text` lies in such a comment.
void check_toml_text(std::string_view text, const std::string& what, const std::string& source);

}  // namespace swarmbench
