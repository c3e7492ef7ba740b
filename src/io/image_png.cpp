// SPDX-License-Identifier: Apache-2.0
// PNG through libpng. libpng reports errors by longjmp; every function that calls libpng and can
// be jumped out of holds only trivially destructible locals, and C++ objects (buffers, the
// png_struct guard) live in the caller, so no destructor is ever skipped.
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "ghpf/limits.hpp"
#include "image_codecs.hpp"
#include "io_error.hpp"

namespace ghpf::io::detail {
namespace {

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

// What libpng's callbacks share with us: the input (or output) and the last error message.
struct PngIo {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  std::string* out = nullptr;
  char message[256] = {};
};

void on_error(png_structp png, png_const_charp message) {
  auto* io = static_cast<PngIo*>(png_get_error_ptr(png));
  std::snprintf(io->message, sizeof io->message, "%s", message);
  png_longjmp(png, 1);
}

// The library never prints; libpng warnings (bad ancillary chunks) are not errors.
void on_warning(png_structp, png_const_charp) {}

void read_from_memory(png_structp png, png_bytep out, png_size_t count) {
  auto* io = static_cast<PngIo*>(png_get_io_ptr(png));
  if (count > io->size - io->pos) png_error(png, "file is truncated");
  std::memcpy(out, io->data + io->pos, count);
  io->pos += count;
}

void write_to_memory(png_structp png, png_bytep data, png_size_t count) {
  auto* io = static_cast<PngIo*>(png_get_io_ptr(png));
  bool failed = false;
  try {
    io->out->append(reinterpret_cast<const char*>(data), count);
  } catch (...) {
    failed = true;  // png_error must not be called from inside the handler
  }
  if (failed) png_error(png, "out of memory while encoding");
}

void flush_nothing(png_structp) {}

struct PngLayout {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  int bit_depth = 0;
  std::size_t row_bytes = 0;
};

// Reads the header and asks libpng for 8- or 16-bit grey, grey+alpha, RGB or RGBA samples:
// palettes become RGB, 1/2/4-bit grey is scaled to 8 bits, a tRNS chunk becomes an alpha channel.
bool read_header(png_structp png, png_infop info, PngLayout* layout) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  png_set_expand(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  layout->width = png_get_image_width(png, info);
  layout->height = png_get_image_height(png, info);
  layout->channels = png_get_channels(png, info);
  layout->bit_depth = png_get_bit_depth(png, info);
  layout->row_bytes = png_get_rowbytes(png, info);
  return true;
}

bool read_rows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

bool write_rows(png_structp png, png_infop info, png_uint_32 width, png_uint_32 height,
                int color_type, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, width, height, 8, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, info);
  return true;
}

struct ReadGuard {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadGuard() { png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr); }
};

struct WriteGuard {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~WriteGuard() { png_destroy_write_struct(&png, info != nullptr ? &info : nullptr); }
};

std::uint32_t big_endian_u32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

// The size from IHDR, read straight from the bytes so an absurd one is refused (kTooLarge)
// before libpng or we allocate anything for it.
void check_declared_size(std::string_view bytes, const std::filesystem::path& file) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() >= 24 && std::memcmp(p + 12, "IHDR", 4) == 0) {
    check_grid_size(big_endian_u32(p + 16), big_endian_u32(p + 20), file.string());
  }
}

// Every chunk up to IEND must fit in the file. libpng 1.6.39 allocates a tEXt chunk by its
// declared length before reading it: a 210-byte file declaring a 2 GB tEXt made it take 2 GB
// (found by the png fuzzer; tests/fuzz/regressions/png), its default chunk limit
// notwithstanding. Walking the chunk lengths first bounds every such allocation by the file.
// Returns the bytes of image data (all IDAT chunks).
std::uint64_t check_chunk_lengths(std::string_view bytes, const std::filesystem::path& file) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t pos = sizeof kPngSignature;
  std::uint64_t image_data = 0;
  while (bytes.size() - pos >= 12) {
    const std::uint64_t length = big_endian_u32(p + pos);
    const std::string type(reinterpret_cast<const char*>(p + pos + 4), 4);
    const std::size_t left = bytes.size() - pos - 12;
    if (length > left) {
      fail(ErrorCode::kFormat, file,
           "corrupt PNG: chunk '" + printable(type, 16) + "' at byte " + std::to_string(pos) +
               " declares " + std::to_string(length) + " bytes, the file has " +
               std::to_string(left) + " left");
    }
    if (type == "IEND") break;
    if (type == "IDAT") image_data += length;
    pos += 12 + static_cast<std::size_t>(length);
  }
  return image_data;
}

// The bytes the image data must inflate to: per row a filter byte and the packed pixels, for
// each of the seven Adam7 passes of an interlaced image (a pass with no pixels has no rows).
// 0 for a colour type libpng will refuse. The caller has checked width x height against the
// cell limit, so nothing here overflows.
std::uint64_t inflated_size(std::uint64_t width, std::uint64_t height, unsigned bit_depth,
                            unsigned color_type, bool interlaced) {
  // Samples per pixel of colour types 0 (grey), 2 (RGB), 3 (palette index), 4 (grey + alpha)
  // and 6 (RGBA); 1 and 5 are not PNG colour types.
  constexpr std::uint64_t kChannels[7] = {1, 0, 3, 1, 2, 0, 4};
  if (color_type > 6 || kChannels[color_type] == 0) return 0;
  const std::uint64_t channels = kChannels[color_type];
  const std::uint64_t bits = channels * bit_depth;
  const auto rows_of = [&](std::uint64_t cols, std::uint64_t rows) {
    return cols == 0 || rows == 0 ? 0 : rows * (1 + (cols * bits + 7) / 8);
  };
  if (!interlaced) return rows_of(width, height);
  // Adam7: first column, first row, column step, row step of each pass.
  constexpr unsigned kPasses[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                      {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  std::uint64_t total = 0;
  for (const auto& pass : kPasses) {
    const auto count = [](std::uint64_t n, unsigned first, unsigned step) {
      return n > first ? (n - first + step - 1) / step : 0;
    };
    total += rows_of(count(width, pass[0], pass[2]), count(height, pass[1], pass[3]));
  }
  return total;
}

// A small file cannot hold a large image (limits.hpp, kMaxInflateRatio): refused before libpng
// or we allocate the rows, which otherwise happened for any size under the cell limit.
void check_image_data(std::string_view bytes, std::uint64_t image_data,
                      const std::filesystem::path& file) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 29 || std::memcmp(p + 12, "IHDR", 4) != 0) return;  // libpng says why
  const std::uint32_t width = big_endian_u32(p + 16);
  const std::uint32_t height = big_endian_u32(p + 20);
  const std::uint64_t needed = inflated_size(width, height, p[24], p[25], p[28] != 0);
  if (needed > kMaxInflateRatio * image_data) {
    fail(ErrorCode::kFormat, file,
         "corrupt PNG: " + std::to_string(image_data) + " bytes of image data cannot hold " +
             std::to_string(width) + " x " + std::to_string(height) + " pixels (" +
             std::to_string(needed) + " bytes inflated; deflate expands at most " +
             std::to_string(kMaxInflateRatio) + "-fold)");
  }
}

[[noreturn]] void fail_png(const std::filesystem::path& file, const PngIo& io) {
  fail(ErrorCode::kFormat, file, std::string("corrupt PNG: ") + io.message);
}

}  // namespace

bool looks_like_png(std::string_view bytes) {
  return bytes.size() >= sizeof kPngSignature &&
         std::memcmp(bytes.data(), kPngSignature, sizeof kPngSignature) == 0;
}

Image decode_png(std::string_view bytes, const std::filesystem::path& file) {
  if (!looks_like_png(bytes)) fail(ErrorCode::kFormat, file, "not a PNG file (bad signature)");
  check_declared_size(bytes, file);
  check_image_data(bytes, check_chunk_lengths(bytes, file), file);

  PngIo io;
  io.data = reinterpret_cast<const unsigned char*>(bytes.data());
  io.size = bytes.size();
  ReadGuard guard;
  guard.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &io, on_error, on_warning);
  if (guard.png == nullptr) fail(ErrorCode::kIo, file, "libpng could not start (out of memory)");
  guard.info = png_create_info_struct(guard.png);
  if (guard.info == nullptr) fail(ErrorCode::kIo, file, "libpng could not start (out of memory)");
  png_set_read_fn(guard.png, &io, read_from_memory);
  // check_grid_size decides what is too large, not libpng's default of 1,000,000 pixels a side.
  png_set_user_limits(guard.png, 0x7fffffffU, 0x7fffffffU);
  // No more than 1000 ancillary chunks (libpng's own default is larger).
  png_set_chunk_cache_max(guard.png, 1000);

  PngLayout layout;
  if (!read_header(guard.png, guard.info, &layout)) fail_png(file, io);
  check_grid_size(layout.width, layout.height, file.string());

  std::vector<unsigned char> pixels(layout.row_bytes * layout.height);
  std::vector<png_bytep> rows(layout.height);
  for (png_uint_32 y = 0; y < layout.height; ++y) rows[y] = pixels.data() + y * layout.row_bytes;
  if (!read_rows(guard.png, guard.info, rows.data())) fail_png(file, io);

  Image image;
  image.width = static_cast<int>(layout.width);
  image.height = static_cast<int>(layout.height);
  image.channels = layout.channels;
  image.max_value = layout.bit_depth == 16 ? 65535 : 255;
  const std::size_t per_row = static_cast<std::size_t>(layout.width) * layout.channels;
  image.samples.resize(per_row * layout.height);
  for (png_uint_32 y = 0; y < layout.height; ++y) {
    const unsigned char* row = rows[y];
    std::uint16_t* dst = image.samples.data() + y * per_row;
    for (std::size_t k = 0; k < per_row; ++k) {
      // PNG stores 16-bit samples most significant byte first.
      dst[k] = layout.bit_depth == 16
                   ? static_cast<std::uint16_t>((row[2 * k] << 8) | row[2 * k + 1])
                   : row[k];
    }
  }
  return image;
}

std::string encode_png(int width, int height, int channels, const std::uint8_t* samples,
                       const std::filesystem::path& file) {
  std::string out;
  PngIo io;
  io.out = &out;
  WriteGuard guard;
  guard.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &io, on_error, on_warning);
  if (guard.png == nullptr) fail(ErrorCode::kIo, file, "libpng could not start (out of memory)");
  guard.info = png_create_info_struct(guard.png);
  if (guard.info == nullptr) fail(ErrorCode::kIo, file, "libpng could not start (out of memory)");
  png_set_write_fn(guard.png, &io, write_to_memory, flush_nothing);

  const std::size_t row_bytes = static_cast<std::size_t>(width) * channels;
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    // libpng copies each row before filtering it, so the input is never written to.
    rows[y] = const_cast<png_bytep>(samples + static_cast<std::size_t>(y) * row_bytes);
  }
  const int color_type = channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY;
  if (!write_rows(guard.png, guard.info, static_cast<png_uint_32>(width),
                  static_cast<png_uint_32>(height), color_type, rows.data())) {
    fail(ErrorCode::kIo, file, std::string("PNG encoding failed: ") + io.message);
  }
  return out;
}

}  // namespace ghpf::io::detail
