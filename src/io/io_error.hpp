// SPDX-License-Identifier: Apache-2.0
// Internal: one way to build the one-line "file: what is wrong" messages of ghpf::io.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "ghpf/error.hpp"

namespace ghpf::io::detail {

/// `text` with line breaks and tabs turned into spaces, so a message stays on one line even when
/// it quotes a third-party library or a file.
std::string one_line(std::string_view text);

/// Throws Error(code, "<file>: <what>"); `what` is flattened to one line.
[[noreturn]] void fail(ErrorCode code, const std::filesystem::path& file, std::string_view what);

/// Same, with a 1-based line number: "<file>:<line>: <what>".
[[noreturn]] void fail_at(ErrorCode code, const std::filesystem::path& file, long line,
                          std::string_view what);

}  // namespace ghpf::io::detail
