#pragma once
// One exception type for every bad input: the message is a single line that names
// the offending field and, where there is one, the allowed range. The CLI prints it
// as is and exits non-zero.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarmbench {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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
