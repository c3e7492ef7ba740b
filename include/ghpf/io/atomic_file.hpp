// SPDX-License-Identifier: Apache-2.0
// Output files appear whole or not at all.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace ghpf::io {

/// Writes through `write` into a temporary file beside `path`, flushes, then renames it over
/// `path`. On any failure (the callback throws, the disk fills) the temporary is removed, `path`
/// is untouched, and Error(kIo) (or the callback's exception) propagates.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

/// Same, for bytes already in memory.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

/// The whole file as bytes; Error(kIo) naming the path if it cannot be opened or read.
std::string read_file(const std::filesystem::path& path);

}  // namespace ghpf::io
