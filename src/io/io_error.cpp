// SPDX-License-Identifier: Apache-2.0
#include "io_error.hpp"

namespace ghpf::io::detail {

std::string one_line(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  return out;
}

void fail(ErrorCode code, const std::filesystem::path& file, std::string_view what) {
  throw Error(code, one_line(file.string() + ": " + std::string(what)));
}

void fail_at(ErrorCode code, const std::filesystem::path& file, long line, std::string_view what) {
  throw Error(code,
              one_line(file.string() + ":" + std::to_string(line) + ": " + std::string(what)));
}

}  // namespace ghpf::io::detail
