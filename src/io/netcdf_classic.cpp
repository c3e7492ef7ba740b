// SPDX-License-Identifier: Apache-2.0
// The NetCDF classic header (CDF-1, CDF-2, CDF-5; the format of Unidata's "NetCDF Classic and
// 64-bit Offset Format" and "CDF-5" specifications) walked with every length bounded by the
// file, before libnetcdf trusts it.
#include "netcdf_classic.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "io_error.hpp"

namespace ghpf::io::detail {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kAbsent = 0;
constexpr std::uint64_t kDimensionTag = 10;
constexpr std::uint64_t kVariableTag = 11;
constexpr std::uint64_t kAttributeTag = 12;

// Bytes of one value of each nc_type (1 byte ... 11 uint64); 0 for a type that does not exist.
std::uint64_t type_size(std::uint64_t type) {
  constexpr std::uint64_t kSizes[12] = {0, 1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8};
  return type < 12 ? kSizes[type] : 0;
}

std::uint64_t padded(std::uint64_t n) {
  return n + (4 - n % 4) % 4;
}

class Header {
 public:
  Header(const fs::path& file, std::uint64_t size, int version)
      : file_(file), in_(file, std::ios::binary), size_(size), version_(version) {
    if (!in_) fail(ErrorCode::kIo, file_, "cannot open");
  }

  std::uint64_t left() const { return size_ - pos_; }
  std::uint64_t position() const { return pos_; }
  std::uint64_t size() const { return size_; }

  std::uint64_t u32() { return big_endian(4); }
  // NON_NEG: a count or length, 8 bytes in CDF-5.
  std::uint64_t count() { return big_endian(version_ == 5 ? 8 : 4); }
  // OFFSET: where a variable's data begins, 8 bytes but in CDF-1.
  std::uint64_t offset() { return big_endian(version_ == 1 ? 4 : 8); }
  std::uint64_t count_bytes() const { return version_ == 5 ? 8 : 4; }

  // A name: its first bytes, for messages, and the rest skipped.
  std::string name(const std::string& what) {
    const std::uint64_t at = pos_;
    const std::uint64_t n = count();
    if (n > left() || padded(n) > left()) too_long(what, n, at);
    std::string shown(static_cast<std::size_t>(std::min<std::uint64_t>(n, 64)), '\0');
    if (!in_.read(shown.data(), static_cast<std::streamsize>(shown.size()))) {
      fail(ErrorCode::kIo, file_, "cannot read");
    }
    pos_ += padded(n);
    in_.seekg(static_cast<std::streamoff>(pos_));
    return shown;
  }

  // Skips `bytes` and the padding to a multiple of 4 that follows them.
  void skip(std::uint64_t bytes, const std::string& what) {
    if (bytes > left() || padded(bytes) > left()) too_long(what, bytes, pos_);
    pos_ += padded(bytes);
    in_.seekg(static_cast<std::streamoff>(pos_));
  }

  // A list of `n` items of at least `each` bytes apiece must fit in the rest of the file.
  void check_list(std::uint64_t n, std::uint64_t each, const std::string& what) {
    if (n > left() / each) {
      fail(ErrorCode::kFormat, file_,
           "corrupt NetCDF header: " + std::to_string(n) + " " + what + " at byte " +
               std::to_string(pos_) + " cannot fit in the " + std::to_string(left()) +
               " bytes left");
    }
  }

  // `at`: where the length was read.
  [[noreturn]] void too_long(const std::string& what, std::uint64_t bytes, std::uint64_t at) const {
    fail(ErrorCode::kFormat, file_,
         "corrupt NetCDF header: " + what + " at byte " + std::to_string(at) + " declares " +
             std::to_string(bytes) + " bytes, the file has " + std::to_string(left()) + " left");
  }

  const fs::path& file() const { return file_; }

 private:
  std::uint64_t big_endian(int bytes) {
    if (static_cast<std::uint64_t>(bytes) > left()) {
      fail(ErrorCode::kFormat, file_, "corrupt NetCDF header: the file ends inside its header");
    }
    unsigned char b[8] = {};
    if (!in_.read(reinterpret_cast<char*>(b), bytes)) fail(ErrorCode::kIo, file_, "cannot read");
    pos_ += static_cast<std::uint64_t>(bytes);
    std::uint64_t v = 0;
    for (int k = 0; k < bytes; ++k) v = (v << 8) | b[k];
    return v;
  }

  const fs::path& file_;
  std::ifstream in_;
  std::uint64_t size_;
  std::uint64_t pos_ = 0;
  int version_;
};

// A list's tag and length: ABSENT (two zeros) or `tag` and the number of items.
std::uint64_t list_length(Header& h, std::uint64_t tag, const char* what) {
  const std::uint64_t found = h.u32();
  const std::uint64_t n = h.count();
  if (found == kAbsent && n == 0) return 0;
  if (found != tag) {
    fail(ErrorCode::kFormat, h.file(),
         std::string("corrupt NetCDF header: no ") + what + " list at byte " +
             std::to_string(h.position() - 4 - h.count_bytes()));
  }
  return n;
}

void skip_attributes(Header& h) {
  const std::uint64_t n = list_length(h, kAttributeTag, "attribute");
  h.check_list(n, 2 * h.count_bytes() + 4, "attributes");
  for (std::uint64_t k = 0; k < n; ++k) {
    h.name("an attribute name");
    const std::uint64_t size = type_size(h.u32());
    if (size == 0) fail(ErrorCode::kFormat, h.file(), "corrupt NetCDF header: unknown nc_type");
    const std::uint64_t at = h.position();
    const std::uint64_t values = h.count();
    if (values > h.left() / size) {
      fail(ErrorCode::kFormat, h.file(),
           "corrupt NetCDF header: an attribute at byte " + std::to_string(at) + " declares " +
               std::to_string(values) + " values of " + std::to_string(size) +
               " bytes, the file has " + std::to_string(h.left()) + " left");
    }
    h.skip(values * size, "an attribute's values");
  }
}

}  // namespace

void check_netcdf_classic_header(const fs::path& file) {
  std::error_code error;
  const std::uint64_t size = fs::file_size(file, error);
  if (error) return;  // libnetcdf says why it cannot open it
  int version = 0;
  {
    std::ifstream in(file, std::ios::binary);
    char magic[4] = {};
    if (!in.read(magic, 4) || magic[0] != 'C' || magic[1] != 'D' || magic[2] != 'F') return;
    version = magic[3];
    if (version != 1 && version != 2 && version != 5) return;  // libnetcdf says what it is
  }
  Header h(file, size, version);
  h.skip(4, "the magic number");
  const std::uint64_t records = h.count();
  const bool streaming = records == (version == 5 ? ~std::uint64_t{0} : 0xffffffffu);

  const std::uint64_t dims = list_length(h, kDimensionTag, "dimension");
  h.check_list(dims, 2 * h.count_bytes(), "dimensions");
  std::vector<std::uint64_t> lengths;
  for (std::uint64_t k = 0; k < dims; ++k) {
    h.name("a dimension name");
    lengths.push_back(h.count());  // 0: the record (unlimited) dimension
  }
  skip_attributes(h);

  const std::uint64_t vars = list_length(h, kVariableTag, "variable");
  const std::uint64_t offset_bytes = version == 1 ? 4 : 8;
  // Name, rank, attribute list, nc_type, vsize and begin: at least this many bytes each.
  h.check_list(vars, 4 * h.count_bytes() + 8 + offset_bytes, "variables");
  for (std::uint64_t k = 0; k < vars; ++k) {
    const std::string name = h.name("a variable name");
    const std::uint64_t rank = h.count();
    h.check_list(rank, h.count_bytes(), "dimensions of a variable");
    std::vector<std::uint64_t> ids;
    for (std::uint64_t d = 0; d < rank; ++d) ids.push_back(h.count());
    skip_attributes(h);
    const std::uint64_t bytes_each = type_size(h.u32());
    h.count();  // vsize: derived from the shape below instead (it saturates for large ones)
    const std::uint64_t begin = h.offset();
    if (bytes_each == 0) {
      fail(ErrorCode::kFormat, file, "corrupt NetCDF header: a variable of unknown nc_type");
    }
    // The variable's data (one record's worth per record for a record variable) must lie
    // in the file; the product saturates at the file size so nothing overflows.
    std::uint64_t data = bytes_each;
    bool record = false;
    for (std::uint64_t d = 0; d < rank; ++d) {
      if (ids[d] >= lengths.size()) {
        fail(ErrorCode::kFormat, file,
             "corrupt NetCDF header: a variable names dimension " + std::to_string(ids[d]) +
                 " of " + std::to_string(lengths.size()));
      }
      const std::uint64_t n = lengths[ids[d]];
      if (n == 0 && d == 0) {
        record = true;
        continue;
      }
      data = n != 0 && data > size / n ? size + 1 : data * n;
    }
    if (record) {
      data = streaming || records == 0 ? 0 : data > size / records ? size + 1 : data * records;
    }
    if (begin > size || data > size - begin) {
      fail(ErrorCode::kFormat, file,
           "corrupt NetCDF header: the data of variable '" + printable(name, 64) + "' (from byte " +
               std::to_string(begin) + ", " +
               (data > size ? "more than " + std::to_string(size) : std::to_string(data)) +
               " bytes) runs past the end of the file (" + std::to_string(size) + " bytes)");
    }
  }
}

}  // namespace ghpf::io::detail
