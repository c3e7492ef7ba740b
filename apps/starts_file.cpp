// SPDX-License-Identifier: Apache-2.0
#include "starts_file.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <string_view>

#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/atomic_file.hpp"
#include "ghpf/printable.hpp"

namespace ghpf::cli {
namespace {

bool is_header(std::string_view s) {
  std::string folded;
  for (const char ch : s) {
    if (!std::isspace(static_cast<unsigned char>(ch)))
      folded += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return folded == "x,y";
}

}  // namespace

std::vector<StartLine> read_starts(const std::string& file) {
  const std::string bytes = io::read_file(file);
  std::vector<StartLine> starts;
  std::istringstream in(bytes);
  std::string raw;
  int line = 0;
  bool first = true;
  while (std::getline(in, raw)) {
    ++line;
    const std::string_view text = trim(raw);
    if (text.empty() || text.front() == '#') continue;
    if (first && is_header(text)) {
      first = false;
      continue;
    }
    first = false;
    try {
      starts.push_back({parse_point(text, "start"), line});
    } catch (const Error&) {
      const std::string shown = printable(text, kEchoBytes);
      throw Error(ErrorCode::kFormat, "--starts " + file + " line " + std::to_string(line) +
                                          ": expected 'x,y' in metres, got '" + shown + "'");
    }
  }
  if (starts.empty()) {
    throw Error(ErrorCode::kFormat, "--starts " + file +
                                        ": no start in the file (one 'x,y' "
                                        "line in metres per start)");
  }
  return starts;
}

}  // namespace ghpf::cli
