// SPDX-License-Identifier: Apache-2.0
// How many OpenMP threads one solve uses (internal header; issue 20: threads must never make a
// solve slower).
#pragma once

#include <algorithm>
#include <cstddef>

namespace ghpf::detail {

/// Below this many cells a solve runs on one thread unless a thread count was asked for
/// explicitly: there the second thread gains little and a load spike turns it into a loss
/// (256^2 on the 2-core VM: 0.91x one thread's time when quiet, 1.9x beside one busy process;
/// docs/solver.md, "Threads and load"). The load sample alone misses spikes after it is taken.
inline constexpr std::size_t kSolveParallelMin = 100000;

/// What the decision reads, all sampled once when the solve starts.
struct ThreadInputs {
  int requested = 1;            ///< omp_get_max_threads(): OMP_NUM_THREADS or omp_set_num_threads
  bool explicit_count = false;  ///< OMP_NUM_THREADS set, or SolverParams::threads > 0
  int cores = 1;                ///< CPUs this process may run on (omp_get_num_procs)
  int runnable_others = 0;      ///< runnable threads not of this process (/proc/loadavg)
  std::size_t cells = 0;        ///< cells of the grid (StencilSystem::size)
};

/// The threads of one solve. An explicit count is obeyed as it is. Otherwise: one thread for a
/// small problem, and never more than the cores other runnable threads leave free. With more
/// runnable threads than cores, each barrier of a parallel loop waits for a thread the scheduler
/// has taken off its core (a time slice, milliseconds), thousands of times per solve: 2 threads
/// were measured 2-2.7x slower than one on a loaded 2-core machine.
inline int solve_thread_count(const ThreadInputs& in) {
  const int requested = std::max(1, in.requested);
  if (in.explicit_count || requested == 1) return requested;
  if (in.cells < kSolveParallelMin) return 1;
  const int free_cores = in.cores - std::max(0, in.runnable_others);
  return std::clamp(free_cores, 1, requested);
}

/// Runnable threads of other processes now: /proc/loadavg's running count less this process's
/// own running threads (the caller, OpenMP workers still spinning after a parallel region).
/// 0 where /proc cannot be read (not Linux): the guard then only looks at the problem size.
int runnable_other_threads();

/// Sets the thread count of the solves on this thread for its lifetime (one read of /proc when
/// the count could drop) and restores the previous count after. A no-op without OpenMP
/// (GHPF_OPENMP=OFF).
class SolveThreads {
 public:
  /// `param_threads`: SolverParams::threads (0 = automatic).
  SolveThreads(std::size_t cells, int param_threads);
  ~SolveThreads();
  SolveThreads(const SolveThreads&) = delete;
  SolveThreads& operator=(const SolveThreads&) = delete;
  /// Decides again from a new load sample (between iterations), where the count is automatic.
  /// One sample at the start cannot tell a process that stays from one that is starting up (the
  /// `jq` of `ghpf plan --json | jq` took the second core at the very moment the solve began,
  /// and an idle machine solved 1000^2 on one thread, 1.4-1.7 s instead of 0.8 s); a sample per
  /// iteration (tens of microseconds against tens of milliseconds) follows load that comes and
  /// goes. V does not depend on the count (solver/ordered_sum.hpp), so changing it is safe.
  void refresh();
  /// The most threads the solve ran on.
  int threads() const { return most_; }

 private:
  int saved_ = 1;
  int threads_ = 1;
  int most_ = 1;
  bool adaptive_ = false;  // automatic, large enough, more than one thread to give
  ThreadInputs inputs_;
};

}  // namespace ghpf::detail
