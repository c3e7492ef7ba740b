// SPDX-License-Identifier: Apache-2.0
// A tiny PNG encoder for tests, independent of libpng: stored (uncompressed) deflate blocks,
// filter type 0, any colour type and bit depth, optional PLTE and tRNS. It lets the tests build
// every PNG variant, and corrupt ones, byte by byte.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace ghpf::io::test {

inline std::uint32_t crc32(const std::string& bytes) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) c = table[(c ^ b) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

inline void put_u32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((v >> s) & 0xff));
}

inline std::string png_chunk(const std::string& type, const std::string& data) {
  std::string out;
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = type + data;
  out += body;
  put_u32(out, crc32(body));
  return out;
}

/// zlib stream of `raw` in stored blocks (no compression).
inline std::string zlib_stored(const std::string& raw) {
  std::string out = "\x78\x01";
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
    const bool final_block = pos + n == raw.size();
    out.push_back(final_block ? 1 : 0);
    out.push_back(static_cast<char>(n & 0xff));
    out.push_back(static_cast<char>(n >> 8));
    out.push_back(static_cast<char>(~n & 0xff));
    out.push_back(static_cast<char>((~n >> 8) & 0xff));
    out.append(raw, pos, n);
    pos += n;
  } while (pos < raw.size());
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  put_u32(out, (b << 16) | a);
  return out;
}

struct PngSpec {
  std::uint32_t width = 1;
  std::uint32_t height = 1;
  int bit_depth = 8;
  int color_type = 0;             ///< 0 grey, 2 RGB, 3 palette, 4 grey+alpha, 6 RGBA
  std::vector<std::string> rows;  ///< packed scanlines without the filter byte
  std::string palette;            ///< PLTE payload (RGB triples)
  std::string trns;               ///< tRNS payload
};

inline std::string encode_test_png(const PngSpec& s) {
  std::string ihdr;
  put_u32(ihdr, s.width);
  put_u32(ihdr, s.height);
  ihdr.push_back(static_cast<char>(s.bit_depth));
  ihdr.push_back(static_cast<char>(s.color_type));
  ihdr.append(3, '\0');  // deflate, adaptive filtering, no interlace
  std::string raw;
  for (const auto& row : s.rows) raw += '\0' + row;
  std::string out = "\x89PNG\r\n\x1a\n";
  out += png_chunk("IHDR", ihdr);
  if (!s.palette.empty()) out += png_chunk("PLTE", s.palette);
  if (!s.trns.empty()) out += png_chunk("tRNS", s.trns);
  out += png_chunk("IDAT", zlib_stored(raw));
  out += png_chunk("IEND", "");
  return out;
}

/// Bytes from a list of values 0..255.
inline std::string bytes(std::initializer_list<int> values) {
  std::string out;
  for (int v : values) out.push_back(static_cast<char>(v));
  return out;
}

}  // namespace ghpf::io::test
