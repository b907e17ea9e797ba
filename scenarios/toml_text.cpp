#include "scenarios/toml_text.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmbench {

void check_toml_text(std::string_view text, const std::string& what, const std::string& source) {
  // Non-ASCII is allowed only in a comment whose '#' follows white space or starts the
  // line: toml++'s error path scans a bad token up to the next white space, so it can
  // reach any other byte.
  enum class State { code, free_comment, tight_comment, basic, literal, multi_basic, multi_literal };
  State state = State::code;
  int line = 1;
  int column = 0;
  bool after_space = true;
  auto starts = [&](std::size_t i, std::string_view s) { return text.substr(i, s.size()) == s; };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      after_space = true;
      if (state != State::multi_basic && state != State::multi_literal) state = State::code;
      continue;
    }
    if (c >= 0x80 && state != State::free_comment) {
      throw Error(fmt::format("{} {}:{}:{}: non-ASCII character outside a comment (only comments may hold it)", what,
                              source, line, column));
    }
    switch (state) {
      case State::code:
        if (c == '#') {
          state = after_space ? State::free_comment : State::tight_comment;
        } else if (starts(i, "\"\"\"") || starts(i, "'''")) {
          state = c == '"' ? State::multi_basic : State::multi_literal;
          i += 2;
          column += 2;
        } else if (c == '"') {
          state = State::basic;
        } else if (c == '\'') {
          state = State::literal;
        }
        after_space = c == ' ' || c == '\t' || c == '\r';
        break;
      case State::basic:
      case State::multi_basic:
        if (c == '\\') {
          ++i;
          ++column;
        } else if (state == State::basic && c == '"') {
          state = State::code;
        } else if (state == State::multi_basic && starts(i, "\"\"\"")) {
          state = State::code;
          i += 2;
          column += 2;
        }
        break;
      case State::literal:
        if (c == '\'') state = State::code;
        break;
      case State::multi_literal:
        if (starts(i, "'''")) {
          state = State::code;
          i += 2;
          column += 2;
        }
        break;
      case State::free_comment:
      case State::tight_comment:
        break;
    }
  }
}

toml::table parse_toml(const std::string& text, const std::string& what, const std::string& source) {
  check_toml_text(text, what, source);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{} {}:{}:{}: {}", what, source, e.source().begin.line, e.source().begin.column,
                            e.description()));
  }
}

std::string read_text_file(const std::string& path, const std::string& field) {
  constexpr std::size_t limit = std::size_t{16} << 20;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(fmt::format("{}: cannot read {}: it is a directory", field, path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot read {}: {}", field, path, std::strerror(errno)));
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit) throw Error(fmt::format("{}: {} is larger than 16 MiB; allowed a text file up to 16 MiB", field, path));
  }
  if (in.bad()) throw Error(fmt::format("{}: cannot read {}: {}", field, path, std::strerror(errno)));
  return text;
}

}  // namespace swarmbench
