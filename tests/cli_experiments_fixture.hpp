#pragma once
// A scratch folder with a small spec (20 short tasks), and helpers that read a results
// database while a run writes it and signal that run mid-way.
#include <signal.h>
#include <spawn.h>

#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "cli_fixture.hpp"
#include "experiments/sqlite.hpp"

extern char** environ;

namespace {

using swarmbench::sql::Database;
using swarmbench::sql::Statement;

// 2 conditions x 2 algorithms x 5 runs = 20 short tasks.
const char* spec_text = R"(name = "killable"
runs = 5
master_seed = 11
[world]
robots = 4
obstacles = [4, 8]
horizon = 60
[[algorithms]]
name = "random"
[[algorithms]]
name = "pso"
params = { particles = 16 }
)";
constexpr int tasks = 20;

class CliExperiments : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    std::ofstream(path("spec.toml")) << spec_text;
  }

  // Every regular file under the scratch folder, by path, with its bytes.
  std::map<std::string, std::string> snapshot() const {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) {
      if (e.is_regular_file() && !e.is_symlink()) files[e.path().string()] = slurp(e.path());
    }
    return files;
  }

  // A complete run of spec.toml into `name`; its path.
  std::string complete_db(const std::string& name = "r.db") const {
    const std::string db = path(name).string();
    EXPECT_EQ(run("run " + path("spec.toml").string() + " --db " + db + " --quiet").code, 0);
    return db;
  }

  // Raw SQL on a database, for tampering in tests.
  void execute(const std::string& db, const std::string& sql) const {
    Database d(db, Database::Mode::read_write_create);
    d.exec(sql);
  }

  static bool one_error_line(const std::string& err) {
    return std::count(err.begin(), err.end(), '\n') == 1 && err.rfind("swarmbench: error: ", 0) == 0;
  }

  // Rows of `runs` (-1 while the database cannot be read yet).
  int stored(const std::string& db) const {
    try {
      Database d(db, Database::Mode::read_only);
      Statement q(d, "SELECT count(*), count(DISTINCT task_id) FROM runs");
      q.step();
      EXPECT_EQ(q.integer(0), q.integer(1)) << "a task stored twice";
      return static_cast<int>(q.integer(0));
    } catch (const std::exception&) {
      return -1;
    }
  }

  // The deterministic columns of every run and step.
  static std::string results(const std::string& db) {
    Database d(db, Database::Mode::read_only);
    Statement q(d,
                "SELECT task_id, tpd, autd, success, captured, steps, collisions_obstacle, collisions_robot, "
                "min_clearance_obstacle, min_clearance_robot, path_length, ideal_path_length, evaluations FROM runs "
                "ORDER BY task_id");
    std::string out;
    while (q.step()) {
      for (int c = 0; c < q.columns(); ++c) out += fmt::format("{} ", q.real(c));
      out += '\n';
    }
    Statement s(d, "SELECT task_id, t, utd, evaluations, screen_calls FROM steps ORDER BY task_id, t");
    while (s.step()) out += fmt::format("{} {} {} {} {}\n", s.integer(0), s.integer(1), s.real(2), s.integer(3), s.integer(4));
    Statement r(d, "SELECT task_id, robot, path_length, ideal_path_length, capture_step, collisions_box_blocked, "
                   "collisions_box_swept, collisions_robot, collisions_wall FROM robots ORDER BY task_id, robot");
    while (r.step()) {
      for (int c = 0; c < r.columns(); ++c) out += fmt::format("{} ", r.real(c));
      out += '\n';
    }
    return out;
  }

  // Starts `swarmbench run spec --db db --threads 2` and sends `sig` once `target`
  // runs are stored. Returns the rows stored when the process ended (tasks if the run
  // finished first); `status` gets its wait status.
  int run_and_signal(const std::string& spec, const std::string& db, int target, int sig, int& status) const {
    return run_and_signal_when(spec, db, [&](int rows) { return rows >= target; }, sig, status);
  }

  // The same, with the moment chosen by `when(rows stored)`.
  int run_and_signal_when(const std::string& spec, const std::string& db, const std::function<bool(int)>& when, int sig,
                          int& status) const {
    const pid_t pid = start_run(spec, db);
    bool sent = false;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (!sent && when(stored(db))) {
        kill(pid, sig);
        sent = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    signalled_stderr = slurp(path("signalled.stderr"));
    fs::remove(path("signalled.stderr"));
    return stored(db);
  }

  // Starts `swarmbench run spec --db db --threads 2 --quiet`, its stderr into a file.
  pid_t start_run(const std::string& spec, const std::string& db) const {
    const std::string bin = SWARMBENCH_BIN;
    std::vector<std::string> args{bin, "run", spec, "--db", db, "--threads", "2", "--quiet"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    const std::string err = path("signalled.stderr").string();
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    EXPECT_EQ(posix_spawn(&pid, bin.c_str(), &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    return pid;
  }

  mutable std::string signalled_stderr;  // what the last signalled run printed on stderr

  int run_and_kill(const std::string& db, int target) const {
    int status = 0;
    return run_and_signal(path("spec.toml").string(), db, target, SIGKILL, status);
  }
};


}  // namespace
