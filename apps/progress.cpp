// SPDX-License-Identifier: Apache-2.0
#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace ghpf::cli {
namespace {

constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

void json_line(const nlohmann::ordered_json& event) {
  std::fputs((event.dump() + "\n").c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace

ProgressReporter ProgressReporter::for_stderr(bool enabled) {
  if (!enabled) return ProgressReporter(Style::kOff);
  return ProgressReporter(isatty(STDERR_FILENO) ? Style::kTerminal : Style::kJsonLines);
}

ProgressReporter::~ProgressReporter() {
  if (style_ == Style::kTerminal && line_open_) std::fputs("\n", stderr);
}

void ProgressReporter::stage(std::string_view name) {
  if (style_ == Style::kJsonLines) json_line({{"event", "stage"}, {"stage", name}});
}

void ProgressReporter::iteration(int iteration, double relative_residual) {
  if (style_ == Style::kOff) return;
  const auto now = Clock::now();
  if (line_open_ && now - last_draw_ < kRedrawInterval) return;
  last_draw_ = now;
  if (style_ == Style::kJsonLines) {
    json_line({{"event", "iteration"},
               {"iteration", iteration},
               {"relative_residual", relative_residual}});
    line_open_ = true;
    return;
  }
  // \r and an erase-to-end-of-line redraw one line in place instead of scrolling.
  std::fprintf(stderr, "\rghpf: solving: iteration %d, relative residual %.2e\x1b[K", iteration,
               relative_residual);
  std::fflush(stderr);
  line_open_ = true;
}

void ProgressReporter::solved(const SolveReport& report) {
  if (style_ == Style::kJsonLines) {
    json_line({{"event", "solved"},
               {"solver", report.solver},
               {"iterations", report.iterations},
               {"relative_residual", report.relative_residual},
               {"converged", report.converged},
               {"threads", report.threads}});
  } else if (style_ == Style::kTerminal) {
    std::fprintf(stderr, "\rghpf: solved: %d iterations (%s), relative residual %.2e\x1b[K\n",
                 report.iterations, report.solver.c_str(), report.relative_residual);
    std::fflush(stderr);
  }
  line_open_ = false;
}

void ProgressReporter::drift_iteration(int iteration, double residual, double change) {
  if (style_ == Style::kJsonLines) {
    json_line({{"event", "drift_iteration"},
               {"iteration", iteration},
               {"residual", residual},
               {"change", change}});
  } else if (style_ == Style::kTerminal) {
    std::fprintf(stderr, "\rghpf: drift: outer iteration %d, residual %.2e, change %.2e\x1b[K",
                 iteration, residual, change);
    line_open_ = true;
  }
}

}  // namespace ghpf::cli
