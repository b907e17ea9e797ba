#pragma once
// A fresh, empty folder for the running test, named for the test and the process so
// that parallel ctest jobs never share one. The fixture removes it in TearDown.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

inline std::filesystem::path fresh_scratch_dir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    (prefix + info->name() + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}
