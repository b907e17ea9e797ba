#pragma once
// A data file compiled into the binary (see cmake/embed.cmake): its stem and its text.
#include <string_view>

namespace swarmbench {

struct EmbeddedFile {
  std::string_view name;
  std::string_view text;
};

}  // namespace swarmbench
