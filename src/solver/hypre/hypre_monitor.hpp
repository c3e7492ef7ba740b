// SPDX-License-Identifier: Apache-2.0
// Internal header: progress and cancellation for hypre's PCG, which has neither. hypre's PCG
// calls the preconditioner once before the first iteration and once in every iteration, with
// the current (recurrence) residual; the backend wraps the preconditioner and reports from there.
#pragma once

#include <exception>
#include <span>
#include <string_view>

#include "ghpf/solver/solver.hpp"
#include "ghpf/solver/stencil.hpp"

namespace ghpf::detail {

class PcgMonitor {
 public:
  PcgMonitor(const SolveControl& control, double b_norm) : control_(control), b_norm_(b_norm) {}

  /// Whether the wrapper must compute ||r|| for the progress callback.
  bool wants_residual() const { return static_cast<bool>(control_.progress); }

  /// Called at each preconditioner application with ||r|| (0 when !wants_residual()). Returns
  /// false when the solve must stop: the stop token fired or the progress callback threw. The
  /// wrapper then returns z = 0, which ends hypre's PCG at once (zero <r, z>, a breakdown it
  /// reports as a convergence error). Never throws: it runs inside hypre's C code.
  bool on_precondition(double r_norm) noexcept;

  /// After hypre returns: throws Error(kCancelled) or the callback's exception if the solve was
  /// stopped.
  void rethrow_if_stopped() const;

  /// Iterations hypre completed as far as the monitor saw them.
  int iterations_seen() const { return calls_ > 0 ? calls_ - 1 : 0; }

 private:
  const SolveControl& control_;
  double b_norm_;
  int calls_ = 0;
  bool stopped_ = false;
  std::exception_ptr callback_error_;
};

}  // namespace ghpf::detail

namespace ghpf::detail {

/// The start of every hypre solve, in ghpf's terms: the initial residual and the stopping
/// target ||r|| <= max(rel_tol ||b||, abs_tol) of SolverParams. Throws Error(kCancelled) if the
/// stop token has already fired (hypre's setup itself cannot be interrupted).
struct SolveStart {
  double b_norm = 0.0;
  double target = 0.0;
  SolveReport report;  ///< solver name and initial residual filled in
  bool already_converged() const { return report.initial_residual <= target || b_norm == 0.0; }
};
SolveStart start_solve(std::string_view solver, const StencilSystem& a, std::span<const double> b,
                       std::span<const double> x, const SolverParams& params,
                       const SolveControl& control);

/// Fills the final residual and `converged` from the true residual b - A x, computed by ghpf's
/// own operator rather than taken from hypre, so every solver is judged by the same rule.
void finish_solve(SolveStart& start, const StencilSystem& a, std::span<const double> b,
                  std::span<const double> x);

}  // namespace ghpf::detail
