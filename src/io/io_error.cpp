// SPDX-License-Identifier: Apache-2.0
#include "io_error.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "ghpf/limits.hpp"

namespace ghpf::io::detail {

std::string one_line(std::string_view text) {
  return printable(text, kMessageBytes);
}

void fail(ErrorCode code, const std::filesystem::path& file, std::string_view what) {
  throw Error(code, one_line(file.string() + ": " + std::string(what)));
}

void fail_at(ErrorCode code, const std::filesystem::path& file, long line, std::string_view what) {
  throw Error(code,
              one_line(file.string() + ":" + std::to_string(line) + ": " + std::string(what)));
}

std::string json_error_text(std::string_view what) {
  if (what.starts_with("[json.exception.")) {
    const std::size_t end = what.find("] ");
    if (end != std::string_view::npos) what.remove_prefix(end + 2);
  }
  return std::string(what);
}

void require_regular(const std::filesystem::path& file, unsigned mode) {
  if (S_ISREG(mode)) return;
  if (S_ISDIR(mode)) fail(ErrorCode::kIo, file, "cannot read: is a directory");
  const char* kind = S_ISCHR(mode) || S_ISBLK(mode) ? "a device"
                     : S_ISFIFO(mode)               ? "a pipe"
                     : S_ISSOCK(mode)               ? "a socket"
                                                    : "not a regular file";
  fail(ErrorCode::kIo, file, std::string("cannot read: ") + kind + ", not a regular file");
}

void require_regular_file(const std::filesystem::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    const int err = errno;
    fail(ErrorCode::kIo, file, std::string("cannot open: ") + std::strerror(err));
  }
  require_regular(file, st.st_mode);
}

void check_file_fits(const std::filesystem::path& file, std::uint64_t bytes) {
  const std::uint64_t memory = physical_memory_bytes();
  if (memory == 0 || bytes <= memory / 2) return;
  fail(ErrorCode::kTooLarge, file,
       "file of " + std::to_string(bytes) + " bytes exceeds half of this machine's " +
           std::to_string(memory) + " bytes of memory");
}

}  // namespace ghpf::io::detail
