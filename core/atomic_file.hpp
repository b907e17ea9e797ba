#pragma once
// Writes an output file all at once or not at all.
//
// What happens depends on what the target is:
// - a regular file, or a path that does not exist yet: the text goes to a temporary
//   beside it, which replaces the target only on commit(); a writer destroyed before
//   commit() removes its temporary, so a failed run leaves no partial output;
// - a symbolic link: the same, applied to the file it points to (the link stays);
// - a device, FIFO or socket (/dev/stdout, a pipe, /dev/null): written through, since it
//   cannot be replaced; a write error still fails commit(), naming the target;
// - a directory: refused.
// The constructor opens the output, so an unwritable path fails before any work, and
// refuses a target that is the same file (by device and inode, whatever the name) as
// one of `inputs`, such as the results database the output is made from.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace swarmbench {

class AtomicFile {
 public:
  // Throws Error("<field>: cannot write <path>: <reason>").
  AtomicFile(std::filesystem::path target, std::string field, const std::vector<std::filesystem::path>& inputs = {});
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();

 private:
  std::filesystem::path target_;     // as given, for messages
  std::filesystem::path final_;      // the file replaced on commit (a link resolved)
  std::filesystem::path temporary_;  // empty when writing through
  std::string field_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace swarmbench
