// SPDX-License-Identifier: Apache-2.0
// Parallel sums that give the same bits on every run and thread count (internal header; issue 14).
#pragma once

#include <array>
#include <cstddef>

namespace ghpf::detail {

/// Blocks of a parallel sum: a constant, so that the sum's order is one for every thread count.
inline constexpr std::size_t kSumBlocks = 64;

/// The N sums that `body(i, acc)` adds into `acc` for i in [0, n), in parallel when `parallel`.
/// `#pragma omp reduction(+:...)` combines the threads' partial sums in an unspecified order
/// (libgomp: as the threads arrive), so V changed in its last bits from run to run and, in flat
/// regions, moved the traced path. Here [0, n) is cut into kSumBlocks fixed blocks, each summed
/// in index order, and the blocks' partials are added in block order: the same bits on every
/// run and for every thread count, one thread or none (GHPF_OPENMP=OFF) included, since
/// `parallel` must depend on n only. So the per-solve thread guard (solve_threads.hpp) never
/// changes an answer.
template <std::size_t N, class Body>
std::array<double, N> ordered_sums(std::size_t n, bool parallel, Body&& body) {
  std::array<double, N> total{};
  if (!parallel) {
    for (std::size_t i = 0; i < n; ++i) body(i, total);
    return total;
  }
  std::array<std::array<double, N>, kSumBlocks> partial{};
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < kSumBlocks; ++b) {
    std::array<double, N> acc{};
    const std::size_t end = n * (b + 1) / kSumBlocks;
    for (std::size_t i = n * b / kSumBlocks; i < end; ++i) body(i, acc);
    partial[b] = acc;
  }
  for (const std::array<double, N>& p : partial) {
    for (std::size_t k = 0; k < N; ++k) total[k] += p[k];
  }
  return total;
}

}  // namespace ghpf::detail
