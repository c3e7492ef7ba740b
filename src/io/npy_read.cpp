// SPDX-License-Identifier: Apache-2.0
// Reading .npy arrays: the header first, the size check against the file, then the data.
#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

#include "ghpf/io/npy.hpp"
#include "ghpf/limits.hpp"
#include "grid_sidecar.hpp"
#include "io_error.hpp"
#include "npy_header.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;

// numpy itself refuses headers over 10,000 bytes unless told otherwise; 1 MiB is generous and
// keeps a corrupt length field from making us allocate gigabytes.
constexpr std::uint32_t kMaxHeaderBytes = 1u << 20;

class NpyFile {
 public:
  /// `check_size`: also check the data against the shape (false: only the header is wanted).
  explicit NpyFile(const fs::path& path, bool check_size = true) : path_(path) {
    // Linux opens a folder or /dev/zero for reading without complaint; only the reads would
    // fail, or never end.
    detail::require_regular_file(path);
    in_.open(path, std::ios::binary);
    if (!in_) {
      const int err = errno;
      detail::fail(ErrorCode::kIo, path, std::string("cannot open: ") + std::strerror(err));
    }
    read_header();
    if (check_size) check_data_size();
  }

  const detail::NpyHeader& header() const { return header_; }

  std::vector<double> read_values() {
    const std::size_t count = header_.element_count;
    std::vector<unsigned char> raw(count * header_.item_size);
    in_.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
    if (static_cast<std::size_t>(in_.gcount()) != raw.size()) {
      detail::fail(ErrorCode::kIo, path_, "read failed (I/O error)");
    }
    std::vector<double> values(count);
    for (std::size_t k = 0; k < count; ++k) values[k] = decode(raw.data() + k * header_.item_size);
    return values;
  }

  /// Items [first, first + count) of the data, in C order: a block of whole rows (or slabs)
  /// when first and count are multiples of the row length. Only those bytes are read.
  std::vector<double> read_values(std::size_t first, std::size_t count) {
    std::vector<unsigned char> raw(count * header_.item_size);
    in_.seekg(static_cast<std::streamoff>(data_offset_ + first * header_.item_size));
    in_.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
    if (!in_ || static_cast<std::size_t>(in_.gcount()) != raw.size()) {
      detail::fail(ErrorCode::kIo, path_, "read failed (I/O error)");
    }
    std::vector<double> values(count);
    for (std::size_t k = 0; k < count; ++k) values[k] = decode(raw.data() + k * header_.item_size);
    return values;
  }

  std::string shape_text() const {
    std::string s = "(";
    for (std::size_t k = 0; k < header_.shape.size(); ++k) {
      s += (k ? ", " : "") + std::to_string(header_.shape[k]);
    }
    return s + ")";
  }

 private:
  void read_exactly(char* out, std::size_t n, const char* what) {
    in_.read(out, static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in_.gcount()) != n) {
      detail::fail(ErrorCode::kFormat, path_, std::string("truncated .npy file: ") + what);
    }
  }

  void read_header() {
    char magic[8];
    read_exactly(magic, 8, "no complete magic and version");
    if (std::memcmp(magic, "\x93NUMPY", 6) != 0) {
      detail::fail(ErrorCode::kFormat, path_, "not a .npy file (bad magic)");
    }
    const int major = static_cast<unsigned char>(magic[6]);
    const int minor = static_cast<unsigned char>(magic[7]);
    if (major < 1 || major > 3 || minor != 0) {
      detail::fail(ErrorCode::kFormat, path_,
                   "unsupported .npy format version " + std::to_string(major) + "." +
                       std::to_string(minor) + " (1.0, 2.0 and 3.0 are supported)");
    }
    // Version 1.0 has a 2-byte header length, 2.0 and 3.0 (UTF-8 header) a 4-byte one.
    const std::size_t len_bytes = major == 1 ? 2 : 4;
    unsigned char len_field[4] = {};
    read_exactly(reinterpret_cast<char*>(len_field), len_bytes, "no complete header length");
    std::uint32_t header_len = 0;
    for (std::size_t b = 0; b < len_bytes; ++b)
      header_len |= std::uint32_t{len_field[b]} << (8 * b);
    if (header_len > kMaxHeaderBytes) {
      detail::fail(ErrorCode::kFormat, path_,
                   ".npy header length " + std::to_string(header_len) + " is implausibly large");
    }
    std::string dict(header_len, '\0');
    read_exactly(dict.data(), header_len, "the header is cut short");
    header_ = detail::parse_npy_dict(dict, path_);
    data_offset_ = 8 + len_bytes + header_len;
  }

  // The data must be exactly what the shape says: shorter is truncated, longer is a wrong shape.
  void check_data_size() {
    std::error_code ec;
    const std::uintmax_t file_size = fs::file_size(path_, ec);
    if (ec) detail::fail(ErrorCode::kIo, path_, "cannot stat: " + ec.message());
    const std::uintmax_t have = file_size - data_offset_;
    const std::uintmax_t want =
        static_cast<std::uintmax_t>(header_.element_count) * header_.item_size;
    if (have != want) {
      detail::fail(
          ErrorCode::kFormat, path_,
          std::string(have < want ? "truncated .npy data" : ".npy data longer than its shape") +
              ": shape " + shape_text() + " needs " + std::to_string(want) +
              " bytes, the file has " + std::to_string(have));
    }
  }

  // Little-endian bytes to a value, whatever the host's byte order.
  double decode(const unsigned char* p) const {
    std::uint64_t bits = 0;
    for (std::size_t b = 0; b < header_.item_size; ++b) bits |= std::uint64_t{p[b]} << (8 * b);
    switch (header_.type) {
      case detail::NpyType::kFloat32:
        return static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(bits)));
      case detail::NpyType::kFloat64:
        return std::bit_cast<double>(bits);
      case detail::NpyType::kUint8:
        return static_cast<double>(bits);
      case detail::NpyType::kUint16:
        return static_cast<double>(bits);
      case detail::NpyType::kInt16:
        return static_cast<double>(static_cast<std::int16_t>(static_cast<std::uint16_t>(bits)));
    }
    return 0.0;
  }

  const fs::path& path_;
  std::ifstream in_;
  detail::NpyHeader header_;
  std::size_t data_offset_ = 0;
};

}  // namespace

NpyArray read_npy(const fs::path& path) {
  NpyFile file(path);
  NpyArray array;
  array.shape = file.header().shape;
  array.data = file.read_values();
  return array;
}

FitnessMap read_npy_fitness(const fs::path& path) {
  NpyFile file(path);
  const auto& shape = file.header().shape;
  if (shape.size() != 2) {
    detail::fail(ErrorCode::kFormat, path,
                 "a fitness map must be a 2-D (ny, nx) array, this one has " +
                     std::to_string(shape.size()) + " dimensions");
  }
  const auto ny = static_cast<std::int64_t>(shape[0]);
  const auto nx = static_cast<std::int64_t>(shape[1]);
  check_grid_size(nx, ny, path.string());

  GridGeometry geometry;
  geometry.nx = static_cast<int>(nx);
  geometry.ny = static_cast<int>(ny);
  if (const auto placement = detail::read_grid_sidecar(path, shape)) {
    geometry.resolution = placement->resolution;
    geometry.origin = placement->origin;
  }
  // Row j = 0 of the array is the south edge already: a[j][i] is cell (i, j), no flip.
  return FitnessMap(geometry, file.read_values());
}

FitnessVolume read_npy_fitness_volume(const fs::path& path) {
  NpyFile file(path);
  const auto& shape = file.header().shape;
  if (shape.size() != 3) {
    detail::fail(ErrorCode::kFormat, path,
                 "a fitness volume must be a 3-D (nz, ny, nx) array, this one has " +
                     std::to_string(shape.size()) + " dimensions");
  }
  check_volume_size(static_cast<std::int64_t>(shape[2]), static_cast<std::int64_t>(shape[1]),
                    static_cast<std::int64_t>(shape[0]), path.string());
  VolumeGeometry geometry;
  geometry.nz = static_cast<int>(shape[0]);
  geometry.ny = static_cast<int>(shape[1]);
  geometry.nx = static_cast<int>(shape[2]);
  if (const auto placement = detail::read_volume_sidecar(path, shape)) {
    geometry.resolution = placement->resolution;
    geometry.origin = placement->origin;
  }
  // a[k][j][i] is voxel (i, j, k) already: the volume's own order, no flip.
  return FitnessVolume(geometry, file.read_values());
}

std::size_t npy_dimensions(const fs::path& path) {
  return NpyFile(path, false).header().shape.size();
}

std::vector<std::size_t> npy_shape(const fs::path& path) {
  return NpyFile(path).header().shape;
}

template <int D>
FitnessBlock<D> read_npy_fitness_block(const fs::path& path, int first, int count) {
  NpyFile file(path);
  const auto& shape = file.header().shape;
  if (shape.size() != static_cast<std::size_t>(D)) {
    detail::fail(ErrorCode::kFormat, path,
                 std::string(D == 2 ? "a fitness map must be a 2-D (ny, nx) array"
                                    : "a fitness volume must be a 3-D (nz, ny, nx) array") +
                     ", this one has " + std::to_string(shape.size()) + " dimensions");
  }
  FitnessBlock<D> out;
  Geometry<D>& g = out.whole;
  for (const std::size_t e : shape) {
    if (e == 0 || e > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
      detail::fail(ErrorCode::kFormat, path, "shape " + file.shape_text() + " is not a grid");
    }
  }
  // (ny, nx) or (nz, ny, nx): the last axis of the array is x.
  g.nx = static_cast<int>(shape[D - 1]);
  g.ny = static_cast<int>(shape[D - 2]);
  if constexpr (D == 3) g.nz = static_cast<int>(shape[0]);
  if constexpr (D == 2) {
    if (const auto placement = detail::read_grid_sidecar(path, shape)) {
      g.resolution = placement->resolution;
      g.origin = placement->origin;
    }
  } else {
    if (const auto placement = detail::read_volume_sidecar(path, shape)) {
      g.resolution = placement->resolution;
      g.origin = placement->origin;
    }
  }
  const int rows = g.extent(D - 1);
  if (first < 0 || count < 1 || first > rows - count) {
    detail::fail(ErrorCode::kInternal, path,
                 "block [" + std::to_string(first) + ", " + std::to_string(first + count) +
                     ") is outside the " + std::to_string(rows) + " rows");
  }
  // The memory limit is the block's: the whole grid is what no one process needs to hold.
  Geometry<D> b = g;
  if constexpr (D == 2) {
    b.ny = count;
    check_grid_size(b.nx, b.ny, path.string());
  } else {
    b.nz = count;
    check_volume_size(b.nx, b.ny, b.nz, path.string());
  }
  b.origin[D - 1] = g.origin[D - 1] + first * g.resolution;
  const std::size_t per_row = g.cell_count() / static_cast<std::size_t>(rows);
  out.first = first;
  out.block = Fitness<D>(b, file.read_values(static_cast<std::size_t>(first) * per_row,
                                             static_cast<std::size_t>(count) * per_row));
  return out;
}

template FitnessBlock<2> read_npy_fitness_block<2>(const fs::path&, int, int);
template FitnessBlock<3> read_npy_fitness_block<3>(const fs::path&, int, int);

}  // namespace ghpf::io
