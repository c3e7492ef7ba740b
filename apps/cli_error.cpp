// SPDX-License-Identifier: Apache-2.0
#include "cli_error.hpp"

#include <cstdlib>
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

// Under mpirun every rank fails alike (ghpf/distributed.hpp agrees on the error): rank 0 alone
// says so, and the others only exit with the code. From the launcher's environment, so that it
// holds before MPI is initialised (a command-line error) too.
bool is_quiet_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK"}) {
    if (const char* v = std::getenv(name)) return std::atoi(v) != 0;
  }
  return false;
}

}  // namespace

int report_error(ErrorCode code, std::string_view message, bool json) {
  if (is_quiet_rank()) return exit_code(code);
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
