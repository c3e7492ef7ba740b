// SPDX-License-Identifier: Apache-2.0
// `mpirun -np N ghpf plan ...`: the plan of a .npy map or volume across MPI ranks, each reading,
// solving and writing its own band of rows (docs/distributed.md).
#pragma once

#include "plan_command.hpp"

namespace ghpf::cli {

/// Whether this process was started as one of several MPI ranks (OMPI_COMM_WORLD_SIZE or
/// PMI_SIZE above 1), or GHPF_DISTRIBUTED=1 asks for the distributed pipeline on one rank.
bool launched_as_ranks();

/// Plans on the map named by args.map across the ranks of MPI_COMM_WORLD (initialising and
/// finalising MPI); returns 0 on every rank or throws the same ghpf::Error on every rank.
/// Options the distributed pipeline does not take are refused (kUsage) before any work.
int run_plan_distributed(const PlanArgs& args);

}  // namespace ghpf::cli
