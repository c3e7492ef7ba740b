// SPDX-License-Identifier: Apache-2.0
// Parallel sums that give the same bits on every run (internal header; issue 14).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace ghpf::detail {

/// The N sums that `body(i, acc)` adds into `acc` for i in [0, n), in parallel when `parallel`.
/// `#pragma omp reduction(+:...)` combines the threads' partial sums in an unspecified order
/// (libgomp: as the threads arrive), so V changed in its last bits from run to run and, in flat
/// regions, moved the traced path. Here each thread sums its static chunk in index order and the
/// partials are added in thread order: for a given thread count the result is bit-identical run
/// to run. Across thread counts the chunks differ, so results agree to rounding only.
template <std::size_t N, class Body>
std::array<double, N> ordered_sums(std::size_t n, bool parallel, Body&& body) {
  std::array<double, N> total{};
#if defined(_OPENMP)
  if (parallel && omp_get_max_threads() > 1) {
    std::vector<std::array<double, N>> partial(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
    {
      std::array<double, N> acc{};
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) body(i, acc);
      partial[static_cast<std::size_t>(omp_get_thread_num())] = acc;
    }
    for (const std::array<double, N>& p : partial) {
      for (std::size_t k = 0; k < N; ++k) total[k] += p[k];
    }
    return total;
  }
#else
  (void)parallel;
#endif
  for (std::size_t i = 0; i < n; ++i) body(i, total);
  return total;
}

}  // namespace ghpf::detail
