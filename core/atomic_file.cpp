#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <random>
#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmbench {

namespace fs = std::filesystem;

FdBuffer::FdBuffer() : buffer_(1 << 16) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }

bool FdBuffer::write_all(const char* s, std::size_t n) {
  if (error_ != 0) return false;
  while (n > 0) {
    const ssize_t wrote = ::write(fd_, s, n);
    if (wrote < 0 && errno == EINTR) continue;
    if (wrote <= 0) {
      error_ = wrote < 0 ? errno : EIO;
      return false;
    }
    s += wrote;
    n -= static_cast<std::size_t>(wrote);
  }
  return true;
}

bool FdBuffer::drain() {
  const bool ok = write_all(pbase(), static_cast<std::size_t>(pptr() - pbase()));
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return ok;
}

FdBuffer::int_type FdBuffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  *pptr() = traits_type::to_char_type(c);
  pbump(1);
  return c;
}

int FdBuffer::sync() { return drain() ? 0 : -1; }

std::streamsize FdBuffer::xsputn(const char* s, std::streamsize n) {
  const auto count = static_cast<std::size_t>(n);
  if (count <= static_cast<std::size_t>(epptr() - pptr())) {
    std::memcpy(pptr(), s, count);
    pbump(static_cast<int>(n));
    return n;
  }
  // Larger than the room left: the buffer, then the text itself.
  if (!drain() || !write_all(s, count)) return 0;
  return n;
}

namespace {

// ".<name>.<12 random letters>": hidden, and never a name a user would pick.
std::string temporary_name(const fs::path& final) {
  static constexpr char letters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  thread_local std::mt19937_64 generator{std::random_device{}() ^ (static_cast<std::uint64_t>(::getpid()) << 32)};
  std::string name(1, '.');  // appended, not "." + ...: GCC 12 warns falsely on that (bug 105651)
  name.append(final.filename().string()).push_back('.');
  for (int i = 0; i < 12; ++i) name.push_back(letters[generator() % (sizeof letters - 1)]);
  return name;
}

}  // namespace

AtomicFile::AtomicFile(fs::path target, std::string field, const std::vector<fs::path>& inputs)
    : target_(std::move(target)), field_(std::move(field)), out_(&buffer_) {
  std::error_code ec;
  const fs::file_status status = fs::status(target_, ec);  // follows links
  if (fs::is_directory(status)) {
    throw Error(fmt::format("{}: cannot write {}: it is a directory", field_, target_.string()));
  }
  for (const fs::path& input : inputs) {
    // The same file by device and inode; a file that does not exist yet, by its path.
    const bool same = fs::exists(input, ec) ? fs::equivalent(target_, input, ec)
                                            : fs::weakly_canonical(target_, ec) == fs::weakly_canonical(input, ec);
    if (same) {
      throw Error(fmt::format("{}: {} is {}, which this command reads; refusing to overwrite it", field_,
                              target_.string(), input.string()));
    }
  }
  final_ = target_;
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    // A device or a pipe: written through. No O_CREAT: if it went away, nothing is made.
    fd_ = ::open(target_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  } else {
    std::error_code link_ec;
    if (fs::is_symlink(fs::symlink_status(target_, link_ec)) && fs::exists(status)) {
      final_ = fs::canonical(target_, link_ec);
      if (link_ec) final_ = target_;
    }
    // O_EXCL also refuses a link at the name, dangling or not; mode 0666 lets the umask
    // (and a default ACL) decide, as for any new file.
    for (int attempt = 0; attempt < 100; ++attempt) {
      temporary_ = final_.parent_path() / temporary_name(final_);
      fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
      if (fd_ >= 0 || errno != EEXIST) break;
    }
    struct stat st {};
    if (fd_ >= 0 && ::fstat(fd_, &st) == 0) {
      temporary_dev_ = st.st_dev;
      temporary_ino_ = st.st_ino;
    }
    if (fd_ < 0) temporary_.clear();  // nothing of ours to remove
  }
  if (fd_ < 0) {
    throw Error(fmt::format("{}: cannot write {}: {}", field_, target_.string(), std::strerror(errno)));
  }
  buffer_.attach(fd_);
}

// Removes the temporary only if the name still holds the file this process created.
void AtomicFile::discard() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (temporary_.empty()) return;
  struct stat st {};
  if (::lstat(temporary_.c_str(), &st) == 0 && st.st_dev == temporary_dev_ && st.st_ino == temporary_ino_) {
    ::unlink(temporary_.c_str());
  }
  temporary_.clear();
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::check() const {
  if (out_.good() && buffer_.error() == 0) return;
  const int err = buffer_.error();
  throw Error(fmt::format("{}: cannot write {}: {}", field_, target_.string(),
                          err != 0 ? std::strerror(err) : "a write failed"));
}

void AtomicFile::commit() {
  out_.flush();
  try {
    check();
  } catch (...) {
    discard();
    throw;
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0 && !temporary_.empty()) {  // NFS and quotas report late
    const int err = errno;
    discard();
    throw Error(fmt::format("{}: cannot write {}: {}", field_, target_.string(), std::strerror(err)));
  }
  if (!temporary_.empty() && ::rename(temporary_.c_str(), final_.c_str()) != 0) {
    const int err = errno;
    discard();
    throw Error(fmt::format("{}: cannot write {}: {}", field_, target_.string(), std::strerror(err)));
  }
  committed_ = true;
}

}  // namespace swarmbench
