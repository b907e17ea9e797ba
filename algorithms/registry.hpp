#pragma once
// The algorithm registry: every planner the CLI and experiments can name, with its
// parameters and its kind.
//
// Two kinds of planner, two contracts:
// - a searcher (core/optimizer.hpp) minimizes each step's F through the Evaluator,
//   which meters every question against the budget;
// - a local policy (core/local_policy.hpp) plans from Knowledge alone and asks F
//   nothing (orca, greedy).
// The ideal pursuer (oracle) is a reference, not a competitor: a local policy that
// heads straight at the true goals in the ghost world, where nothing blocks (protocol
// §5); its kind says so, and the episode is run accordingly.
//
// The shipped algorithms are registered in registry.cpp; plugins add theirs through
// register_algorithm (algorithms/plugin.hpp). searcher<Opt>() and policy<P>() build a
// registration from one ParamDeclaration (algorithms/params.hpp): a new optimizer with
// its parameters is its settings struct, the declaration, the class and one call.
// Registration is not thread-safe: it happens at start-up, before any run.
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/params.hpp"
#include "core/optimizer.hpp"

namespace swarmbench {

// Declared only, so that a searcher's registration does not pull in the world and
// perception; a local policy's own header includes core/local_policy.hpp.
class LocalPolicy;
using LocalPolicyPtr = std::unique_ptr<LocalPolicy>;

enum class AlgorithmKind { searcher, local_policy, ideal_pursuer };
const char* kind_name(AlgorithmKind kind);  // "searcher", "local policy", "ideal pursuer"

// A plugin's identity: what a run's provenance records of it.
struct PluginId {
  std::string name;
  std::string version;
  std::string sha256;  // of the shared library's file
  bool empty() const { return name.empty(); }
};

struct AlgorithmInfo {
  std::string name;
  std::string description;
  AlgorithmKind kind = AlgorithmKind::searcher;
  std::vector<ParamSpec> params;
  std::function<OptimizerPtr(const Params&)> make_searcher;   // kind searcher
  std::function<LocalPolicyPtr(const Params&)> make_policy;   // the other kinds
  // The plugin that registered it (empty for the shipped ones), stored with every run.
  PluginId plugin;
  std::string origin() const;  // "swarmbench", or "plugin NAME VERSION"
};

namespace registry_detail {
// A factory of T (a Base) built from its settings struct S; S's `name`, if it has one,
// is set to the registered name.
template <class Base, class T, class S>
std::function<std::unique_ptr<Base>(const Params&)> factory(const ParamDeclaration<S>& params, S defaults) {
  return [params, defaults](const Params& p) -> std::unique_ptr<Base> {
    S s = params.build(p, defaults);
    if constexpr (requires { s.name = p.algorithm(); }) s.name = p.algorithm();
    return std::make_unique<T>(std::move(s));
  };
}
}  // namespace registry_detail

// A searcher whose class Opt is constructed from its settings struct S.
template <class Opt, class S>
AlgorithmInfo searcher(std::string name, std::string description, const ParamDeclaration<S>& params,
                       S defaults = S{}) {
  AlgorithmInfo info{std::move(name), std::move(description), AlgorithmKind::searcher, params.specs(defaults), {}, {}, {}};
  info.make_searcher = registry_detail::factory<Optimizer, Opt>(params, std::move(defaults));
  return info;
}

// A local policy constructed from its settings struct S (see searcher()).
template <class P, class S>
AlgorithmInfo policy(std::string name, std::string description, const ParamDeclaration<S>& params,
                     S defaults = S{}, AlgorithmKind kind = AlgorithmKind::local_policy) {
  AlgorithmInfo info{std::move(name), std::move(description), kind, params.specs(defaults), {}, {}, {}};
  info.make_policy = registry_detail::factory<LocalPolicy, P>(params, std::move(defaults));
  return info;
}

// Every registered algorithm: the shipped ones, then plugins' in registration order.
// References stay valid as algorithms are added.
const std::deque<AlgorithmInfo>& algorithms();
// Adds an algorithm; throws Error when its name is taken (naming who took it), is not
// 1-60 letters, digits, '-', '_' or '.', or its factory does not match its kind.
void register_algorithm(AlgorithmInfo info);
// Throws Error("--algorithm: unknown 'x'; did you mean 'y'? known: ...").
const AlgorithmInfo& find_algorithm(const std::string& name);
// Validates the parameters (see Params) and builds the planner; throws Error when the
// algorithm is of the other kind.
OptimizerPtr make_optimizer(const std::string& name, const ParamValues& params = {});
LocalPolicyPtr make_policy(const std::string& name, const ParamValues& params = {});
// Builds the algorithm with `params` (either kind) and, for a searcher, checks its
// settings against the smallest per-call budget it will get; throws Error.
void check_algorithm(const std::string& name, const ParamValues& params, std::size_t budget);
// Every parameter of the algorithm, the given values validated and the rest defaulted.
ParamValues resolved_params(const std::string& name, const ParamValues& params);
// A --param's or spec's text for one of the algorithm's parameters, as its number.
double param_value(const std::string& algorithm, const std::string& name, const std::string& text);

}  // namespace swarmbench
