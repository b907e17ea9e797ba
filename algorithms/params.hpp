#pragma once
// Named algorithm parameters, each declared once (pagmo2's "constructors that validate",
// IOHexperimenter's properties).
//
// An algorithm keeps its settings in a plain struct whose member initializers are the
// defaults, and declares each parameter once, binding its name to the member it sets:
//
//   struct DeSettings { std::string name = "de"; int population = 20; double cr = 0.9; };
//   const ParamDeclaration<DeSettings>& de_params() {
//     static const auto d = ParamDeclaration<DeSettings>()
//         .integer("population", &DeSettings::population, Range::closed(4, 10000), "population size")
//         .real("cr", &DeSettings::cr, Range::closed(0, 1), "crossover rate");
//     return d;
//   }
//
// From that one declaration come the specs `swarmbench algorithms` lists (defaults read
// off a default-constructed struct), validation (Params), the struct a factory builds
// (build), and the values an optimizer reports it runs with (read). A parameter is real,
// integer, a flag (0/1) or a choice among names (stored as the index of the name, so
// sweeps and the results store see numbers). Errors name the parameter as
// "<algorithm>.<name>" with its allowed range.
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/optimizer.hpp"  // ParamValues

namespace swarmbench {

// An interval, written as in mathematics: Range::open(0, 1) is (0, 1).
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;
  bool hi_open = false;
  static constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
  static constexpr Range closed_open(double lo, double hi) { return {lo, hi, false, true}; }
};

enum class ParamKind { real, integer, choice };

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::real;
  double default_value = 0.0;
  Range range;
  std::vector<std::string> choices;  // kind choice: value i stands for choices[i]
  std::string description;

  std::string range_text() const;  // "(0, 1)", "[1, 1000], integer", "one of: a, b"
  bool admits(double value) const;
  // The value as a user writes it: a number, or a choice's name.
  std::string value_text(double value) const;
  // Reads a user's text (a number, or a choice's name or index); throws Error naming
  // "<algorithm>.<name>" and what is allowed.
  double parse(const std::string& algorithm, const std::string& text) const;
};

class Params {
 public:
  // Throws Error on an unknown name (suggesting the closest), a non-finite, non-integer
  // or out-of-range value.
  Params(std::string algorithm, const std::vector<ParamSpec>& specs, const ParamValues& given);

  double operator[](std::string_view name) const;
  int integer(std::string_view name) const { return static_cast<int>((*this)[name]); }
  const ParamValues& values() const { return values_; }
  const std::string& algorithm() const { return algorithm_; }

 private:
  std::string algorithm_;
  ParamValues values_;
};

// For check_budget: throws Error("<algorithm>.<parameter>: N is out of range for a
// budget of B evaluations; allowed [minimum, B]") when `value` (a population, say) does
// not fit the budget.
void require_within_budget(const std::string& algorithm, const char* parameter, int value, int minimum,
                           std::size_t budget);

// Splits "name=value" (the command line's --param); throws Error naming the text.
std::pair<std::string, std::string> split_param_assignment(const std::string& text);
// The spec of `name` among `specs`, or Error naming the closest.
const ParamSpec& find_param(const std::string& algorithm, const std::vector<ParamSpec>& specs,
                            const std::string& name);

namespace param_detail {
// One declared parameter: its spec and how it reads and sets a member of T.
template <class T>
struct Entry {
  ParamSpec spec;
  std::function<double(const T&)> get;
  std::function<void(T&, double)> set;
};
}  // namespace param_detail

// The one declaration of an algorithm's parameters over its settings struct S.
template <class S>
class ParamDeclaration {
 public:
  ParamDeclaration& real(std::string name, double S::*member, Range range, std::string meaning) {
    return add({std::move(name), ParamKind::real, 0.0, range, {}, std::move(meaning)},
               [member](const S& s) { return s.*member; }, [member](S& s, double v) { s.*member = v; });
  }
  // An int member, or an enum one whose values are the integers of `range`.
  template <class I>
  ParamDeclaration& integer(std::string name, I S::*member, Range range, std::string meaning) {
    return add({std::move(name), ParamKind::integer, 0.0, range, {}, std::move(meaning)},
               [member](const S& s) { return static_cast<double>(s.*member); },
               [member](S& s, double v) { s.*member = static_cast<I>(static_cast<int>(v)); });
  }
  ParamDeclaration& flag(std::string name, bool S::*member, std::string meaning) {
    return add({std::move(name), ParamKind::integer, 0.0, Range::closed(0, 1), {}, std::move(meaning)},
               [member](const S& s) { return s.*member ? 1.0 : 0.0; }, [member](S& s, double v) { s.*member = v == 1.0; });
  }
  // A member of enum (or integer) type E whose values 0, 1, ... are named `names`.
  template <class E>
  ParamDeclaration& choice(std::string name, E S::*member, std::vector<std::string> names, std::string meaning) {
    const double last = static_cast<double>(names.size()) - 1.0;
    return add({std::move(name), ParamKind::choice, 0.0, Range::closed(0, last), std::move(names), std::move(meaning)},
               [member](const S& s) { return static_cast<double>(s.*member); },
               [member](S& s, double v) { s.*member = static_cast<E>(static_cast<int>(v)); });
  }
  // Every parameter of a nested settings struct (say, the tabu operator's).
  template <class Sub>
  ParamDeclaration& include(Sub S::*member, const ParamDeclaration<Sub>& sub) {
    for (const Entry<Sub>& e : sub.entries_) {
      add(e.spec, [member, get = e.get](const S& s) { return get(s.*member); },
          [member, set = e.set](S& s, double v) { set(s.*member, v); });
    }
    return *this;
  }

  // The specs, with defaults read off `defaults`.
  std::vector<ParamSpec> specs(const S& defaults = S{}) const {
    std::vector<ParamSpec> out;
    for (const Entry<S>& e : entries_) {
      out.push_back(e.spec);
      out.back().default_value = e.get(defaults);
    }
    return out;
  }
  // `base` with every declared member set from validated params.
  S build(const Params& p, S base = S{}) const {
    for (const Entry<S>& e : entries_) e.set(base, p[e.spec.name]);
    return base;
  }
  // The declared parameters' values in `s`.
  ParamValues read(const S& s) const {
    ParamValues out;
    for (const Entry<S>& e : entries_) out[e.spec.name] = e.get(s);
    return out;
  }

 private:
  template <class T>
  friend class ParamDeclaration;
  template <class T>
  using Entry = param_detail::Entry<T>;
  ParamDeclaration& add(ParamSpec spec, std::function<double(const S&)> get, std::function<void(S&, double)> set) {
    entries_.push_back({std::move(spec), std::move(get), std::move(set)});
    return *this;
  }
  std::vector<Entry<S>> entries_;
};

}  // namespace swarmbench
