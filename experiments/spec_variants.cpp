#include "experiments/spec_variants.hpp"

#include <fmt/format.h>

#include "algorithms/registry.hpp"
#include "core/error.hpp"
#include "experiments/spec_canonical.hpp"

namespace swarmbench::spec_detail {

AlgorithmVariant make_variant(const std::string& algorithm, const Assignment& a) {
  AlgorithmVariant v{algorithm, {}, algorithm};
  for (const auto& [axis, value] : a) {
    v.params[axis->key] = value->number;
    if (axis->values.size() > 1) v.label += fmt::format(" {}={}", axis->key, value->str());
  }
  return v;
}

namespace {

// The registered algorithm that t's `name` names. The registry's own message names the
// CLI flag; a spec's error names the spec key.
const AlgorithmInfo& read_algorithm(const SpecReader& in, const toml::table& t, const std::string& prefix,
                                    const std::vector<std::string>& plugins) {
  const toml::node* nn = t.get("name");
  if (nn == nullptr) in.fail(t.source(), prefix + "name", "missing; a registered algorithm (swarmbench algorithms)");
  if (!nn->is_string()) in.wrong_type(*nn, prefix + "name", "a string, a registered algorithm's name");
  const auto name = nn->value<std::string>();
  for (const auto& a : algorithms()) {
    if (a.name == *name) return a;
  }
  std::vector<std::string> names;
  std::string known;
  for (const auto& a : algorithms()) {
    names.push_back(a.name);
    known += (known.empty() ? "" : ", ") + a.name;
  }
  const std::string hint = plugins.empty() ? "" : "; the spec's plugins are not loaded here: give them with --plugin PATH";
  in.fail(*nn, prefix + "name", fmt::format("unknown algorithm '{}'; did you mean '{}'? known: {}{}", *name,
                                            closest_name(*name, names), known, hint));
}

// t's `params` as axes, in the table's order; a choice's name stands for its index (the
// label keeps the name).
std::vector<Axis> read_params(const SpecReader& in, const toml::table& t, const std::string& algorithm,
                              const std::string& prefix) {
  std::vector<Axis> axes;
  const toml::node* pn = t.get("params");
  if (pn == nullptr) return axes;
  const toml::table* params = pn->as_table();
  if (params == nullptr) in.fail(*pn, prefix + "params", "expected a table of name = value");
  for (const auto& [key, node] : *params) {
    Axis a = in.axis(std::string(key.str()), node, prefix + "params." + std::string(key.str()));
    for (Value& v : a.values) {
      if (!v.is_text) continue;
      try {
        v.number = param_value(algorithm, a.key, v.text);
      } catch (const Error& e) {
        in.fail(node, prefix + "params." + a.key, e.what());
      }
    }
    axes.push_back(std::move(a));
  }
  return axes;
}

// Whether `e` is about the parameter `key` of `algorithm`: a bad value of it, or its name
// unknown (an unknown name's field is the algorithm, its value the name).
bool names_parameter(const Error& e, const std::string& algorithm, const std::string& key) {
  return e.field() == algorithm + "." + key || (e.field() == algorithm && e.value() == key);
}

// Builds and checks every variant of `block`; an error points at the parameter it names.
void validate_variants(const SpecReader& in, const toml::table& t, const AlgorithmInfo& info, const VariantBlock& block,
                       int min_budget, const std::string& prefix) {
  for (std::size_t i = 0; i < block.grid.size(); ++i) {
    const Assignment a = block.grid.point(i);
    try {
      check_algorithm(info.name, make_variant(info.name, a).params, static_cast<std::size_t>(min_budget));
    } catch (const Error& e) {
      toml::source_region where = t.source();
      for (const auto& [axis, value] : a) {
        if (names_parameter(e, info.name, axis->key)) where = axis->where;
      }
      in.fail(where, e.at(prefix.substr(0, prefix.size() - 1)));
    }
  }
}

}  // namespace

std::vector<VariantBlock> read_variants(const SpecReader& in, const toml::table& root, int min_budget,
                                        std::size_t conditions, const std::vector<std::string>& plugins) {
  const toml::node* an = root.get("algorithms");
  const toml::array* list = an != nullptr ? an->as_array() : nullptr;
  if (list == nullptr || list->empty() || !list->is_array_of_tables()) {
    in.fail(an != nullptr ? an->source() : root.source(), "algorithms",
            "missing; give at least one [[algorithms]] table with a name");
  }
  std::vector<VariantBlock> out;
  std::size_t total = 0;
  for (std::size_t k = 0; k < list->size(); ++k) {
    const toml::table& t = *list->get(k)->as_table();
    const std::string prefix = fmt::format("algorithms[{}].", k);
    const AlgorithmInfo& info = read_algorithm(in, t, prefix, plugins);
    std::vector<Axis> axes = read_params(in, t, info.name, prefix);
    const auto zips = t.get("params") != nullptr ? in.zips(t, axes, prefix) : std::vector<std::vector<std::string>>{};
    VariantBlock block{info.name, Grid(std::move(axes), zips), {}, total};
    for (const auto& g : zips) block.zips.push_back(zip_text(g));
    total = block.grid.size() > in.max_tasks() - total ? in.max_tasks() + 1 : total + block.grid.size();
    if (total > in.max_tasks() / conditions) {
      in.fail(t.source(), "spec", fmt::format("more than {} tasks (conditions x variants x runs); at most {}",
                                              in.max_tasks(), in.max_tasks()));
    }
    validate_variants(in, t, info, block, min_budget, prefix);
    out.push_back(std::move(block));
  }
  return out;
}

}  // namespace swarmbench::spec_detail
