// SPDX-License-Identifier: Apache-2.0
// `ghpf plan` on a volume (.3dmap, VTK, (nz, ny, nx) .npy): the same options in three dimensions.
#pragma once

#include <stop_token>

#include "plan_command.hpp"

namespace ghpf::cli {

/// Plans on the volume named by `args.map` and writes the outputs; returns 0 or throws
/// ghpf::Error. Start and goal are `X,Y,Z` metres or `I,J,K` voxels, or come from a `.3dscen`.
int run_volume_plan(const PlanArgs& args, std::stop_token stop);

}  // namespace ghpf::cli
