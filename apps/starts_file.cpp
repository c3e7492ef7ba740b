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

// What a line holds, as the messages say it.
template <int D>
constexpr const char* kLineShape = D == 2 ? "x,y" : "x,y,z";

template <int D>
Vec<D> parse_start(std::string_view text) {
  if constexpr (D == 2) {
    return parse_point(text, "start");
  } else {
    return parse_point3(text, "start");
  }
}

bool is_header(std::string_view s, std::string_view shape) {
  std::string folded;
  for (const char ch : s) {
    if (!std::isspace(static_cast<unsigned char>(ch)))
      folded += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return folded == shape;
}

}  // namespace

template <int D>
std::vector<BasicStartLine<D>> read_starts(const std::string& file) {
  const std::string bytes = io::read_file(file);
  std::vector<BasicStartLine<D>> starts;
  std::istringstream in(bytes);
  std::string raw;
  int line = 0;
  bool first = true;
  while (std::getline(in, raw)) {
    ++line;
    const std::string_view text = trim(raw);
    if (text.empty() || text.front() == '#') continue;
    if (first && is_header(text, kLineShape<D>)) {
      first = false;
      continue;
    }
    first = false;
    try {
      starts.push_back({parse_start<D>(text), line});
    } catch (const Error&) {
      const std::string shown = printable(text, kEchoBytes);
      throw Error(ErrorCode::kFormat, "--starts " + file + " line " + std::to_string(line) +
                                          ": expected '" + kLineShape<D> + "' in metres, got '" +
                                          shown + "'");
    }
  }
  if (starts.empty()) {
    throw Error(ErrorCode::kFormat, "--starts " + file + ": no start in the file (one '" +
                                        kLineShape<D> + "' line in metres per start)");
  }
  return starts;
}

template std::vector<BasicStartLine<2>> read_starts<2>(const std::string&);
template std::vector<BasicStartLine<3>> read_starts<3>(const std::string&);

}  // namespace ghpf::cli
