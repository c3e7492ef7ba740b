// SPDX-License-Identifier: Apache-2.0
// MovingAI .scen problem sets: "version 1" (tab separated) or "version 1.0" (spaces), then
// "bucket map width height start_x start_y goal_x goal_y optimal_length" per line.
#include <string>

#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/movingai.hpp"
#include "io_error.hpp"
#include "text_parse.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kFields = 9;

// Map names may hold spaces in tab-separated files, so tabs win when a line has them.
std::vector<std::string_view> fields_of(std::string_view line) {
  if (line.find('\t') != std::string_view::npos) {
    auto fields = detail::split_on(line, '\t');
    for (auto& f : fields) f = detail::trim(f);
    while (!fields.empty() && fields.back().empty()) fields.pop_back();
    return fields;
  }
  return detail::split_whitespace(line);
}

int int_field(std::string_view text, const char* name, const fs::path& file, long line) {
  const auto value = detail::parse_int(text);
  if (!value || *value < 0 || *value > 1'000'000'000) {
    detail::fail_at(
        ErrorCode::kFormat, file, line,
        std::string(name) + " '" + std::string(text) + "' is not a non-negative integer");
  }
  return static_cast<int>(*value);
}

ScenarioEntry parse_entry(std::string_view line, const fs::path& file, long line_no) {
  const auto f = fields_of(line);
  if (f.size() != kFields) {
    detail::fail_at(ErrorCode::kFormat, file, line_no,
                    "expected 9 fields (bucket map width height start_x start_y goal_x goal_y "
                    "optimal_length), found " +
                        std::to_string(f.size()));
  }
  ScenarioEntry e;
  e.bucket = int_field(f[0], "bucket", file, line_no);
  e.map = std::string(f[1]);
  e.width = int_field(f[2], "width", file, line_no);
  e.height = int_field(f[3], "height", file, line_no);
  e.start_x = int_field(f[4], "start_x", file, line_no);
  e.start_y = int_field(f[5], "start_y", file, line_no);
  e.goal_x = int_field(f[6], "goal_x", file, line_no);
  e.goal_y = int_field(f[7], "goal_y", file, line_no);
  const auto length = detail::parse_double(f[8]);
  if (!length || *length < 0.0) {
    detail::fail_at(ErrorCode::kFormat, file, line_no,
                    "optimal_length '" + std::string(f[8]) + "' is not a non-negative number");
  }
  e.optimal_length = *length;
  if (e.width <= 0 || e.height <= 0 || e.start_x >= e.width || e.goal_x >= e.width ||
      e.start_y >= e.height || e.goal_y >= e.height) {
    detail::fail_at(ErrorCode::kFormat, file, line_no,
                    "start or goal lies outside the " + std::to_string(e.width) + " x " +
                        std::to_string(e.height) + " map");
  }
  return e;
}

}  // namespace

std::vector<ScenarioEntry> read_movingai_scen(const fs::path& path) {
  const std::string text = read_file(path);
  const auto lines = detail::split_lines(text);
  if (lines.empty()) detail::fail(ErrorCode::kFormat, path, "empty file, expected 'version 1'");
  const auto version = detail::split_whitespace(lines[0]);
  if (version.size() != 2 || version[0] != "version" ||
      (version[1] != "1" && version[1] != "1.0")) {
    detail::fail_at(ErrorCode::kFormat, path, 1,
                    "expected 'version 1' or 'version 1.0', found '" +
                        std::string(detail::trim(lines[0])) + "'");
  }
  std::vector<ScenarioEntry> entries;
  for (std::size_t n = 1; n < lines.size(); ++n) {
    if (detail::trim(lines[n]).empty()) continue;
    entries.push_back(parse_entry(lines[n], path, static_cast<long>(n) + 1));
  }
  return entries;
}

CellIndex scenario_start_cell(const ScenarioEntry& e) {
  return {e.start_x, e.height - 1 - e.start_y};
}

CellIndex scenario_goal_cell(const ScenarioEntry& e) {
  return {e.goal_x, e.height - 1 - e.goal_y};
}

}  // namespace ghpf::io
