#include "scenarios/toml_text.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmbench {

// One function of some 70 lines: a state machine over the characters, whose states are
// checked best side by side.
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
  const auto status = std::filesystem::status(path, ec);
  if (!ec && status.type() != std::filesystem::file_type::regular) {
    const auto type = status.type();
    const char* kind = type == std::filesystem::file_type::directory ? "a directory"
                       : type == std::filesystem::file_type::fifo    ? "a FIFO"
                       : type == std::filesystem::file_type::socket  ? "a socket"
                       : type == std::filesystem::file_type::character || type == std::filesystem::file_type::block
                           ? "a device"
                           : "not a regular file";
    throw Error(fmt::format("{}: cannot read {}: it is {}; allowed a regular file", field, path, kind));
  }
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

std::string toml_type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time: return "a date or time";
    default: return "a value of no type";
  }
}

namespace {

// The last part of a dotted field: "world.robots" -> "robots".
std::string_view last_part(std::string_view field) {
  const auto dot = field.rfind('.');
  return dot == std::string_view::npos ? field : field.substr(dot + 1);
}

}  // namespace

void UnknownKeys::check(const toml::table& t, const std::vector<std::string>& allowed, const std::string& prefix) {
  for (const auto& [key, node] : t) {
    (void)node;
    const std::string k(key.str());
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    const auto& at = key.source().begin;  // the key's place, not its value's
    lines_.push_back(fmt::format("{} {}:{}:{}: {}{}: unknown key; did you mean '{}'?", what_, source_, at.line,
                                 at.column, prefix, k, suggestion(k, allowed)));
  }
}

// Edit distance over the typo's own table, then the whole schema, except that a key the
// typo begins or is a word of ("budget" of "budget_per_robot") counts as one edit: a
// shortened key is a likelier slip than a short unrelated one. Ties go to the typo's own
// table; a key of another table is named with its table ("planner.mode").
std::string UnknownKeys::suggestion(const std::string& key, const std::vector<std::string>& allowed) const {
  std::string best;
  std::size_t best_score = ~std::size_t{0};
  auto consider = [&](const std::string& name, const std::string& as) {
    const bool shortened = key.size() >= 3 && (name.rfind(key, 0) == 0 || name.find("_" + key) != std::string::npos);
    const std::size_t score = shortened ? 1 : edit_distance(key, name);
    if (score < best_score) {
      best_score = score;
      best = as;
    }
  };
  for (const auto& a : allowed) consider(a, a);
  for (const auto& f : schema_) consider(std::string(last_part(f)), f);
  return best;
}

void UnknownKeys::throw_if_any() const {
  if (lines_.empty()) return;
  if (lines_.size() == 1) throw Error(lines_.front());
  std::string all = fmt::format("{} {}: {} unknown keys", what_, source_, lines_.size());
  for (const auto& l : lines_) all += "\n  " + l;
  throw Error(all);
}

std::string TomlReader::place(const toml::source_region& at) const {
  return fmt::format("{} {}:{}:{}", what_, source_, at.begin.line, at.begin.column);
}

void TomlReader::fail(const toml::source_region& at, const std::string& field, const std::string& problem) const {
  throw Error(fmt::format("{}: {}: {}", place(at), field, problem));
}

void TomlReader::fail(const toml::source_region& at, const Error& e) const { throw e.at(place(at)); }

void TomlReader::fail(const std::string& field, const std::string& problem) const {
  throw Error(fmt::format("{} {}: {}: {}", what_, source_, field, problem));
}

void TomlReader::wrong_type(const toml::node& n, const std::string& field, const std::string& expected) const {
  fail(n, field, fmt::format("expected {}, found {}", expected, toml_type_name(n)));
}

}  // namespace swarmbench
