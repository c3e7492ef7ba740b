// SPDX-License-Identifier: Apache-2.0
// Internal header: MPI and hypre set up once for the hypre backend, and hypre's error codes.
#pragma once

#include <HYPRE_utilities.h>
#include <mpi.h>

namespace ghpf::detail {

/// The communicator the hypre solvers run on: MPI_COMM_SELF, so each process (each rank of an MPI
/// host program) solves its own system. On first use MPI is initialised (MPI_Init_thread,
/// funneled) unless the host program already did, then hypre (HYPRE_Init); both are finalised
/// at exit, MPI only if ghpf initialised it.
MPI_Comm hypre_communicator();

/// Throws Error(kInternal) naming `what` when a hypre call returned an error, and clears hypre's
/// sticky error flag. Convergence failures (HYPRE_ERROR_CONV) are not errors here: the caller
/// checks the residual itself.
void check_hypre(HYPRE_Int status, const char* what);

/// The same for a PCG solve, which also tolerates HYPRE_ERROR_GENERIC: hypre's PCG returns it when
/// its vectors hold NaN or infinity (a preconditioner that broke down). The caller's own residual
/// check then reports the solve as not converged (exit 9) instead of an internal error.
void check_hypre_solve(HYPRE_Int status, const char* what);

}  // namespace ghpf::detail
