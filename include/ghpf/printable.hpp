// SPDX-License-Identifier: Apache-2.0
// Quoting untrusted text (a file's bytes, a user's argument) in a one-line error message.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace ghpf {

/// Longest echo of a user's value or of a file's text inside a message (bytes of printable()).
inline constexpr std::size_t kEchoBytes = 120;

/// Longest whole message printable() leaves (the CLI's error line, Python's exception text).
inline constexpr std::size_t kMessageBytes = 400;

/// `text` made safe for a one-line message: line breaks and tabs become spaces, other control
/// bytes and bytes that are not valid UTF-8 become `\xNN`, valid UTF-8 is kept; cut after
/// `max_bytes` bytes of the result (never inside a character or an escape) with "..." added.
std::string printable(std::string_view text, std::size_t max_bytes = kMessageBytes);

}  // namespace ghpf
