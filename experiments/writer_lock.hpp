#pragma once
// One writer per results database. A second `run` on a database in use refuses at once
// ("in use by another swarmbench, pid N") instead of computing the same tasks twice.
//
// The claim is an open-file-description lock (F_OFD_SETLK) on a byte far beyond any
// that SQLite locks, so readers (`table`, `export`, `replay`) are never blocked, SQLite's
// own locking is untouched, the claim ends with the process (kill -9 included), and it
// holds across machines on file systems with POSIX byte-range locks (NFSv4). A second
// byte at base + 1 + pid says who holds it.
#include <string>

namespace swarmbench {

class WriterLock {
 public:
  // Opens (creating it empty if missing) and claims `path`; throws Error naming the
  // holder's pid when another process holds the claim.
  explicit WriterLock(const std::string& path);
  ~WriterLock();

  // Whether some process holds the claim on `path` now (false if it cannot be read).
  static bool held(const std::string& path);
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace swarmbench
