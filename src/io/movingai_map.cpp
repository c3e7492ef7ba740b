// SPDX-License-Identifier: Apache-2.0
// MovingAI .map files: "type octile", "height H", "width W", "map", then H rows of W characters.
#include <string>

#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/movingai.hpp"
#include "ghpf/limits.hpp"
#include "io_error.hpp"
#include "text_parse.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;

// Passable terrain per the MovingAI legend: '.' ground, 'G' ground, 'S' swamp. Out of bounds
// '@' 'O', trees 'T', water 'W' are blocked. nullopt for a character outside the legend.
std::optional<double> fitness_of(char c) {
  switch (c) {
    case '.':
    case 'G':
    case 'S':
      return 1.0;
    case '@':
    case 'O':
    case 'T':
    case 'W':
      return 0.0;
    default:
      return std::nullopt;
  }
}

std::string printable(char c) {
  if (c >= 0x20 && c < 0x7f) return std::string("'") + c + "'";
  return "byte " + std::to_string(static_cast<unsigned char>(c));
}

struct Header {
  std::int64_t height = -1;
  std::int64_t width = -1;
  std::size_t first_row_line = 0;  // index into the lines
};

Header read_header(const std::vector<std::string_view>& lines, const fs::path& file) {
  Header h;
  bool typed = false;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const std::string_view line = detail::trim(lines[n]);
    const long line_no = static_cast<long>(n) + 1;
    if (line == "map") {
      if (!typed) detail::fail_at(ErrorCode::kFormat, file, line_no, "missing 'type octile' line");
      if (h.height < 0) detail::fail_at(ErrorCode::kFormat, file, line_no, "missing 'height' line");
      if (h.width < 0) detail::fail_at(ErrorCode::kFormat, file, line_no, "missing 'width' line");
      h.first_row_line = n + 1;
      return h;
    }
    const auto fields = detail::split_whitespace(line);
    if (fields.size() != 2) {
      detail::fail_at(ErrorCode::kFormat, file, line_no,
                      "bad header line '" + std::string(line) +
                          "' (expected 'type octile', 'height H', 'width W' or 'map')");
    }
    if (fields[0] == "type") {
      if (fields[1] != "octile") {
        detail::fail_at(ErrorCode::kFormat, file, line_no,
                        "map type '" + std::string(fields[1]) + "' is not supported (only octile)");
      }
      typed = true;
    } else if (fields[0] == "height" || fields[0] == "width") {
      const auto value = detail::parse_int(fields[1]);
      if (!value || *value <= 0) {
        detail::fail_at(
            ErrorCode::kFormat, file, line_no,
            std::string(fields[0]) + " '" + std::string(fields[1]) + "' is not a positive integer");
      }
      (fields[0] == "height" ? h.height : h.width) = *value;
    } else {
      detail::fail_at(ErrorCode::kFormat, file, line_no,
                      "unknown header key '" + std::string(fields[0]) + "'");
    }
  }
  detail::fail(ErrorCode::kFormat, file, "no 'map' line: the header never ends");
}

}  // namespace

FitnessMap read_movingai_map(const fs::path& path) {
  const std::string text = read_file(path);
  const auto lines = detail::split_lines(text);
  const Header h = read_header(lines, path);
  check_grid_size(h.width, h.height, path.string());

  const std::size_t rows_present = lines.size() - h.first_row_line;
  if (rows_present < static_cast<std::size_t>(h.height)) {
    detail::fail(ErrorCode::kFormat, path,
                 "truncated: header says height " + std::to_string(h.height) + " but only " +
                     std::to_string(rows_present) + " rows follow");
  }
  GridGeometry geometry;
  geometry.nx = static_cast<int>(h.width);
  geometry.ny = static_cast<int>(h.height);
  FitnessMap p(geometry, 0.0);
  for (int row = 0; row < geometry.ny; ++row) {
    const std::size_t n = h.first_row_line + static_cast<std::size_t>(row);
    const std::string_view line = lines[n];
    const long line_no = static_cast<long>(n) + 1;
    if (line.size() != static_cast<std::size_t>(geometry.nx)) {
      detail::fail_at(ErrorCode::kFormat, path, line_no,
                      "row " + std::to_string(row) + " has " + std::to_string(line.size()) +
                          " characters; the header says width " + std::to_string(geometry.nx));
    }
    const int j = geometry.ny - 1 - row;  // file row 0 is the top, field row 0 the south edge
    for (int i = 0; i < geometry.nx; ++i) {
      const auto value = fitness_of(line[static_cast<std::size_t>(i)]);
      if (!value) {
        detail::fail_at(ErrorCode::kFormat, path, line_no,
                        "unknown terrain " + printable(line[static_cast<std::size_t>(i)]) +
                            " at column " + std::to_string(i + 1));
      }
      p(i, j) = *value;
    }
  }
  for (std::size_t n = h.first_row_line + static_cast<std::size_t>(geometry.ny); n < lines.size();
       ++n) {
    if (!detail::trim(lines[n]).empty()) {
      detail::fail_at(ErrorCode::kFormat, path, static_cast<long>(n) + 1,
                      "more rows than the header's height " + std::to_string(geometry.ny));
    }
  }
  return p;
}

}  // namespace ghpf::io
