// SPDX-License-Identifier: Apache-2.0
// Start and goal as typed (a world point or a cell, on a map or in a volume) and placed on the
// loaded grid: the part of load_problem and load_volume_problem that is the same in 2D and 3D.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "problem_options.hpp"

namespace ghpf::cli {

/// A start or goal as typed: a world point, a cell, or neither (then the scenario gives them).
template <int D>
struct EndSpec {
  std::optional<Vec<D>> point;
  std::optional<Index<D>> cell;
};

/// --NAME X,Y[,Z] and --NAME-cell I,J[,K]; Error(kUsage) for malformed ones.
template <int D>
EndSpec<D> parse_end(const std::string& point, const std::string& cell, const char* name);

/// Checks --start (unless `start_optional`) and --goal before any work: given (or --scen) and
/// well-formed. `command` names the subcommand in the message. Error(kUsage).
template <int D>
void check_ends(const ProblemArgs& a, std::string_view command, bool start_optional);

/// The ends of the options on the loaded grid (not --scen): Error(kInvalidProblem) for a point
/// or cell outside it.
template <int D>
void place_ends(const ProblemArgs& a, bool start_optional, BasicLoadedProblem<D>& out);

/// The endpoint of cell `c`, or Error(kInvalidProblem) naming `name` outside the grid.
template <int D>
BasicEndpoint<D> at_cell(const Geometry<D>& g, const Index<D>& c, const char* name);

}  // namespace ghpf::cli
