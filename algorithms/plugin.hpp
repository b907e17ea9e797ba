#pragma once
// Plugins: a shared library that adds algorithms to swarmbench (docs/extending.md).
//
// A plugin defines its optimizers as the shipped ones are defined (a settings struct, a
// ParamDeclaration, a class; algorithms/params.hpp, algorithms/registry.hpp) and
// registers them in one block:
//
//   SWARMBENCH_PLUGIN("custom-de", "1.0") {
//     registrar.add(searcher<De>("de", "DE/rand/1/bin", de_params()));
//   }
//
// The macro defines the plugin's one C-linkage entry point, swarmbench_plugin_v1. The
// host calls it with its ABI string; a plugin built against another swarmbench version
// or C++ library answers with its own and registers nothing, and the host refuses it in
// one line, as it refuses a name already taken. A plugin registers all its algorithms
// or none. Load one with `--plugin PATH` or `plugins = ["PATH"]` in a spec
// (algorithms/plugin_loader.hpp); its name, version and file hash go into the
// provenance of every run of its algorithms.
#include <cstring>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "algorithms/registry.hpp"
#include "swarmbench/version.hpp"

#define SWARMBENCH_PLUGIN_STR2(x) #x
#define SWARMBENCH_PLUGIN_STR(x) SWARMBENCH_PLUGIN_STR2(x)
// What host and plugin must share for C++ types (std::string, std::function, Eigen) to
// pass between them. The first number changes with the layout of swarmbench's own types
// that cross (2: an Error carries its BadValue).
#define SWARMBENCH_PLUGIN_ABI                                                                          \
  "swarmbench-plugin 2; swarmbench " SWARMBENCH_VERSION "; libstdc++ " SWARMBENCH_PLUGIN_STR(__GLIBCXX__) \
  " cxx11-abi " SWARMBENCH_PLUGIN_STR(_GLIBCXX_USE_CXX11_ABI) "; Eigen " SWARMBENCH_PLUGIN_STR(EIGEN_WORLD_VERSION) "." \
  SWARMBENCH_PLUGIN_STR(EIGEN_MAJOR_VERSION) "." SWARMBENCH_PLUGIN_STR(EIGEN_MINOR_VERSION)

namespace swarmbench {

// What a plugin's block adds its algorithms to; the host registers them when the block
// has returned.
class PluginRegistrar {
 public:
  void add(AlgorithmInfo info) { added_.push_back(std::move(info)); }
  std::vector<AlgorithmInfo>& added() { return added_; }

 private:
  std::vector<AlgorithmInfo> added_;
};

// The entry point's signature. Returns 0 when the block ran, 1 on an ABI mismatch
// (nothing run), 2 when the block threw (*error says what).
using PluginEntry = int (*)(const char* host_abi, void* registrar, const char** name, const char** version,
                            const char** abi, const char** error);
inline constexpr const char* plugin_entry_name = "swarmbench_plugin_v1";

}  // namespace swarmbench

#define SWARMBENCH_PLUGIN(NAME, VERSION)                                                                  \
  static void swarmbench_plugin_block(::swarmbench::PluginRegistrar& registrar);                          \
  extern "C" __attribute__((visibility("default"))) int swarmbench_plugin_v1(                             \
      const char* host_abi, void* registrar, const char** name, const char** version, const char** abi,  \
      const char** error) {                                                                                \
    static std::string message;                                                                            \
    *name = NAME;                                                                                          \
    *version = VERSION;                                                                                    \
    *abi = SWARMBENCH_PLUGIN_ABI;                                                                          \
    *error = "";                                                                                           \
    if (std::strcmp(host_abi, SWARMBENCH_PLUGIN_ABI) != 0) return 1;                                      \
    try {                                                                                                  \
      swarmbench_plugin_block(*static_cast<::swarmbench::PluginRegistrar*>(registrar));                   \
    } catch (const std::exception& e) {                                                                    \
      message = e.what();                                                                                  \
      *error = message.c_str();                                                                            \
      return 2;                                                                                            \
    }                                                                                                      \
    return 0;                                                                                              \
  }                                                                                                        \
  static void swarmbench_plugin_block([[maybe_unused]] ::swarmbench::PluginRegistrar& registrar)
