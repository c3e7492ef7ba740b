// SPDX-License-Identifier: Apache-2.0
// PGM (Netpbm greyscale): P2 (text) and P5 (binary), maxval 1..65535, '#' comments in the header.
#include <array>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "ghpf/io/image.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/limits.hpp"
#include "image_codecs.hpp"
#include "io_error.hpp"
#include "text_parse.hpp"

namespace ghpf::io::detail {

bool is_netpbm_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Walks the header (and a P2 raster) token by token, skipping white space and comments.
class PgmScanner {
 public:
  PgmScanner(std::string_view bytes, const std::filesystem::path& file)
      : bytes_(bytes), file_(file), pos_(2) {}

  std::size_t position() const { return pos_; }

  // The next token, or an empty view at the end of the data.
  std::string_view next_token() {
    while (pos_ < bytes_.size()) {
      if (is_netpbm_space(bytes_[pos_])) {
        ++pos_;
      } else if (bytes_[pos_] == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else {
        break;
      }
    }
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !is_netpbm_space(bytes_[pos_]) && bytes_[pos_] != '#') ++pos_;
    return bytes_.substr(start, pos_ - start);
  }

  // A header number: a missing one means a truncated header, a huge one an absurd size.
  std::int64_t header_number(const char* what) {
    const std::string_view token = next_token();
    if (token.empty())
      fail(ErrorCode::kFormat, file_, std::string("PGM header ends before the ") + what);
    const auto value = parse_int(token);
    if (token.find_first_not_of("0123456789") != std::string_view::npos) {
      fail(ErrorCode::kFormat, file_,
           std::string("PGM header: ") + what + " '" + std::string(token) + "' is not a number");
    }
    if (!value) {
      fail(ErrorCode::kTooLarge, file_,
           std::string("PGM header: ") + what + " " + std::string(token) + " is absurdly large");
    }
    return *value;
  }

 private:
  std::string_view bytes_;
  const std::filesystem::path& file_;
  std::size_t pos_;
};

void check_sample(std::uint32_t value, std::uint32_t maxval, std::size_t index, int width,
                  const std::filesystem::path& file) {
  if (value > maxval) {
    fail(ErrorCode::kFormat, file,
         "PGM sample " + std::to_string(value) + " at pixel (" +
             std::to_string(index % static_cast<std::size_t>(width)) + ", " +
             std::to_string(index / static_cast<std::size_t>(width)) + ") exceeds maxval " +
             std::to_string(maxval));
  }
}

namespace {

// Checks the raster's length against the header before anything is allocated.
void check_binary_length(std::string_view bytes, std::size_t pos, std::int64_t width,
                         std::int64_t height, std::size_t bytes_per_sample,
                         const std::filesystem::path& file) {
  const std::size_t expected =
      static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * bytes_per_sample;
  const std::size_t available = bytes.size() - pos;
  const std::string dims = std::to_string(width) + " x " + std::to_string(height);
  if (available < expected) {
    fail(ErrorCode::kFormat, file,
         "truncated PGM: header says " + dims + " (" + std::to_string(expected) +
             " bytes of pixels) but only " + std::to_string(available) + " bytes follow");
  }
  if (available > expected) {
    fail(ErrorCode::kFormat, file,
         "PGM has " + std::to_string(available - expected) +
             " bytes after the pixel data; the header says " + dims);
  }
}

void read_binary_raster(std::string_view bytes, std::size_t pos, Image& image,
                        const std::filesystem::path& file) {
  const bool two_bytes = image.max_value >= 256;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + pos);
  for (std::size_t k = 0; k < image.samples.size(); ++k) {
    // Netpbm stores 16-bit samples most significant byte first.
    const std::uint32_t value =
        two_bytes ? (std::uint32_t{data[2 * k]} << 8) | data[2 * k + 1] : data[k];
    check_sample(value, image.max_value, k, image.width, file);
    image.samples[k] = static_cast<std::uint16_t>(value);
  }
}

void read_text_raster(PgmScanner& scanner, Image& image, const std::filesystem::path& file) {
  const std::size_t count = image.samples.size();
  for (std::size_t k = 0; k < count; ++k) {
    const std::string_view token = scanner.next_token();
    if (token.empty()) {
      fail(ErrorCode::kFormat, file,
           "truncated PGM: header says " + std::to_string(image.width) + " x " +
               std::to_string(image.height) + " but the data ends after " + std::to_string(k) +
               " samples");
    }
    const auto value = parse_int(token);
    if (!value || *value < 0 || token.front() == '-' || token.front() == '+') {
      fail(ErrorCode::kFormat, file, "PGM sample '" + std::string(token) + "' is not a number");
    }
    const std::uint32_t v = *value > 65535 ? 65536u : static_cast<std::uint32_t>(*value);
    check_sample(v, image.max_value, k, image.width, file);
    image.samples[k] = static_cast<std::uint16_t>(v);
  }
  if (!scanner.next_token().empty()) {
    fail(ErrorCode::kFormat, file,
         "PGM has more samples than its header's " + std::to_string(image.width) + " x " +
             std::to_string(image.height));
  }
}

}  // namespace

bool looks_like_pgm(std::string_view bytes) {
  return bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5');
}

Image decode_pgm(std::string_view bytes, const std::filesystem::path& file) {
  if (!looks_like_pgm(bytes)) fail(ErrorCode::kFormat, file, "not a PGM file (no P2/P5 magic)");
  const bool binary = bytes[1] == '5';
  PgmScanner scanner(bytes, file);
  const std::int64_t width = scanner.header_number("width");
  const std::int64_t height = scanner.header_number("height");
  // Refuse absurd sizes before the maxval is even read, and long before allocating.
  check_grid_size(width, height, file.string());
  const std::int64_t maxval = scanner.header_number("maxval");
  if (maxval < 1 || maxval > 65535) {
    fail(ErrorCode::kFormat, file, "PGM maxval " + std::to_string(maxval) + " is outside 1..65535");
  }

  Image image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.channels = 1;
  image.max_value = static_cast<std::uint32_t>(maxval);
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (binary) {
    // Exactly one white-space byte separates maxval from the raster, which may itself begin
    // with bytes that look like white space.
    std::size_t pos = scanner.position();
    if (pos >= bytes.size() || !is_netpbm_space(bytes[pos])) {
      fail(ErrorCode::kFormat, file, "truncated PGM: no pixel data after the header");
    }
    ++pos;
    check_binary_length(bytes, pos, width, height, maxval < 256 ? 1 : 2, file);
    image.samples.assign(count, 0);
    read_binary_raster(bytes, pos, image, file);
  } else {
    // Each text sample takes at least one digit and one separator; a file too short for that
    // is truncated, and is refused before the raster is allocated.
    if (bytes.size() - scanner.position() < 2 * count - 1) {
      fail(ErrorCode::kFormat, file,
           "truncated PGM: header says " + std::to_string(width) + " x " + std::to_string(height) +
               " but the file is too short for that many samples");
    }
    image.samples.assign(count, 0);
    read_text_raster(scanner, image, file);
  }
  return image;
}

std::string encode_pgm(int width, int height, const std::uint8_t* gray) {
  std::string out = "P5\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  out.append(reinterpret_cast<const char*>(gray),
             static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  return out;
}

}  // namespace ghpf::io::detail

// ---- a band of rows of a binary PGM, for the distributed plan ---------------------------------

namespace ghpf::io {

namespace {

struct PgmLayout {
  int width = 0;
  int height = 0;
  std::uint32_t maxval = 0;
  std::size_t data_offset = 0;
  std::size_t bytes_per_sample = 1;
};

// The header of a binary PGM from the file's first bytes, and the raster's length checked
// against the file's size (decode_pgm's checks, without reading the raster).
PgmLayout read_pgm_layout(const std::filesystem::path& file, std::ifstream& in) {
  detail::require_regular_file(file);
  in.open(file, std::ios::binary);
  if (!in) {
    const int err = errno;
    detail::fail(ErrorCode::kIo, file, std::string("cannot open: ") + std::strerror(err));
  }
  // A header is a few numbers and comments; 64 KiB holds any sane one.
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  in.clear();
  if (!detail::looks_like_pgm(head)) {
    detail::fail(ErrorCode::kFormat, file, "not a PGM file (no P2/P5 magic)");
  }
  if (head[1] == '2') {
    detail::fail(ErrorCode::kUsage, file,
                 "a text (P2) PGM cannot be read by rows across MPI ranks: convert it to a "
                 "binary (P5) PGM or .npy");
  }
  detail::PgmScanner scanner(head, file);
  const std::int64_t width = scanner.header_number("width");
  const std::int64_t height = scanner.header_number("height");
  if (width < 1 || height < 1 || width > std::numeric_limits<int>::max() ||
      height > std::numeric_limits<int>::max()) {
    detail::fail(ErrorCode::kFormat, file, "PGM size is not a grid");
  }
  const std::int64_t maxval = scanner.header_number("maxval");
  if (maxval < 1 || maxval > 65535) {
    detail::fail(ErrorCode::kFormat, file,
                 "PGM maxval " + std::to_string(maxval) + " is outside 1..65535");
  }
  std::size_t pos = scanner.position();
  if (pos >= head.size() || !detail::is_netpbm_space(head[pos])) {
    detail::fail(ErrorCode::kFormat, file, "truncated PGM: no pixel data after the header");
  }
  PgmLayout l;
  l.width = static_cast<int>(width);
  l.height = static_cast<int>(height);
  l.maxval = static_cast<std::uint32_t>(maxval);
  l.data_offset = pos + 1;
  l.bytes_per_sample = maxval < 256 ? 1 : 2;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) detail::fail(ErrorCode::kIo, file, "cannot stat: " + ec.message());
  const std::string dims = std::to_string(width) + " x " + std::to_string(height);
  const std::uintmax_t expected =
      static_cast<std::uintmax_t>(width) * static_cast<std::uintmax_t>(height) * l.bytes_per_sample;
  const std::uintmax_t available = size - l.data_offset;
  if (available != expected) {
    detail::fail(ErrorCode::kFormat, file,
                 available < expected
                     ? "truncated PGM: header says " + dims + " (" + std::to_string(expected) +
                           " bytes of pixels) but only " + std::to_string(available) +
                           " bytes follow"
                     : "PGM has " + std::to_string(available - expected) +
                           " bytes after the pixel data; the header says " + dims);
  }
  return l;
}

}  // namespace

std::array<int, 2> pgm_size(const std::filesystem::path& file) {
  std::ifstream in;
  const PgmLayout l = read_pgm_layout(file, in);
  return {l.width, l.height};
}

FitnessBlock<2> read_pgm_fitness_block(const std::filesystem::path& file, int first, int count) {
  std::ifstream in;
  const PgmLayout l = read_pgm_layout(file, in);
  if (first < 0 || count < 1 || first > l.height - count) {
    detail::fail(ErrorCode::kInternal, file,
                 "block [" + std::to_string(first) + ", " + std::to_string(first + count) +
                     ") is outside the " + std::to_string(l.height) + " rows");
  }
  check_grid_size(l.width, count, file.string());
  FitnessBlock<2> out;
  out.whole.nx = l.width;
  out.whole.ny = l.height;
  out.first = first;
  GridGeometry b = out.whole;
  b.ny = count;
  b.origin.y = first * b.resolution;
  // Field rows [first, first + count) are image rows [height - first - count, height - first):
  // image row 0 is the top, field row 0 the south edge (image_to_fitness).
  const std::size_t row_bytes = static_cast<std::size_t>(l.width) * l.bytes_per_sample;
  const int top = l.height - first - count;
  std::vector<unsigned char> raw(row_bytes * static_cast<std::size_t>(count));
  in.seekg(static_cast<std::streamoff>(l.data_offset + static_cast<std::size_t>(top) * row_bytes));
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
  if (!in || static_cast<std::size_t>(in.gcount()) != raw.size()) {
    detail::fail(ErrorCode::kIo, file, "read failed (I/O error)");
  }
  FitnessMap p(b, 0.0);
  // The same arithmetic as image_to_fitness for one channel, so the same bits.
  const double scale = 1.0 / (static_cast<double>(l.maxval) * 1.0);
  for (int jl = 0; jl < count; ++jl) {
    const int image_row = l.height - 1 - (first + jl);
    const unsigned char* data = raw.data() + static_cast<std::size_t>(image_row - top) * row_bytes;
    for (int i = 0; i < l.width; ++i) {
      const std::uint32_t value =
          l.bytes_per_sample == 2 ? (std::uint32_t{data[2 * i]} << 8) | data[2 * i + 1] : data[i];
      detail::check_sample(value, l.maxval,
                           static_cast<std::size_t>(image_row) * static_cast<std::size_t>(l.width) +
                               static_cast<std::size_t>(i),
                           l.width, file);
      p(i, jl) = static_cast<double>(value) * scale;
    }
  }
  out.block = std::move(p);
  return out;
}

}  // namespace ghpf::io
