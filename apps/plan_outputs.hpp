// SPDX-License-Identifier: Apache-2.0
// The files `ghpf plan` writes, for maps and volumes alike: checked before any work, computed
// in full, then each written atomically (docs/cli.md, "Outputs").
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "plan_pipeline.hpp"
#include "problem_options.hpp"

namespace ghpf::cli {

template <int D>
struct BasicDriftOutcome;

/// (kind, file) of every file written, in the order written.
using Written = std::vector<std::pair<std::string, std::string>>;

/// Checks every output before any work: extensions (a volume may also write .vtk fields),
/// folders, and that no two outputs (or an output and an input) are the same file.
/// Error(kUsage) or Error(kIo).
template <int D>
void check_plan_outputs(const PlanArgs& args);

/// What the potential file holds, as its sidecar says it.
template <int D>
std::string potential_meaning(const PlanArgs& args);

/// Draws the picture and evaluates the policy first, then writes the drift files, the path(s),
/// V, u and the picture. `drift` is the 2D drift run's, or null.
template <int D>
Written write_plan_outputs(const PlanArgs& args, const LoadedGrid<D>& map,
                           const PlanOutcome<D>& outcome, const BasicEndpoint<D>& goal,
                           const BasicDriftOutcome<D>* drift);

}  // namespace ghpf::cli
