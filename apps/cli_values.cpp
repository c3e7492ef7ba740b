// SPDX-License-Identifier: Apache-2.0
#include "cli_values.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <system_error>

#include "ghpf/error.hpp"
#include "ghpf/printable.hpp"

namespace ghpf::cli {

const CLI::Validator kCount(
    [](const std::string& text) {
      long long value = -1;
      const std::string_view t = trim(text);
      const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
      const bool ok = ec == std::errc() && end == t.data() + t.size() && value >= 0 &&
                      value <= std::numeric_limits<int>::max();
      return ok ? std::string()
                : "must be a whole number from 0 to " +
                      std::to_string(std::numeric_limits<int>::max()) + ", got '" +
                      printable(text, kEchoBytes) + "'";
    },
    "COUNT");

const CLI::Validator kNonNegative(
    [](const std::string& text) {
      double value = -1.0;
      const bool ok =
          CLI::detail::lexical_cast(text, value) && value >= 0.0 && std::isfinite(value);
      return ok ? std::string()
                : "must be a number >= 0, got '" + printable(text, kEchoBytes) + "'";
    },
    "NONNEGATIVE");

const CLI::Validator kNotEmpty(
    [](const std::string& text) {
      return trim(text).empty() ? std::string("must not be empty") : std::string();
    },
    "NOT EMPTY");

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

namespace {

// from_chars rather than stod: it neither skips garbage nor depends on the C locale, so
// "1,x" and "1.5e" are rejected instead of being read as 1 and 1.5.
template <class T>
std::optional<T> parse_number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  T value{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return value;
}

template <class T>
std::pair<T, T> parse_pair(std::string_view text, std::string_view option, const char* shape) {
  const auto usage = [&] {
    return Error(ErrorCode::kUsage,
                 std::string(option) + ": expected " + shape + ", got '" + std::string(text) + "'");
  };
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) throw usage();
  const auto a = parse_number<T>(text.substr(0, comma));
  const auto b = parse_number<T>(text.substr(comma + 1));
  if (!a || !b) throw usage();
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(*a) || !std::isfinite(*b)) throw usage();
  }
  return {*a, *b};
}

// Exactly three comma-separated numbers.
template <class T>
std::array<T, 3> parse_triple(std::string_view text, std::string_view option, const char* shape) {
  const auto usage = [&] {
    return Error(ErrorCode::kUsage,
                 std::string(option) + ": expected " + shape + ", got '" + std::string(text) + "'");
  };
  std::array<T, 3> out{};
  std::size_t from = 0;
  for (std::size_t n = 0; n < 3; ++n) {
    const std::size_t comma = n < 2 ? text.find(',', from) : text.size();
    if (comma == std::string_view::npos) throw usage();
    const auto v = parse_number<T>(text.substr(from, comma - from));
    if (!v) throw usage();
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(*v)) throw usage();
    }
    out[n] = *v;
    from = comma + 1;
  }
  return out;
}

}  // namespace

Vec3 parse_point3(std::string_view text, std::string_view option) {
  const auto p = parse_triple<double>(text, option, "X,Y,Z in metres");
  return {p[0], p[1], p[2]};
}

VoxelIndex parse_voxel(std::string_view text, std::string_view option) {
  const auto c = parse_triple<int>(text, option, "I,J,K (column, row from the south, layer)");
  return {c[0], c[1], c[2]};
}

Vec2 parse_point(std::string_view text, std::string_view option) {
  const auto [x, y] = parse_pair<double>(text, option, "X,Y in metres");
  return {x, y};
}

CellIndex parse_cell(std::string_view text, std::string_view option) {
  const auto [i, j] = parse_pair<int>(text, option, "I,J (column, row from the south)");
  return {i, j};
}

std::string lower_extension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void check_output_file(const std::filesystem::path& file, std::string_view option,
                       std::initializer_list<std::string_view> extensions) {
  const std::string ext = lower_extension(file);
  if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
    std::string allowed;
    for (std::string_view e : extensions)
      allowed += (allowed.empty() ? "" : " or ") + std::string(e);
    throw Error(ErrorCode::kUsage,
                std::string(option) + ": '" + file.string() + "' must end in " + allowed);
  }
  // The writers are atomic, but finding a missing folder only after a long solve wastes it.
  std::error_code ec;
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
  if (!std::filesystem::is_directory(folder, ec)) {
    throw Error(ErrorCode::kIo, std::string(option) + ": cannot write '" + file.string() +
                                    "': folder '" + folder.string() + "' does not exist");
  }
  if (std::filesystem::is_directory(file, ec)) {
    throw Error(ErrorCode::kIo,
                std::string(option) + ": cannot write '" + file.string() + "': it is a folder");
  }
}

}  // namespace ghpf::cli
