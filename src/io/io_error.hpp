// SPDX-License-Identifier: Apache-2.0
// Internal: one way to build the one-line "file: what is wrong" messages of ghpf::io.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "ghpf/error.hpp"
#include "ghpf/printable.hpp"

namespace ghpf::io::detail {

/// `text` with line breaks and tabs turned into spaces, other control bytes and invalid UTF-8
/// escaped, and capped at kMessageBytes (printable()), so a message stays one short line even
/// when it quotes a third-party library or a hostile file.
std::string one_line(std::string_view text);

/// Throws Error(code, "<file>: <what>"); `what` is flattened to one line.
[[noreturn]] void fail(ErrorCode code, const std::filesystem::path& file, std::string_view what);

/// Same, with a 1-based line number: "<file>:<line>: <what>".
[[noreturn]] void fail_at(ErrorCode code, const std::filesystem::path& file, long line,
                          std::string_view what);

/// nlohmann::json's what() without its "[json.exception.parse_error.101] " tag: the user needs
/// "parse error at line 1, column 2: ...", not the library's error number.
std::string json_error_text(std::string_view what);

/// Error(kIo) naming `file` unless `mode` (st_mode) is a regular file: a folder, device, pipe or
/// socket has no size that bounds reading it.
void require_regular(const std::filesystem::path& file, unsigned mode);

/// Same, for a path not yet opened (follows symbolic links); Error(kIo) if it cannot be stat'ed.
void require_regular_file(const std::filesystem::path& file);

/// Error(kTooLarge) if a file of `bytes` could not be held in memory (half the machine's RAM).
void check_file_fits(const std::filesystem::path& file, std::uint64_t bytes);

}  // namespace ghpf::io::detail
