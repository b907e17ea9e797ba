#include "analysis/gnuplot.hpp"

#include <spawn.h>
#include <stdlib.h>
#include <unistd.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

extern char** environ;

namespace swarmbench {
namespace {

namespace fs = std::filesystem;

// Runs `gnuplot script` in `dir`; the script writes NAME.svg and NAME.png there.
// gnuplot's messages are kept aside and shown only when it fails: its warnings about
// an empty range or a crowded key are not the user's business otherwise.
void run_gnuplot(const fs::path& dir, const std::string& script) {
  char log_name[] = "/tmp/swarmbench-gnuplot-XXXXXX";
  const int log = mkstemp(log_name);
  if (log < 0) throw Error(fmt::format("report: cannot make a temporary file for gnuplot: {}", std::strerror(errno)));
  unlink(log_name);
  std::vector<std::string> args{"gnuplot", script};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_adddup2(&actions, log, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    close(log);
    if (rc == ENOENT) throw Error("report: gnuplot not found; install Debian's gnuplot-nox (scripts/install-deps)");
    throw Error(fmt::format("report: cannot start gnuplot: {}", std::strerror(rc)));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::string messages;
  char buffer[4096];
  lseek(log, 0, SEEK_SET);
  for (ssize_t got; (got = read(log, buffer, sizeof buffer)) > 0 && messages.size() < 65536;) {
    messages.append(buffer, static_cast<std::size_t>(got));
  }
  close(log);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    while (!messages.empty() && (messages.back() == '\n' || messages.back() == ' ')) messages.pop_back();
    const std::size_t last = messages.rfind('\n');
    throw Error(fmt::format("report: gnuplot failed on {}: {}", (dir / script).string(),
                            last == std::string::npos ? messages : messages.substr(last + 1)));
  }
}

}  // namespace

void FigureWriter::write(const std::string& name, const std::string& text) const {
  AtomicFile f(dir / name, "--output", inputs);
  f.stream() << text;
  f.commit();
  files.push_back((dir / name).string());
}

void FigureWriter::draw(const Figure& figure) const {
  const std::string& stem = figure.file.stem;
  write(stem + ".gp", figure.script);
  run_gnuplot(dir, stem + ".gp");
  files.push_back((dir / (stem + ".svg")).string());
  files.push_back((dir / (stem + ".png")).string());
}

std::string gp_quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string gp_joined(const std::vector<std::string>& plots) {
  std::string out;
  for (std::size_t i = 0; i < plots.size(); ++i) out += (i ? ", \\\n     " : "") + plots[i];
  return out;
}

std::string gp_terminals(const std::string& stem, const std::string& plot) {
  return fmt::format(
      "set terminal svg size 720,450 dynamic noenhanced font 'sans,12' background '#ffffff'\nset output '{0}.svg'\n{1}\n"
      "set terminal pngcairo size 1080,675 noenhanced font 'sans,13'\nset output '{0}.png'\nreplot\n",
      stem, plot);
}

std::string file_safe(const std::string& label) {
  std::string out;
  for (const char c : label) {
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' ? c : '_';
  }
  return out;
}

}  // namespace swarmbench
