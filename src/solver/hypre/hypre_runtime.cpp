// SPDX-License-Identifier: Apache-2.0
#include "solver/hypre/hypre_runtime.hpp"

#include <cstdlib>
#include <mutex>
#include <string>

#include "ghpf/error.hpp"

namespace ghpf::detail {

namespace {

bool g_we_initialised_mpi = false;

void finalise_at_exit() {
  HYPRE_Finalize();
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (g_we_initialised_mpi && !finalised) MPI_Finalize();
}

void initialise() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    int provided = 0;
    // Funneled: only the thread that calls the solver talks to MPI (single process here).
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
      throw Error(ErrorCode::kInternal, "hypre backend: MPI_Init_thread failed");
    }
    g_we_initialised_mpi = true;
  }
  if (HYPRE_Init() != 0) throw Error(ErrorCode::kInternal, "hypre backend: HYPRE_Init failed");
  std::atexit(finalise_at_exit);
}

}  // namespace

MPI_Comm hypre_communicator() {
  static std::once_flag once;
  std::call_once(once, initialise);
  return MPI_COMM_SELF;
}

void check_hypre(HYPRE_Int status, const char* what) {
  if (status == 0) return;
  const bool only_convergence =
      HYPRE_CheckError(status, HYPRE_ERROR_CONV) && (status & ~HYPRE_ERROR_CONV) == 0;
  HYPRE_ClearAllErrors();
  if (only_convergence) return;
  throw Error(ErrorCode::kInternal, std::string("hypre backend: ") + what +
                                        " failed (hypre error " + std::to_string(status) + ")");
}

void check_hypre_solve(HYPRE_Int status, const char* what) {
  check_hypre(status & ~(HYPRE_ERROR_GENERIC | HYPRE_ERROR_CONV), what);
  HYPRE_ClearAllErrors();
}

}  // namespace ghpf::detail
