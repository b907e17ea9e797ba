#include <string>

#include "algorithms/plugin_loader.hpp"
#include "cli/commands.hpp"

namespace swarmbench::cli {

void add_plugin_option(CLI::App* sub) {
  // Loaded as the option is parsed, so that the command's own checks see its algorithms.
  sub->add_option_function<std::string>(
         "--plugin", [](const std::string& path) { load_plugin(path); },
         "Load a plugin's algorithms (a shared library; docs/extending.md), repeatable")
      ->type_name("PATH")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->trigger_on_parse();
}

}  // namespace swarmbench::cli
