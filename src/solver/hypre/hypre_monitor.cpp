// SPDX-License-Identifier: Apache-2.0
#include "solver/hypre/hypre_monitor.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "ghpf/error.hpp"

namespace ghpf::detail {

bool PcgMonitor::on_precondition(double r_norm) noexcept {
  if (stopped_) return false;
  const int iteration = calls_++;  // call 0 precedes the first iteration
  if (iteration > 0 && control_.progress) {
    try {
      control_.progress(iteration, b_norm_ > 0.0 ? r_norm / b_norm_ : r_norm);
    } catch (...) {
      callback_error_ = std::current_exception();
      stopped_ = true;
      return false;
    }
  }
  if (control_.stop.stop_requested()) stopped_ = true;
  return !stopped_;
}

void PcgMonitor::rethrow_if_stopped() const {
  if (callback_error_) std::rethrow_exception(callback_error_);
  if (stopped_) {
    throw Error(ErrorCode::kCancelled,
                "solve cancelled at iteration " + std::to_string(iterations_seen()));
  }
}

}  // namespace ghpf::detail

namespace ghpf::detail {

SolveStart start_solve(std::string_view solver, const StencilSystem& a, std::span<const double> b,
                       std::span<const double> x, const SolverParams& params,
                       const SolveControl& control) {
  if (control.stop.stop_requested()) {
    throw Error(ErrorCode::kCancelled, "solve cancelled before it started");
  }
  SolveStart s;
  s.report.solver = std::string(solver);
  s.b_norm = norm_unknowns(a, b);
  s.target = std::max(params.rel_tol * s.b_norm, params.abs_tol);
  std::vector<double> r(a.size());
  residual(a, b, x, r);
  s.report.initial_residual = norm_unknowns(a, r);
  s.report.final_residual = s.report.initial_residual;
  s.report.relative_residual =
      s.b_norm > 0.0 ? s.report.initial_residual / s.b_norm : s.report.initial_residual;
  s.report.converged = s.already_converged();
  return s;
}

void finish_solve(SolveStart& s, const StencilSystem& a, std::span<const double> b,
                  std::span<const double> x) {
  std::vector<double> r(a.size());
  residual(a, b, x, r);
  const double r_norm = norm_unknowns(a, r);
  s.report.final_residual = r_norm;
  s.report.relative_residual = s.b_norm > 0.0 ? r_norm / s.b_norm : r_norm;
  s.report.converged = r_norm <= s.target;
}

}  // namespace ghpf::detail
