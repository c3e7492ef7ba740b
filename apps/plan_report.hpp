// SPDX-License-Identifier: Apache-2.0
// What `ghpf plan` prints on stdout, for maps and volumes: one summary line, or one JSON object
// with --json (docs/cli.md).
#pragma once

#include <string>

#include "plan_outputs.hpp"
#include "plan_pipeline.hpp"
#include "problem_options.hpp"

namespace ghpf::cli {

template <int D>
struct BasicDriftOutcome;

/// Everything the report needs, gathered after the outputs are written.
template <int D>
struct PlanReport {
  const PlanArgs* args = nullptr;
  const BasicLoadedProblem<D>* problem = nullptr;
  const PlanOutcome<D>* outcome = nullptr;
  Written outputs;                              ///< (kind, file) actually written
  double total_seconds = 0.0;                   ///< the whole command: load, plan, render and write
  const BasicDriftOutcome<D>* drift = nullptr;  ///< with --drift: what the drift run adds
};

/// `ghpf: path 123.4 m, risk 140.2 m, min P 0.62, 57 iterations (mg), residual 8.1e-11, ...`,
/// led by the setting when it is not neumann; many starts give their count and means.
template <int D>
std::string summary_line(const PlanReport<D>& report);

/// One JSON object on one line; the keys are listed in docs/cli.md. Non-finite numbers (the
/// risk of a path through P = 0) are written as null, since JSON has no inf.
template <int D>
std::string summary_json(const PlanReport<D>& report);

}  // namespace ghpf::cli
