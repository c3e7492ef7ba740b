// SPDX-License-Identifier: Apache-2.0
#include "cli_error.hpp"

#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "ghpf/printable.hpp"

namespace ghpf::cli {
namespace {

// Scripts grep the error line, so a multi-line library message must not split it.
std::string one_line(std::string_view message) {
  // Escaped and capped too: a message may quote bytes of a hostile file or argument.
  std::string line = printable(message, kMessageBytes);
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

}  // namespace

int report_error(ErrorCode code, std::string_view message, bool json) {
  const std::string line = one_line(message);
  std::cerr << "ghpf: error: " << line << '\n' << std::flush;
  if (json) {
    const nlohmann::ordered_json doc = {{"error", std::string(error_code_name(code))},
                                        {"message", line},
                                        {"exit_code", exit_code(code)}};
    // error_handler::replace: a message quoting a non-UTF-8 file name must not throw here.
    std::cout << doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n'
              << std::flush;
  }
  return exit_code(code);
}

}  // namespace ghpf::cli
