// SPDX-License-Identifier: Apache-2.0
// Wall time since a steady-clock instant, in seconds: how every report in ghpf (the library and
// the CLI) times its steps.
#pragma once

#include <chrono>

namespace ghpf::detail {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace ghpf::detail
