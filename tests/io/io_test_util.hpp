// SPDX-License-Identifier: Apache-2.0
// Shared helpers of the io tests: a scratch folder, file writing, error checks, data folders.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "ghpf/error.hpp"

namespace ghpf::io::test {

/// A fresh folder under the system temp dir, removed with everything in it at scope exit.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "ghpf_io_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  /// Names of the entries in the folder, hidden ones included.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_)) {
      names.push_back(e.path().filename().string());
    }
    return names;
  }

 private:
  std::filesystem::path path_;
};

inline void write_bytes(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("test could not write " + path.string());
}

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Runs `call` and checks it throws ghpf::Error with `code`, a one-line message containing each
/// of `parts`. Returns the message for further checks.
template <class Call>
std::string expect_error(Call&& call, ErrorCode code, std::vector<std::string> parts = {}) {
  try {
    call();
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(static_cast<int>(e.code()), static_cast<int>(code)) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message is not one line: " << message;
    for (const auto& part : parts) {
      EXPECT_NE(message.find(part), std::string::npos)
          << "message lacks '" << part << "': " << message;
    }
    return message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected ghpf::Error, got std::exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected ghpf::Error, nothing was thrown";
  return {};
}

inline std::filesystem::path test_data(const std::string& relative) {
  return std::filesystem::path(GHPF_TEST_DATA_DIR) / relative;
}

inline std::filesystem::path shared_data(const std::string& relative) {
  return std::filesystem::path(GHPF_SHARED_DATA_DIR) / relative;
}

}  // namespace ghpf::io::test

/// Skips the test when the public data beside the checkout (../shared/data) is absent.
#define GHPF_REQUIRE_SHARED(relative)                                                         \
  do {                                                                                        \
    if (!std::filesystem::exists(::ghpf::io::test::shared_data(relative))) {                  \
      GTEST_SKIP() << "shared data not present: " << ::ghpf::io::test::shared_data(relative); \
    }                                                                                         \
  } while (0)
