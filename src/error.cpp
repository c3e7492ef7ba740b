// SPDX-License-Identifier: Apache-2.0
#include "ghpf/error.hpp"

namespace ghpf {

std::string_view error_code_name(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::kInternal:
      return "internal";
    case ErrorCode::kUsage:
      return "usage";
    case ErrorCode::kIo:
      return "io";
    case ErrorCode::kFormat:
      return "format";
    case ErrorCode::kInvalidMap:
      return "invalid_map";
    case ErrorCode::kInvalidProblem:
      return "invalid_problem";
    case ErrorCode::kNoPath:
      return "no_path";
    case ErrorCode::kTooLarge:
      return "too_large";
    case ErrorCode::kNotConverged:
      return "not_converged";
    case ErrorCode::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

}  // namespace ghpf
