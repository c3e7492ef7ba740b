// SPDX-License-Identifier: Apache-2.0
// Internal: strict number parsing and line splitting for the text formats (PGM, MovingAI, CSV).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace ghpf::io::detail {

/// The whole of `text` as a decimal integer; nullopt for anything else (sign allowed, no spaces,
/// no trailing characters, no overflow).
std::optional<std::int64_t> parse_int(std::string_view text);

/// The whole of `text` as a finite decimal floating-point number; nullopt otherwise.
std::optional<double> parse_double(std::string_view text);

/// `text` without leading and trailing spaces, tabs, CR and LF.
std::string_view trim(std::string_view text);

/// `text` cut at '\n'; a trailing '\r' is dropped from each line so CRLF files read the same.
/// A final line without '\n' is kept; an empty final piece after the last '\n' is not.
std::vector<std::string_view> split_lines(std::string_view text);

/// `text` cut at runs of spaces and tabs; no empty fields.
std::vector<std::string_view> split_whitespace(std::string_view text);

/// `text` cut at each `sep`; empty fields are kept.
std::vector<std::string_view> split_on(std::string_view text, char sep);

}  // namespace ghpf::io::detail
