// SPDX-License-Identifier: Apache-2.0
#include "ghpf/error.hpp"

#include "ghpf/printable.hpp"

#include <algorithm>
#include <cstdint>

namespace ghpf {
namespace {

// Length of the valid UTF-8 sequence starting at text[k] (2..4), or 0 if there is none: no
// overlong forms, no surrogates, nothing above U+10FFFF.
std::size_t utf8_length(std::string_view text, std::size_t k) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char b0 = byte(k);
  std::size_t n = 0;
  std::uint32_t cp = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2;
    cp = b0 & 0x1Fu;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
    cp = b0 & 0x0Fu;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
    cp = b0 & 0x07u;
  } else {
    return 0;
  }
  if (k + n > text.size()) return 0;
  for (std::size_t i = 1; i < n; ++i) {
    if ((byte(k + i) & 0xC0u) != 0x80u) return 0;
    cp = (cp << 6) | (byte(k + i) & 0x3Fu);
  }
  const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
  const bool surrogate = cp >= 0xD800 && cp <= 0xDFFF;
  return overlong || surrogate || cp > 0x10FFFF ? 0 : n;
}

}  // namespace

std::string printable(std::string_view text, std::size_t max_bytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(std::min(text.size(), max_bytes) + 3);
  for (std::size_t k = 0; k < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    std::string unit;
    std::size_t used = 1;
    if (c == '\n' || c == '\r' || c == '\t') {
      unit = " ";
    } else if (c >= 0x20 && c < 0x7F) {
      unit = std::string(1, static_cast<char>(c));
    } else if (const std::size_t n = c >= 0x80 ? utf8_length(text, k) : 0; n > 0) {
      unit = std::string(text.substr(k, n));
      used = n;
    } else {
      unit = {'\\', 'x', kHex[c >> 4], kHex[c & 0xF]};
    }
    if (out.size() + unit.size() > max_bytes) {
      out += "...";
      return out;
    }
    out += unit;
    k += used;
  }
  return out;
}

std::string_view error_code_name(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::kInternal:
      return "internal";
    case ErrorCode::kUsage:
      return "usage";
    case ErrorCode::kIo:
      return "io";
    case ErrorCode::kFormat:
      return "format";
    case ErrorCode::kInvalidMap:
      return "invalid_map";
    case ErrorCode::kInvalidProblem:
      return "invalid_problem";
    case ErrorCode::kNoPath:
      return "no_path";
    case ErrorCode::kTooLarge:
      return "too_large";
    case ErrorCode::kNotConverged:
      return "not_converged";
    case ErrorCode::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

}  // namespace ghpf
