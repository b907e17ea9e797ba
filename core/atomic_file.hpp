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
// The temporary is a new file of this process only (".<name>.<random>" beside the file
// replaced, created with O_EXCL and O_NOFOLLOW): never an existing file, never through a
// link, so no other file can be truncated, replaced or removed through it.
// The constructor opens the output, so an unwritable path fails before any work, and
// refuses a target that is the same file (by device and inode, whatever the name) as
// one of `inputs`, such as the results database the output is made from.
#include <sys/types.h>

#include <filesystem>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

namespace swarmbench {

// An output buffer over a file descriptor that keeps the errno of its first failed write.
class FdBuffer : public std::streambuf {
 public:
  FdBuffer();
  void attach(int fd) { fd_ = fd; }
  int error() const { return error_; }  // 0 while every write succeeded

 protected:
  int_type overflow(int_type c) override;
  int sync() override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;

 private:
  bool drain();
  bool write_all(const char* s, std::size_t n);
  int fd_ = -1;
  int error_ = 0;
  std::vector<char> buffer_;
};

class AtomicFile {
 public:
  // Throws Error("<field>: cannot write <path>: <reason>").
  AtomicFile(std::filesystem::path target, std::string field, const std::vector<std::filesystem::path>& inputs = {});
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Throws the error above, with the write's reason, once a write has failed.
  void check() const;
  void commit();

 private:
  void discard() noexcept;

  std::filesystem::path target_;     // as given, for messages
  std::filesystem::path final_;      // the file replaced on commit (a link resolved)
  std::filesystem::path temporary_;  // empty when writing through
  dev_t temporary_dev_ = 0;          // the temporary's identity: only that file is removed
  ino_t temporary_ino_ = 0;
  std::string field_;
  int fd_ = -1;
  FdBuffer buffer_;
  std::ostream out_;
  bool committed_ = false;
};

}  // namespace swarmbench
