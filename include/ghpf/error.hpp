// SPDX-License-Identifier: Apache-2.0
// Typed failures with the exit codes documented in docs/cli.md.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace ghpf {

/// Kind of failure; the numeric value is the CLI exit code (docs/cli.md).
enum class ErrorCode : int {
  kInternal = 1,        ///< a bug: an invariant of ghpf itself failed
  kUsage = 2,           ///< bad command-line usage or an invalid option value
  kIo = 3,              ///< a file could not be opened, read or written
  kFormat = 4,          ///< a file is malformed (bad magic, truncated, wrong sizes)
  kInvalidMap = 5,      ///< map values out of range: NaN, inf, negative or > 1
  kInvalidProblem = 6,  ///< start/goal outside the map, in a forbidden cell, or equal
  kNoPath = 7,          ///< start and goal are not connected through P > 0
  kTooLarge = 8,        ///< the grid would not fit in memory; refused before allocating
  kNotConverged = 9,    ///< the linear solver, or the drift iteration, did not reach its tolerance
  kCancelled = 10,      ///< stopped through the stop token
};

/// Exception carrying an ErrorCode and a one-line message that says what is wrong and where.
class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

/// Short stable name of an error code ("no_path", "format", ...), used in JSON output.
std::string_view error_code_name(ErrorCode code) noexcept;

/// The process exit code for an error code.
constexpr int exit_code(ErrorCode code) noexcept {
  return static_cast<int>(code);
}

}  // namespace ghpf
