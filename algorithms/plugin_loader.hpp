#pragma once
// Loading plugins (algorithms/plugin.hpp) into this process.
//
// load_plugin() opens the shared library, checks that it was built against this
// swarmbench's ABI, runs its registration block and registers every algorithm it added,
// all or none. Each refusal is one line that names the file: not found, not a plugin,
// another version or ABI, a name already taken, a block that threw. Loading the same
// file twice is a no-op; another file of a plugin already loaded is refused. Plugins are
// never unloaded (their code runs in every optimizer they made). Not thread-safe: load
// at start-up, before any run.
#include <deque>
#include <string>
#include <vector>

#include "algorithms/registry.hpp"

namespace swarmbench {

struct LoadedPlugin {
  std::string path;  // as given
  PluginId id;       // name, version, SHA-256 of the file
  std::vector<std::string> algorithms;
};

const LoadedPlugin& load_plugin(const std::string& path);
const std::deque<LoadedPlugin>& loaded_plugins();

// The file's SHA-256, as 64 hex digits; throws Error when it cannot be read.
std::string file_sha256(const std::string& path);

}  // namespace swarmbench
