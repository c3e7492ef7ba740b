// SPDX-License-Identifier: Apache-2.0
#include "solver/pcg.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "ghpf/error.hpp"
#include "solver/large_page_allocator.hpp"
#include "solver/ordered_sum.hpp"
#include "solver/parallel_threshold.hpp"

namespace ghpf::detail {

double dot(std::span<const double> a, std::span<const double> b) {
  const std::size_t n = a.size();
  return ordered_sums<1>(n, n > kParallelMin, [&](std::size_t k, std::array<double, 1>& acc) {
    acc[0] += a[k] * b[k];
  })[0];
}

namespace {

void check_stop(const SolveControl& control, int iteration) {
  if (control.stop.stop_requested()) {
    throw Error(ErrorCode::kCancelled, "solve cancelled at iteration " + std::to_string(iteration));
  }
}

}  // namespace

SolveReport run_pcg(const StencilSystem& a, std::span<const double> b, std::span<double> x,
                    const std::function<Preconditioner&()>& preconditioner,
                    const SolverParams& params, const SolveControl& control,
                    std::string_view solver_name, int default_max_iterations,
                    SolveThreads* threads) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = a.size();
  SolveReport report;
  report.solver = std::string(solver_name);
  const int max_iterations =
      params.max_iterations > 0 ? params.max_iterations : default_max_iterations;

  // z, p and q only once an iteration runs: a warm start that already meets the tolerance
  // (a session's replan after a small change) pays for one residual, not four vectors.
  LargeVector<double> r(n), z, p, q;
  const double b_norm = norm_unknowns(a, b);
  residual(a, b, x, r);
  double r_norm = norm_unknowns(a, r);
  report.initial_residual = r_norm;
  const double target = std::max(params.rel_tol * b_norm, params.abs_tol);
  auto finish = [&](bool converged) {
    report.final_residual = r_norm;
    report.relative_residual = b_norm > 0.0 ? r_norm / b_norm : r_norm;
    report.converged = converged;
    report.solve_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() -
        report.setup_seconds;
    return report;
  };
  if (r_norm <= target || b_norm == 0.0) return finish(true);
  const auto setup_began = std::chrono::steady_clock::now();
  Preconditioner& m = preconditioner();
  report.setup_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_began).count();
  z.resize(n);
  p.resize(n);
  q.resize(n);

  m.apply(r, z);
  std::copy(z.begin(), z.end(), p.begin());
  double rz = dot(r, z);
  int restarts = 0;
  for (int it = 1; it <= max_iterations; ++it) {
    check_stop(control, it);
    if (threads != nullptr) threads->refresh();
    const double pq = apply_dot(a, p, q);
    if (!(pq > 0.0)) break;  // breakdown: p has no energy left (converged to rounding)
    const double alpha = rz / pq;
    // The update and ||r|| in one pass (norm_unknowns' order, so its bits).
    r_norm = std::sqrt(
        ordered_sums<1>(n, n > kParallelMin, [&](std::size_t k, std::array<double, 1>& acc) {
          x[k] += a.unknown[k] ? alpha * p[k] : 0.0;
          r[k] -= alpha * q[k];
          if (a.unknown[k]) acc[0] += r[k] * r[k];
        })[0]);
    report.iterations = it;
    if (control.progress) control.progress(it, b_norm > 0 ? r_norm / b_norm : r_norm);
    if (r_norm <= target) {
      // Confirm with the true residual; rounding in the recurrence can drift from it.
      residual(a, b, x, r);
      r_norm = norm_unknowns(a, r);
      if (r_norm <= target) return finish(true);
      if (++restarts > 5) return finish(false);
      m.apply(r, z);
      std::copy(z.begin(), z.end(), p.begin());
      rz = dot(r, z);
      continue;
    }
    m.apply(r, z);
    // Flexible CG (Polak-Ribiere beta) stays correct when the preconditioner varies:
    // beta = z.(r - r_old) / rz, and r - r_old = -alpha q, so no copy of the old r is kept.
    const auto [rz_new, zq] =
        ordered_sums<2>(n, n > kParallelMin, [&](std::size_t k, std::array<double, 2>& acc) {
          acc[0] += z[k] * r[k];
          acc[1] += z[k] * q[k];
        });
    const double beta = -alpha * zq / rz;
    rz = rz_new;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t k = 0; k < n; ++k) p[k] = z[k] + beta * p[k];
  }
  residual(a, b, x, r);
  r_norm = norm_unknowns(a, r);
  return finish(r_norm <= target);
}

}  // namespace ghpf::detail
