// SPDX-License-Identifier: Apache-2.0
// When a loop is worth a parallel region (internal header).
#pragma once

#include <cstddef>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace ghpf::detail {

/// Loops over fewer elements run on one thread. A parallel region costs a fork and a barrier;
/// on a loaded machine (ctest -j 2 on 2 cores, other work) a barrier can wait a scheduler tick
/// for a descheduled thread, and a 960-voxel plan took 4.6 s of wall time for 0.09 s of CPU.
/// A 5-point sweep over 32768 cells takes about 30 us, well above the cost of the region.
inline constexpr std::size_t kParallelMin = 32768;

/// The calling thread's number inside a parallel region; 0 in a build without OpenMP, where
/// every region runs on the one thread (GHPF_OPENMP=OFF).
inline int thread_index() {
#if defined(_OPENMP)
  return omp_get_thread_num();
#else
  return 0;
#endif
}

}  // namespace ghpf::detail
