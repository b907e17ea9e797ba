#include "experiments/writer_lock.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <thread>
#include <cstring>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmbench {
namespace {

constexpr off_t lock_base = off_t{1} << 62;  // SQLite locks bytes near 2^30 only
constexpr off_t pid_span = off_t{1} << 32;

struct flock write_range(off_t start, off_t length) {
  struct flock l {};
  l.l_type = F_WRLCK;
  l.l_whence = SEEK_SET;
  l.l_start = start;
  l.l_len = length;
  return l;
}

bool set_lock(int fd, off_t start, off_t length) {
  struct flock l = write_range(start, length);
  return fcntl(fd, F_OFD_SETLK, &l) == 0;
}

// The start of another process's lock within [start, start + length), or -1 if none.
off_t other_lock(int fd, off_t start, off_t length) {
  struct flock l = write_range(start, length);
  if (fcntl(fd, F_OFD_GETLK, &l) != 0 || l.l_type == F_UNLCK) return -1;
  return l.l_start;
}

// The pid the holder wrote as the offset of its second lock, or 0 if none is seen.
long holder_pid(int fd) {
  const off_t at = other_lock(fd, lock_base + 1, pid_span);
  return at < 0 ? 0 : static_cast<long>(at - lock_base - 1);
}

}  // namespace

WriterLock::WriterLock(const std::string& path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(fmt::format("--db: cannot write {}: {}", path, std::strerror(errno)));
  if (!set_lock(fd_, lock_base, 1)) {
    const int err = errno;
    long pid = holder_pid(fd_);
    // The holder marks its pid just after it claims the file: give it a moment.
    for (int tries = 0; pid == 0 && tries < 20; ++tries) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      pid = holder_pid(fd_);
    }
    ::close(fd_);
    fd_ = -1;
    if (err == EAGAIN || err == EACCES) {
      throw Error(fmt::format("--db: {} is in use by another swarmbench run{}; wait for it to finish, or use another --db",
                              path, pid > 0 ? fmt::format(" (pid {})", pid) : std::string()));
    }
    throw Error(fmt::format("--db: cannot lock {}: {}", path, std::strerror(err)));
  }
  (void)set_lock(fd_, lock_base + 1 + static_cast<off_t>(::getpid()), 1);  // only informs a contender
}

bool WriterLock::held(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool taken = other_lock(fd, lock_base, 1) >= 0;
  ::close(fd);
  return taken;
}

WriterLock::~WriterLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace swarmbench
