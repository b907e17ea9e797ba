#include "core/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"

namespace swarmbench {

AtomicFile::AtomicFile(std::filesystem::path target, std::string field)
    : target_(std::move(target)), field_(std::move(field)) {
  if (std::filesystem::is_directory(target_)) {
    throw Error(fmt::format("{}: cannot write {}: it is a directory", field_, target_.string()));
  }
  temporary_ = target_;
  temporary_ += ".partial";
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    throw Error(fmt::format("{}: cannot write {}: {}", field_, target_.string(),
                            std::strerror(errno)));
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  std::error_code ec;
  if (ok) std::filesystem::rename(temporary_, target_, ec);
  if (!ok || ec) {
    std::filesystem::remove(temporary_, ec);
    throw Error(fmt::format("{}: cannot write {}: {}", field_, target_.string(),
                            ok ? ec.message() : "write failed"));
  }
  committed_ = true;
}

}  // namespace swarmbench
