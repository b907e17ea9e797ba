#pragma once
// Writes a file all at once or not at all: the text goes to a temporary file beside
// the target, which replaces the target only on commit(). A writer destroyed before
// commit() removes its temporary, so a failed run leaves no partial output. The
// constructor opens the temporary, so an unwritable path fails before any work.
#include <filesystem>
#include <fstream>
#include <string>

namespace swarmbench {

class AtomicFile {
 public:
  // Throws Error("<field>: cannot write <path>: <reason>").
  AtomicFile(std::filesystem::path target, std::string field);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::string field_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace swarmbench
