// SPDX-License-Identifier: Apache-2.0
// VTK legacy STRUCTURED_POINTS files: volumes in (P), voxel fields out (V, u, states).
#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>

#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/vtk.hpp"
#include "ghpf/limits.hpp"
#include "io_error.hpp"
#include "text_parse.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;

std::string shortest(double v) {
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), ec == std::errc{} ? end : buf.data());
}

// Legacy VTK binary data is big-endian whatever the host.
void put_big_endian(double v, char* out) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  for (int b = 0; b < 8; ++b) out[b] = static_cast<char>((bits >> (8 * (7 - b))) & 0xff);
}

struct ScalarType {
  const char* name;
  std::size_t size;
};
constexpr ScalarType kTypes[] = {{"unsigned_char", 1}, {"char", 1},         {"unsigned_short", 2},
                                 {"short", 2},         {"unsigned_int", 4}, {"int", 4},
                                 {"float", 4},         {"double", 8}};

// Reads the file's text part by part: header lines, then ASCII tokens or raw binary bytes.
class VtkReader {
 public:
  VtkReader(const fs::path& path) : path_(path), text_(read_file(path)) {}

  // The next non-empty line, trimmed; fails at the end of the file with `expect`.
  std::string_view line(const char* expect) {
    while (pos_ < text_.size()) {
      const std::size_t end = text_.find('\n', pos_);
      const std::size_t stop = end == std::string::npos ? text_.size() : end;
      const std::string_view l = detail::trim(std::string_view(text_).substr(pos_, stop - pos_));
      pos_ = end == std::string::npos ? text_.size() : end + 1;
      ++line_no_;
      if (!l.empty()) return l;
    }
    fail(std::string("unexpected end of file, expected ") + expect);
  }
  std::optional<std::string_view> peek_line() {
    const std::size_t saved = pos_;
    const long saved_line = line_no_;
    std::optional<std::string_view> l;
    if (at_end()) return l;
    l = line("");
    pos_ = saved;
    line_no_ = saved_line;
    return l;
  }
  bool at_end() const { return detail::trim(std::string_view(text_).substr(pos_)).empty(); }
  [[noreturn]] void fail(const std::string& what) const {
    detail::fail_at(ErrorCode::kFormat, path_, line_no_, what);
  }

  // `count` values of `type`, ASCII tokens or big-endian binary.
  void values(bool binary, const ScalarType& type, std::size_t count, double* out) {
    if (binary) {
      const std::size_t bytes = count * type.size;
      if (text_.size() - pos_ < bytes) fail("truncated binary data");
      const auto* p = reinterpret_cast<const unsigned char*>(text_.data() + pos_);
      for (std::size_t n = 0; n < count; ++n, p += type.size) {
        std::uint64_t bits = 0;
        for (std::size_t b = 0; b < type.size; ++b) bits = (bits << 8) | p[b];
        out[n] = decode(type, bits);
      }
      pos_ += bytes;
      return;
    }
    for (std::size_t n = 0; n < count; ++n) {
      const std::string_view token = next_token();
      const auto v = detail::parse_double(token);
      if (!v) fail("bad ASCII value '" + std::string(token) + "'");
      out[n] = *v;
    }
  }
  void skip(bool binary, const ScalarType& type, std::size_t count) {
    if (binary) {
      if (text_.size() - pos_ < count * type.size) fail("truncated binary data");
      pos_ += count * type.size;
      return;
    }
    for (std::size_t n = 0; n < count; ++n) next_token();
  }

 private:
  std::string_view next_token() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_no_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    if (start == pos_) fail("truncated ASCII data");
    return std::string_view(text_).substr(start, pos_ - start);
  }
  static double decode(const ScalarType& type, std::uint64_t bits) {
    const std::string_view name = type.name;
    if (name == "double") return std::bit_cast<double>(bits);
    if (name == "float") return std::bit_cast<float>(static_cast<std::uint32_t>(bits));
    if (name == "char") return static_cast<std::int8_t>(static_cast<std::uint8_t>(bits));
    if (name == "short") return static_cast<std::int16_t>(static_cast<std::uint16_t>(bits));
    if (name == "int") return static_cast<std::int32_t>(static_cast<std::uint32_t>(bits));
    return static_cast<double>(bits);  // the unsigned types
  }

  const fs::path& path_;
  std::string text_;
  std::size_t pos_ = 0;
  long line_no_ = 0;
};

const ScalarType& scalar_type(VtkReader& in, std::string_view name) {
  for (const ScalarType& t : kTypes) {
    if (name == t.name) return t;
  }
  in.fail("unsupported data type '" + std::string(name) + "'");
}

std::array<double, 3> three_numbers(VtkReader& in, const std::vector<std::string_view>& f) {
  const std::string keyword(f[0]);
  if (f.size() != 4) in.fail(keyword + " needs three numbers");
  std::array<double, 3> out{};
  for (std::size_t a = 0; a < 3; ++a) {
    const auto v = detail::parse_double(f[a + 1]);
    if (!v) in.fail(keyword + ": bad number '" + std::string(f[a + 1]) + "'");
    out[a] = *v;
  }
  return out;
}

}  // namespace

void write_vtk_volume(const fs::path& path, const VolumeGeometry& g,
                      const std::vector<VtkCellArray>& arrays, const std::string& title) {
  std::string header = "# vtk DataFile Version 3.0\n" + detail::one_line(title) +
                       "\nBINARY\nDATASET STRUCTURED_POINTS\n";
  header += "DIMENSIONS " + std::to_string(g.nx + 1) + " " + std::to_string(g.ny + 1) + " " +
            std::to_string(g.nz + 1) + "\n";
  header += "ORIGIN " + shortest(g.origin.x) + " " + shortest(g.origin.y) + " " +
            shortest(g.origin.z) + "\n";
  const std::string h = shortest(g.resolution);
  header += "SPACING " + h + " " + h + " " + h + "\n";
  header += "CELL_DATA " + std::to_string(g.cell_count()) + "\n";
  write_file_atomically(path, [&](std::ostream& out) {
    out << header;
    for (const VtkCellArray& a : arrays) {
      if (a.components == 1) {
        out << "SCALARS " << a.name << " double 1\nLOOKUP_TABLE default\n";
      } else {
        out << "VECTORS " << a.name << " double\n";
      }
      constexpr std::size_t kBlock = 4096;
      std::vector<char> buffer(kBlock * 8 * 3);
      double value[3];
      std::size_t used = 0;
      for (std::size_t n = 0; n < g.cell_count(); ++n) {
        a.value(n, value);
        for (int c = 0; c < a.components; ++c, used += 8) put_big_endian(value[c], &buffer[used]);
        if (used + 24 > buffer.size()) {
          out.write(buffer.data(), static_cast<std::streamsize>(used));
          used = 0;
        }
      }
      out.write(buffer.data(), static_cast<std::streamsize>(used));
      out << "\n";
    }
  });
}

FitnessVolume read_vtk_fitness(const fs::path& path) {
  VtkReader in(path);
  if (in.line("the '# vtk DataFile' line").rfind("# vtk DataFile", 0) != 0) {
    in.fail("not a legacy VTK file (expected '# vtk DataFile Version ...')");
  }
  in.line("a title");
  const std::string_view encoding = in.line("ASCII or BINARY");
  if (encoding != "ASCII" && encoding != "BINARY") in.fail("expected ASCII or BINARY");
  const bool binary = encoding == "BINARY";
  const auto dataset = detail::split_whitespace(in.line("DATASET STRUCTURED_POINTS"));
  if (dataset.size() != 2 || dataset[0] != "DATASET" || dataset[1] != "STRUCTURED_POINTS") {
    in.fail("only DATASET STRUCTURED_POINTS (image data) is supported");
  }
  std::optional<std::array<double, 3>> dims, origin, spacing;
  std::optional<std::pair<bool, std::size_t>> section;  // (cell data?, count)
  while (!section) {
    const auto f = detail::split_whitespace(in.line("CELL_DATA or POINT_DATA"));
    if (f[0] == "DIMENSIONS") {
      dims = three_numbers(in, f);
    } else if (f[0] == "ORIGIN") {
      origin = three_numbers(in, f);
    } else if (f[0] == "SPACING" || f[0] == "ASPECT_RATIO") {
      spacing = three_numbers(in, f);
    } else if ((f[0] == "CELL_DATA" || f[0] == "POINT_DATA") && f.size() == 2) {
      const auto n = detail::parse_int(f[1]);
      if (!n || *n <= 0) in.fail("bad " + std::string(f[0]) + " count");
      section = {f[0] == "CELL_DATA", static_cast<std::size_t>(*n)};
    } else {
      in.fail("unexpected '" + std::string(f[0]) + "' in the STRUCTURED_POINTS header");
    }
  }
  if (!dims || !spacing) in.fail("DIMENSIONS and SPACING must come before the data");
  const bool cells = section->first;
  std::int64_t n[3];
  for (int a = 0; a < 3; ++a) {
    const double d = (*dims)[static_cast<std::size_t>(a)];
    if (!(d >= 1 && d == std::floor(d) && d < 2e9)) in.fail("DIMENSIONS must be positive integers");
    n[a] = static_cast<std::int64_t>(d) - (cells ? 1 : 0);
  }
  check_volume_size(n[0], n[1], n[2], path.string());
  const std::array<double, 3> h = *spacing;
  if (!(h[0] > 0.0) || h[0] != h[1] || h[0] != h[2]) {
    detail::fail(ErrorCode::kInvalidMap, path,
                 "SPACING must be one positive number on all three axes (cubic voxels)");
  }
  VolumeGeometry g;
  g.nx = static_cast<int>(n[0]);
  g.ny = static_cast<int>(n[1]);
  g.nz = static_cast<int>(n[2]);
  g.resolution = h[0];
  const std::array<double, 3> o = origin.value_or(std::array<double, 3>{0.0, 0.0, 0.0});
  // Points at voxel centres (POINT_DATA): the volume's corner lies half a voxel below.
  const double shift = cells ? 0.0 : 0.5 * h[0];
  g.origin = {o[0] - shift, o[1] - shift, o[2] - shift};
  if (section->second != g.cell_count()) {
    in.fail(std::string(cells ? "CELL_DATA" : "POINT_DATA") + " count " +
            std::to_string(section->second) + " does not match DIMENSIONS (" +
            std::to_string(g.cell_count()) + ")");
  }
  // The array named P, else the first one-component SCALARS.
  std::optional<FitnessVolume> chosen;
  std::optional<FitnessVolume> first;
  while (!in.at_end()) {
    const auto f = detail::split_whitespace(in.line("an array"));
    int components = 0;
    std::string name;
    const ScalarType* type = nullptr;
    if (f[0] == "SCALARS" && (f.size() == 3 || f.size() == 4)) {
      name = std::string(f[1]);
      type = &scalar_type(in, f[2]);
      components = 1;
      if (f.size() == 4) {
        const auto c = detail::parse_int(f[3]);
        if (!c || *c < 1 || *c > 4) in.fail("SCALARS: bad number of components");
        components = static_cast<int>(*c);
      }
      const auto next = in.peek_line();
      if (next && next->rfind("LOOKUP_TABLE", 0) == 0) in.line("LOOKUP_TABLE");
    } else if ((f[0] == "VECTORS" || f[0] == "NORMALS") && f.size() == 3) {
      name = std::string(f[1]);
      type = &scalar_type(in, f[2]);
      components = 3;
    } else if (f[0] == "CELL_DATA" || f[0] == "POINT_DATA") {
      break;  // the other section: its arrays do not describe voxels of this layout
    } else {
      in.fail("unsupported attribute '" + std::string(f[0]) + "' (SCALARS and VECTORS are read)");
    }
    const std::size_t count = g.cell_count() * static_cast<std::size_t>(components);
    const bool wanted = components == 1 && !chosen && (name == "P" || !first);
    if (!wanted) {
      in.skip(binary, *type, count);
      continue;
    }
    FitnessVolume p(g, 0.0);
    in.values(binary, *type, count, p.storage().data());
    (name == "P" ? chosen : first) = std::move(p);
  }
  if (chosen) return std::move(*chosen);
  if (first) return std::move(*first);
  detail::fail(ErrorCode::kFormat, path, "no one-component SCALARS array to read P from");
}

}  // namespace ghpf::io
