#include "algorithms/registry.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include <fmt/format.h>

#include "algorithms/aco.hpp"
#include "algorithms/baselines.hpp"
#include "algorithms/es.hpp"
#include "algorithms/hbmo.hpp"
#include "algorithms/orca.hpp"
#include "algorithms/pagmo_roster.hpp"
#include "algorithms/pso.hpp"
#include "core/error.hpp"

namespace swarmbench {
namespace {

std::deque<AlgorithmInfo>& registry() {
  static std::deque<AlgorithmInfo> all = [] {
    // One line per algorithm.
    std::deque<AlgorithmInfo> shipped{
        hbmo_info(/*tabu=*/true),  hbmo_info(/*tabu=*/false),
        aco_info(/*tabu=*/false),  aco_info(/*tabu=*/true),
        pso_info(/*tabu=*/false),  pso_info(/*tabu=*/true),
        es_info(/*tabu=*/false),   es_info(/*tabu=*/true),
        random_info(/*tabu=*/false), random_info(/*tabu=*/true),
        greedy_info(),
        oracle_info(),
        orca_info(),
    };
    for (AlgorithmInfo& info : pagmo_roster()) shipped.push_back(std::move(info));  // pagmo-*: pagmo2's algorithms
    return shipped;
  }();
  return all;
}

void check_registration(const AlgorithmInfo& info) {
  const auto ok = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'; };
  if (info.name.empty() || info.name.size() > 60 || !std::all_of(info.name.begin(), info.name.end(), ok)) {
    throw Error(fmt::format("{}: algorithm name '{}' is not allowed; allowed 1 to 60 letters, digits, '-', '_' or '.'",
                            info.origin(), info.name));
  }
  const bool searches = info.kind == AlgorithmKind::searcher;
  if (searches ? !info.make_searcher : !info.make_policy) {
    throw Error(fmt::format("{}: algorithm '{}' is a {} but has no {} factory", info.origin(), info.name,
                            kind_name(info.kind), searches ? "make_searcher" : "make_policy"));
  }
  std::set<std::string> names;
  for (const ParamSpec& p : info.params) {
    if (!names.insert(p.name).second) {
      throw Error(fmt::format("{}: algorithm '{}' declares parameter '{}' twice", info.origin(), info.name, p.name));
    }
    if (!p.admits(p.default_value)) {
      throw Error(BadValue{info.name + "." + p.name, fmt::format("{}", p.default_value), p.range_text(),
                           "default {value} is out of range; allowed {allowed}"})
          .at(info.origin());
    }
  }
}

}  // namespace

const char* kind_name(AlgorithmKind kind) {
  switch (kind) {
    case AlgorithmKind::searcher: return "searcher";
    case AlgorithmKind::local_policy: return "local policy";
    case AlgorithmKind::ideal_pursuer: return "ideal pursuer";
  }
  return "?";
}

std::string AlgorithmInfo::origin() const {
  return plugin.empty() ? "swarmbench" : fmt::format("plugin {} {}", plugin.name, plugin.version);
}

const std::deque<AlgorithmInfo>& algorithms() { return registry(); }

void register_algorithm(AlgorithmInfo info) {
  check_registration(info);
  for (const AlgorithmInfo& a : registry()) {
    if (a.name == info.name) {
      throw Error(fmt::format("{}: algorithm '{}' is already registered (by {})", info.origin(), info.name, a.origin()));
    }
  }
  registry().push_back(std::move(info));
}

const AlgorithmInfo& find_algorithm(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& a : algorithms()) {
    if (a.name == name) return a;
    names.push_back(a.name);
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw Error(fmt::format("--algorithm: unknown '{}'; did you mean '{}'? known: {}", name,
                          closest_name(name, names), known));
}

ParamValues resolved_params(const std::string& name, const ParamValues& params) {
  const AlgorithmInfo& info = find_algorithm(name);
  return Params(info.name, info.params, params).values();
}

double param_value(const std::string& algorithm, const std::string& name, const std::string& text) {
  const AlgorithmInfo& info = find_algorithm(algorithm);
  return find_param(info.name, info.params, name).parse(info.name, text);
}

OptimizerPtr make_optimizer(const std::string& name, const ParamValues& params) {
  const AlgorithmInfo& info = find_algorithm(name);
  if (info.kind != AlgorithmKind::searcher) {
    throw Error(fmt::format("--algorithm: '{}' is a {}, which plans without searching F", name, kind_name(info.kind)));
  }
  return info.make_searcher(Params(info.name, info.params, params));
}

void check_algorithm(const std::string& name, const ParamValues& params, std::size_t budget) {
  if (find_algorithm(name).kind == AlgorithmKind::searcher) {
    make_optimizer(name, params)->check_budget(budget);
  } else {
    make_policy(name, params);
  }
}

LocalPolicyPtr make_policy(const std::string& name, const ParamValues& params) {
  const AlgorithmInfo& info = find_algorithm(name);
  if (info.kind == AlgorithmKind::searcher) {
    throw Error(fmt::format("--algorithm: '{}' is a searcher, not a local policy", name));
  }
  return info.make_policy(Params(info.name, info.params, params));
}

}  // namespace swarmbench
