#pragma once
// Moves a staged report into its folder all at once or not at all.
//
// Each entry of the stage (an experiment's folder, index.md, index.html) takes its place
// in DIR with one rename. Whatever an entry replaces is first moved aside, into a hidden
// folder of DIR, and deleted only once every entry is in place; a failure at any step
// moves everything back, so DIR ends either as it was or with the whole new report. An
// experiment's old folder is replaced whole: files of its own in it do not survive.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace swarmbench {

// Renames `from` to `to`, throwing on failure; a parameter so that tests can fail any step.
using RenameStep = std::function<void(const std::filesystem::path& from, const std::filesystem::path& to)>;

// Throws Error("--output: ...") naming the path, before moving anything, when an entry
// would replace a file of the other kind (a folder by a file or a file by a folder), or
// an input (a database at that path or inside that folder). Returns the entries' paths in DIR.
std::vector<std::filesystem::path> publish_staged(const std::filesystem::path& stage, const std::filesystem::path& dir,
                                                  const std::vector<std::filesystem::path>& inputs,
                                                  const RenameStep& rename = {});

}  // namespace swarmbench
