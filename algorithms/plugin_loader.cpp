#include "algorithms/plugin_loader.hpp"

#include <dlfcn.h>
#include <openssl/evp.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "algorithms/plugin.hpp"
#include "core/error.hpp"

namespace swarmbench {
namespace {

// Throws Error("--plugin: <before><path><after>"), the path as the bad value, so that a
// spec that loads the plugin can name its own field instead of --plugin.
[[noreturn]] void refuse(const std::string& path, const std::string& before, const std::string& after) {
  throw Error(BadValue{"--plugin", path, "", literal_text(before) + "{value}" + literal_text(after)});
}

std::deque<LoadedPlugin>& plugins() {
  static std::deque<LoadedPlugin> all;
  return all;
}

PluginEntry entry_of(const std::string& path) {
  // RTLD_LOCAL: a plugin's own symbols stay its own; ours it finds in the libraries
  // already loaded. Never closed (see the header). An absolute path, so that a bare file
  // name means the file here, not a search of the library path.
  const std::string file = std::filesystem::absolute(path).string();
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const std::string why = dlerror();
    const bool symbols = why.find("undefined symbol") != std::string::npos;
    refuse(path, "cannot load ",
           ": " + why + (symbols ? " (built against another swarmbench or C++ ABI? rebuild it against this one)" : ""));
  }
  void* entry = dlsym(handle, plugin_entry_name);
  if (entry == nullptr) {
    refuse(path, "", fmt::format(" is not a swarmbench plugin (no {}; see SWARMBENCH_PLUGIN in algorithms/plugin.hpp)",
                                 plugin_entry_name));
  }
  return reinterpret_cast<PluginEntry>(entry);
}

}  // namespace

std::string file_sha256(const std::string& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error) && !std::filesystem::is_regular_file(path, error)) {
    refuse(path, "", " is not a file; give the plugin's shared library (.so)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) refuse(path, "cannot read ", std::string(": ") + std::strerror(errno));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1) {
    refuse(path, "cannot hash ", "");
  }
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

const LoadedPlugin& load_plugin(const std::string& path) {
  const std::string sha = file_sha256(path);
  for (const LoadedPlugin& p : plugins()) {
    if (p.id.sha256 == sha) return p;
  }
  const PluginEntry entry = entry_of(path);
  PluginRegistrar registrar;
  const char* name = "";
  const char* version = "";
  const char* abi = "";
  const char* error = "";
  const int code = entry(SWARMBENCH_PLUGIN_ABI, &registrar, &name, &version, &abi, &error);
  if (code == 1) {
    refuse(path, "",
           fmt::format(" (plugin {} {}) was built for another swarmbench or C++ ABI: \"{}\"; this is \"{}\"; rebuild it "
                       "against this swarmbench",
                       name, version, abi, SWARMBENCH_PLUGIN_ABI));
  }
  if (code != 0) refuse(path, "", fmt::format(" (plugin {} {}) failed to register: {}", name, version, error));
  for (const LoadedPlugin& p : plugins()) {
    if (p.id.name == name) {
      refuse(path, "",
             fmt::format(": plugin '{}' is already loaded from {}, another build (sha256 {} there, {} here)", name, p.path,
                         p.id.sha256, sha));
    }
  }
  LoadedPlugin loaded{path, PluginId{name, version, sha}, {}};
  // All or none: every name is checked before the first is registered.
  for (AlgorithmInfo& info : registrar.added()) {
    info.plugin = loaded.id;
    for (const AlgorithmInfo& other : registrar.added()) {
      if (&other != &info && other.name == info.name) {
        refuse(path, "", fmt::format(": registers algorithm '{}' twice", info.name));
      }
    }
    for (const AlgorithmInfo& a : algorithms()) {
      if (a.name == info.name) {
        refuse(path, "", fmt::format(": algorithm '{}' is already registered (by {})", info.name, a.origin()));
      }
    }
  }
  for (AlgorithmInfo& info : registrar.added()) {
    loaded.algorithms.push_back(info.name);
    register_algorithm(std::move(info));
  }
  plugins().push_back(std::move(loaded));
  return plugins().back();
}

const std::deque<LoadedPlugin>& loaded_plugins() { return plugins(); }

}  // namespace swarmbench
