// SPDX-License-Identifier: Apache-2.0
// Solver progress on stderr: a redrawn line on a terminal, JSON lines for programs.
#pragma once

#include <chrono>
#include <string_view>

#include "ghpf/solver/solver.hpp"

namespace ghpf::cli {

class ProgressReporter {
 public:
  enum class Style { kOff, kTerminal, kJsonLines };

  /// kOff unless `enabled`; then kTerminal if stderr is a terminal, else kJsonLines.
  static ProgressReporter for_stderr(bool enabled);
  explicit ProgressReporter(Style style) : style_(style) {}
  /// Ends an open terminal line, so that an error message after a failed solve starts afresh.
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  /// A named step ("load", "solve", "trace", "write") begins.
  void stage(std::string_view name);
  /// One solver iteration; drawn at most every 100 ms so that printing never slows the solve.
  void iteration(int iteration, double relative_residual);
  /// The solve ended (ends the terminal line).
  void solved(const SolveReport& report);
  /// One outer iteration of the drift solve (docs/drift.md): residual of eq. (17), change in V.
  void drift_iteration(int iteration, double residual, double change);

 private:
  using Clock = std::chrono::steady_clock;
  Style style_;
  Clock::time_point last_draw_{};
  bool line_open_ = false;
};

}  // namespace ghpf::cli
