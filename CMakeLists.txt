cmake_minimum_required(VERSION 3.25)
project(swarmbench VERSION 0.1.0 DESCRIPTION "Swarm metaheuristics benchmarked on team-robot motion planning" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Unity builds: a few source files per compiler run, so headers (CLI11, GoogleTest,
# Eigen, fmt) and their template instantiations are compiled once per batch, not once
# per file. Halves the clean build that CI runs twice; -DCMAKE_UNITY_BUILD=OFF for
# one file per run while editing.
set(CMAKE_UNITY_BUILD ON CACHE BOOL "Compile sources in batches")
set(CMAKE_UNITY_BUILD_BATCH_SIZE 6 CACHE STRING "Sources per unity batch")

option(SWARMBENCH_WERROR "Treat compiler warnings as errors" OFF)
option(SWARMBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWARMBENCH_BUILD_TESTS "Build the test suite" ON)
option(SWARMBENCH_BUILD_BENCH "Build the measurements in bench/ (the sanitizer preset leaves them out)" ON)
option(SWARMBENCH_MPI "Build the distributed runner (--mpi) when MPI is found" ON)
# The sanitizer preset builds the fuzzer too, so CI compiles the sanitized code once.
option(SWARMBENCH_FUZZ "Also build the libFuzzer targets (clang, with SWARMBENCH_SANITIZE)" OFF)
# Shared libraries, so that the CLI and the plugins it loads share one registry and one
# copy of the core (docs/extending.md).
option(SWARMBENCH_SHARED "Build the libraries as shared libraries" ON)
option(SWARMBENCH_PYTHON "Build the Python module when python3-dev and pybind11-dev are present" ON)
if(SWARMBENCH_SHARED)
  set(BUILD_SHARED_LIBS ON)
endif()
if(SWARMBENCH_FUZZ AND NOT (SWARMBENCH_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang"))
  message(FATAL_ERROR "SWARMBENCH_FUZZ needs SWARMBENCH_SANITIZE and clang (the asan preset)")
endif()
include(GNUInstallDirs)

include(cmake/embed.cmake)

# Every dependency comes from Debian's packages (see scripts/install-deps).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
# toml++ as Debian ships it (a compiled library), or header-only with the fuzzer so the
# TOML parser is instrumented too.
add_library(swarmbench_toml INTERFACE)
if(SWARMBENCH_FUZZ)
  get_target_property(TOML_INCLUDE tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(swarmbench_toml SYSTEM INTERFACE ${TOML_INCLUDE})
  target_compile_definitions(swarmbench_toml INTERFACE TOML_HEADER_ONLY=1)
  # Without its assertions, as Debian builds it: toml++ 3.3 asserts a key's first
  # character before it checks it (`[%x]`, fuzz/regressions), then refuses it cleanly.
  target_compile_options(swarmbench_toml INTERFACE "-DTOML_ASSERT(expr)=static_assert(true)")
else()
  target_link_libraries(swarmbench_toml INTERFACE tomlplusplus::tomlplusplus)
endif()
find_package(TBB REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(cereal REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only parts: Boost.Random's ziggurat, Boost.Math
# SLEEF (libsleef-dev): Debian 12 ships no CMake package file for it.
find_path(SLEEF_INCLUDE_DIR sleef.h REQUIRED)
find_library(SLEEF_LIBRARY sleef REQUIRED)
add_library(swarmbench_sleef INTERFACE)
target_include_directories(swarmbench_sleef SYSTEM INTERFACE ${SLEEF_INCLUDE_DIR})
target_link_libraries(swarmbench_sleef INTERFACE ${SLEEF_LIBRARY})

add_library(swarmbench_options INTERFACE)
target_compile_options(swarmbench_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual -Wcast-align
  # Calls within a shared library bind directly (and inline), as in a static build.
  -fno-semantic-interposition)
if(SWARMBENCH_WERROR)
  target_compile_options(swarmbench_options INTERFACE -Werror)
endif()
# UBSan with float-cast-overflow, which GCC's `undefined` leaves out (a double beyond
# int's range cast to int is undefined behaviour, and specs are full of doubles).
set(swarmbench_ubsan undefined,float-cast-overflow)
if(SWARMBENCH_SANITIZE)
  target_compile_options(swarmbench_options INTERFACE
    -fsanitize=address,${swarmbench_ubsan} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(swarmbench_options INTERFACE -fsanitize=address,${swarmbench_ubsan})
endif()
# Under ASan, Eigen switches from malloc to its own aligned allocator, while libpagmo's
# Eigen (cmaes and xnes hold Eigen members, built and freed on both sides) uses malloc:
# each side would free the other's memory wrongly. ASan's malloc is 16-byte aligned,
# all Eigen needs without AVX, so both sides use malloc.
if(SWARMBENCH_SANITIZE)
  target_compile_definitions(swarmbench_options INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# Provenance stamped into every run record: version, commit, compiler, build type.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE SWARMBENCH_GIT_DESCRIBE
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SWARMBENCH_GIT_DESCRIBE)
  set(SWARMBENCH_GIT_DESCRIBE "unknown")
endif()
configure_file(core/version.hpp.in ${CMAKE_BINARY_DIR}/generated/swarmbench/version.hpp @ONLY)

if(SWARMBENCH_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(core)
add_subdirectory(scenarios)
add_subdirectory(algorithms)
add_subdirectory(analysis)
add_subdirectory(experiments)
if(SWARMBENCH_FUZZ)
  # Coverage for the fuzzer where the spec path runs (TOML, specs, scenarios), not in the
  # core and the algorithms, where the sanitized tests spend their time.
  foreach(lib swarmbench_scenarios swarmbench_experiments)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  add_subdirectory(fuzz)
endif()
add_subdirectory(cli)
if(SWARMBENCH_PYTHON AND NOT SWARMBENCH_SANITIZE)  # a sanitized module would need libasan preloaded into python3
  add_subdirectory(python)
endif()
if(SWARMBENCH_BUILD_TESTS OR SWARMBENCH_BUILD_BENCH)
  add_subdirectory(tests/reference)
endif()
if(SWARMBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(SWARMBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()

include(cmake/install.cmake)
