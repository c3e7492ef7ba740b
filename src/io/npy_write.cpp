// SPDX-License-Identifier: Apache-2.0
// Writing float64 C-order .npy files.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <string>

#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/npy.hpp"
#include "io_error.hpp"
#include "npy_header.hpp"

namespace ghpf::io {

void write_npy(const std::filesystem::path& path, const std::vector<double>& data,
               const std::vector<std::size_t>& shape) {
  std::size_t count = 1;
  for (const std::size_t d : shape) count *= d;
  if (count != data.size()) {
    detail::fail(ErrorCode::kInternal, path,
                 "write_npy got " + std::to_string(data.size()) + " values for a shape of " +
                     std::to_string(count));
  }
  const std::string header = detail::format_npy_header_f8(shape);
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    // Little-endian on every host; written in blocks to keep the stream calls few.
    constexpr std::size_t kBlock = 4096;
    char buffer[kBlock * 8];
    for (std::size_t start = 0; start < data.size(); start += kBlock) {
      const std::size_t n = std::min(kBlock, data.size() - start);
      for (std::size_t k = 0; k < n; ++k) {
        const auto bits = std::bit_cast<std::uint64_t>(data[start + k]);
        for (int b = 0; b < 8; ++b) buffer[8 * k + b] = static_cast<char>((bits >> (8 * b)) & 0xff);
      }
      out.write(buffer, static_cast<std::streamsize>(8 * n));
    }
  });
}

void write_npy(const std::filesystem::path& path, const Field<Vec2>& field) {
  std::vector<double> data;
  data.reserve(2 * field.size());
  for (const Vec2& v : field.values()) {
    data.push_back(v.x);
    data.push_back(v.y);
  }
  const GridGeometry& g = field.geometry();
  write_npy(path, data, {static_cast<std::size_t>(g.ny), static_cast<std::size_t>(g.nx), 2});
}

}  // namespace ghpf::io
