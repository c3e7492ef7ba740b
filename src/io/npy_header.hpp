// SPDX-License-Identifier: Apache-2.0
// Internal: the .npy header (magic, version, Python-literal dict) parsed and formatted.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ghpf::io::detail {

enum class NpyType { kFloat32, kFloat64, kUint8, kUint16, kInt16 };

struct NpyHeader {
  NpyType type = NpyType::kFloat64;
  std::size_t item_size = 8;
  std::vector<std::size_t> shape;
  std::size_t element_count = 1;  ///< product of shape, checked for overflow
};

/// Parses the dict text between the length field and the data, e.g.
/// "{'descr': '<f8', 'fortran_order': False, 'shape': (3, 4), }". Error(kFormat) naming `file`
/// for syntax errors, missing or extra keys, an unsupported dtype, big-endian data or Fortran
/// order.
NpyHeader parse_npy_dict(std::string_view dict, const std::filesystem::path& file);

/// The complete header (magic, version 1.0, or 2.0 when longer than 64 KiB, length, dict,
/// padding, '\n') for little-endian float64 C-order data; its length is a multiple of 64.
std::string format_npy_header_f8(const std::vector<std::size_t>& shape);

}  // namespace ghpf::io::detail
