#include "core/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmbench {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(fs::path target, std::string field, const std::vector<fs::path>& inputs)
    : target_(std::move(target)), field_(std::move(field)) {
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
    out_.open(target_, std::ios::binary);  // a device or a pipe: write through
  } else {
    std::error_code link_ec;
    if (fs::is_symlink(fs::symlink_status(target_, link_ec)) && fs::exists(status)) {
      final_ = fs::canonical(target_, link_ec);
      if (link_ec) final_ = target_;
    }
    temporary_ = final_;
    temporary_ += ".partial";
    out_.open(temporary_, std::ios::binary | std::ios::trunc);
  }
  if (!out_) {
    throw Error(fmt::format("{}: cannot write {}: {}", field_, target_.string(), std::strerror(errno)));
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !temporary_.empty()) {
    out_.close();
    std::error_code ignored;
    fs::remove(temporary_, ignored);
  }
}

void AtomicFile::commit() {
  out_.flush();
  const int write_errno = errno;
  const bool ok = static_cast<bool>(out_);
  out_.close();
  std::error_code ec;
  if (ok && !temporary_.empty()) fs::rename(temporary_, final_, ec);
  if (!ok || ec) {
    if (!temporary_.empty()) fs::remove(temporary_, ec);
    throw Error(fmt::format("{}: cannot write {}: {}", field_, target_.string(),
                            ok ? ec.message() : std::strerror(write_errno)));
  }
  committed_ = true;
}

}  // namespace swarmbench
