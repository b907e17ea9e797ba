#pragma once
// One exception type for every bad input: the message is a single line that names
// the offending field and, where there is one, the allowed range. The CLI prints it
// as is and exits non-zero.
//
// An error about one field's value also carries its parts (BadValue): the field, the
// value as the user wrote it and what is allowed. Code that re-points an error (a spec
// naming the line that set the field) reads those parts and never the message's words,
// so rewording a message cannot break it.
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarmbench {

// One field's bad value, the parts of an Error's message.
struct BadValue {
  // The field as its reader names it: "world.robots", "hbmo-tabu.alpha". For an unknown
  // name, the table it was looked up in ("hbmo-tabu" for an unknown parameter), with the
  // name as the value.
  std::string field;
  std::string value;    // as written: "2.5", "1e+19", "fast", "alpah"
  std::string allowed;  // "[1, 1000]", "(0, 1), integer", "one of: a, b"; may be empty
  // The message after "<field>: ", with {value} and {allowed} where the parts go:
  // "{value} is out of range; allowed {allowed}". "{{" and "}}" stand for one brace
  // (see literal_text); any other brace is itself.
  std::string wording;
};

class Error : public std::runtime_error {
 public:
  // An error with no one bad value (a file that cannot be read, a failed write): its
  // message is all there is, and field(), value() and allowed() are empty.
  using std::runtime_error::runtime_error;
  // "<field>: <wording with the parts filled in>".
  explicit Error(BadValue bad);

  // The bad value's parts, or nullptr for an error without one.
  const BadValue* bad_value() const noexcept { return bad_.get(); }
  const std::string& field() const noexcept;
  const std::string& value() const noexcept;
  const std::string& allowed() const noexcept;
  // The message after "<place>: <field>: " (the wording filled in); the whole message
  // for an error without a bad value.
  std::string problem() const;

  // Copies with the same parts (none for an error without a bad value), for a reader
  // that knows the input better than the code that found it wrong:
  // - "<place>: " before the message, which may already have a place ("spec t.toml:3:9");
  Error at(const std::string& place) const;
  // - the field as the user's file names it ("world.robots" for "scenario.robots");
  Error with_field(std::string field) const;
  // - the value as the user wrote it (1e+19, where validation saw a saturated int).
  Error with_value(std::string written) const;

 private:
  Error(std::shared_ptr<const BadValue> bad, std::string place);
  // Shared, so that copying an Error (as throwing does) cannot throw.
  std::shared_ptr<const BadValue> bad_;
  std::shared_ptr<const std::string> place_;
};

// `text` with its braces doubled, to stand for itself in a BadValue's wording.
std::string literal_text(std::string_view text);

// The parts of "<field>: <value> is out of range; allowed <allowed>".
BadValue out_of_range(std::string field, std::string value, std::string allowed);

// Throws Error("<field>: <value> is out of range; allowed <range>") unless ok.
void require(bool ok, const std::string& field, double value, const std::string& allowed);

// Throws unless value is finite and lo <= value <= hi.
double require_in_range(const std::string& field, double value, double lo, double hi);

// Throws unless value is finite and lo < value <= hi.
double require_in_open_closed(const std::string& field, double value, double lo, double hi);

// Levenshtein distance: insertions, deletions and substitutions of one character.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The candidate nearest to `name` by edit distance, for "did you mean" hints.
std::string closest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace swarmbench
