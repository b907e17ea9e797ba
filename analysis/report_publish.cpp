#include "analysis/report_publish.hpp"

#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmbench {

namespace fs = std::filesystem;

namespace {

void rename_or_throw(const fs::path& from, const fs::path& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    throw Error(fmt::format("--output: cannot move {} to {}: {}", from.string(), to.string(), std::strerror(errno)));
  }
}

// Whether `inner` is `outer` or lies inside it, by their paths with links resolved.
bool inside(const fs::path& inner, const fs::path& outer) {
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(inner, ec);
  const fs::path b = fs::weakly_canonical(outer, ec);
  if (ec) return false;
  auto [end_b, end_a] = std::mismatch(b.begin(), b.end(), a.begin(), a.end());
  return end_b == b.end();
}

// Refuses, before anything moves, what would make the publishing fail half-way or destroy an input.
void check_entry(const fs::path& staged, const fs::path& target, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  const fs::file_status there = fs::symlink_status(target, ec);
  if (!fs::exists(there)) return;
  const bool folder = fs::is_directory(fs::symlink_status(staged, ec));
  const bool folder_there = fs::is_directory(fs::status(target, ec));
  if (folder && !folder_there) {
    throw Error(fmt::format("--output: {} is not a folder; the report puts a folder there", target.string()));
  }
  if (!folder && folder_there) {
    throw Error(fmt::format("--output: {} is a directory; the report puts a file there", target.string()));
  }
  for (const fs::path& in : inputs) {
    if (fs::equivalent(target, in, ec) || (folder && inside(in, target))) {
      throw Error(fmt::format("--output: {} holds {}, an input of the report; refusing to replace it",
                              target.string(), in.string()));
    }
  }
}

}  // namespace

std::vector<fs::path> publish_staged(const fs::path& stage, const fs::path& dir, const std::vector<fs::path>& inputs,
                                     const RenameStep& rename) {
  const RenameStep& move = rename ? rename : RenameStep(rename_or_throw);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(stage)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  for (const std::string& n : names) check_entry(stage / n, dir / n, inputs);

  std::string aside_name = (dir / ".swarmbench-replaced-XXXXXX").string();
  if (::mkdtemp(aside_name.data()) == nullptr) {
    throw Error(fmt::format("--output: cannot write in {}: {}", dir.string(), std::strerror(errno)));
  }
  const fs::path aside = aside_name;
  std::vector<std::pair<fs::path, fs::path>> done;  // every rename made, to undo in reverse
  std::vector<fs::path> out;
  try {
    for (const std::string& n : names) {
      std::error_code ec;
      if (fs::exists(fs::symlink_status(dir / n, ec))) {
        move(dir / n, aside / n);
        done.emplace_back(dir / n, aside / n);
      }
      move(stage / n, dir / n);
      done.emplace_back(stage / n, dir / n);
      out.push_back(dir / n);
    }
  } catch (...) {
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      std::rename(it->second.c_str(), it->first.c_str());  // the reverse of a rename that worked
    }
    std::error_code ec;
    fs::remove(aside, ec);  // only if empty: what could not be put back stays there
    throw;
  }
  std::error_code ec;
  fs::remove_all(aside, ec);
  return out;
}

}  // namespace swarmbench
