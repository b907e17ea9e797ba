// The command line: every subcommand on one CLI11 app, and what an error prints.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "swarmbench/version.hpp"

namespace {

// Everything a command printed must have reached standard output: a full disk or a
// closed file there is an error, not a silent success.
int checked_stdout(int code) {
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0;
  if (flushed && !std::ferror(stdout) && std::cout.good()) return code;
  const int err = errno;
  std::cerr << "swarmbench: error: cannot write standard output: "
            << (err != 0 ? std::strerror(err) : "a write failed (a full disk, or a closed file or pipe)") << '\n';
  return code != 0 ? code : 1;
}

// Under `mpirun ... --mpi` every rank parses the same command line, so a bad one would
// print the same error once per rank: rank 0 alone says it (ranks from the launcher's
// environment, since MPI is not started before the command line is read).
bool quiet_mpi_rank(int argc, char** argv) {
  bool mpi = false;
  for (int i = 1; i < argc; ++i) mpi = mpi || std::strcmp(argv[i], "--mpi") == 0;
  if (!mpi) return false;
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    const char* rank = std::getenv(name);
    if (rank != nullptr && *rank != '\0') return std::strcmp(rank, "0") != 0;
  }
  return false;
}

}  // namespace

namespace swarmbench::cli {

int run_command_line(int argc, char** argv, std::string* error) {
  // A one-line error: to *error when the caller takes it, else to stderr.
  const auto fail = [&](const std::string& line, int code) {
    if (error != nullptr) {
      *error = line;
    } else if (!quiet_mpi_rank(argc, argv)) {
      std::cerr << "swarmbench: " << line << '\n';
    }
    return code;
  };
  CLI::App app{
      "swarmbench: swarm metaheuristics (HBMO-tabu, ACO, PSO, baselines) benchmarked on\n"
      "team-robot motion planning among moving obstacles and moving goals.\n"
      "Protocol: docs/protocol.md. Each command has its own --help."};
  app.set_version_flag("--version", fmt::format("swarmbench {} ({}, {}, {})",
                                                swarmbench::build_info::version,
                                                swarmbench::build_info::git_describe,
                                                swarmbench::build_info::compiler,
                                                swarmbench::build_info::build_type));
  app.require_subcommand(1);
  swarmbench::cli::add_simulate(app);
  swarmbench::cli::add_listings(app);
  int exit_code = 0;
  swarmbench::cli::add_experiments(app, exit_code);
  swarmbench::cli::add_replay(app, exit_code);
  swarmbench::cli::add_check(app, exit_code);
  swarmbench::cli::add_migrate(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return checked_stdout(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return checked_stdout(app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return checked_stdout(app.exit(e));
  } catch (const CLI::ParseError& e) {
    return fail(fmt::format("error: {} (see --help)", e.what()), 2);
  } catch (const swarmbench::Error& e) {
    std::cout.flush();
    std::fflush(stdout);
    return fail(fmt::format("error: {}", e.what()), 1);
  } catch (const std::exception& e) {
    return fail(fmt::format("internal error: {}", e.what()), 3);
  }
  return checked_stdout(exit_code);
}

}  // namespace swarmbench::cli
