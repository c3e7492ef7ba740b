// SPDX-License-Identifier: Apache-2.0
// Shared by the libFuzzer harnesses (docs/reliability.md): the bytes as a file for the readers
// that take a path, and the one rule of every harness: a ghpf::Error is a correct refusal,
// anything else (another exception, a crash, a leak, a sanitizer report, a hang) is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "ghpf/error.hpp"
#include "ghpf/printable.hpp"

namespace ghpf::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Writes the input to a file of this process (one per extension, rewritten every run) and
/// returns its path. The readers open files by name; the temporary folder is usually a tmpfs.
inline std::filesystem::path as_file(std::string_view bytes, const std::string& extension) {
  // One folder per process, removed at exit (libFuzzer exits normally after -max_total_time).
  struct Folder {
    // /dev/shm when there is one: on a disk-backed /tmp the write and read of each input left
    // the file harnesses idle most of the time (1 s of CPU in 6 s, 250 inputs a second).
    std::filesystem::path path =
        (std::filesystem::is_directory("/dev/shm") ? std::filesystem::path("/dev/shm")
                                                   : std::filesystem::temp_directory_path()) /
        ("ghpf-fuzz-" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder dir;
  const std::filesystem::path file = dir.path / ("input" + extension);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return file;
}

/// Runs `parse`; a ghpf::Error (a documented refusal with an exit code) is the expected outcome
/// of most inputs. Its message must stay one printable line of bounded length.
template <class F>
void expect_ghpf_errors_only(F&& parse) {
  try {
    parse();
  } catch (const ghpf::Error& e) {
    const std::string_view message = e.what();
    if (message.empty() || message.size() > 2 * kMessageBytes ||
        message.find('\n') != std::string_view::npos) {
      __builtin_trap();  // a message that would break the CLI's one-line promise
    }
  }
}

}  // namespace ghpf::fuzz
