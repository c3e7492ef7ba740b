// SPDX-License-Identifier: Apache-2.0
// The biharmonic setting: del^4 V = 0 by the 13-point stencil, clamped-plate data (V = 1 and a
// zero normal difference on a two-cell band of fixed cells), V = 0 at the goal.
//
// The stencil is L^2 with L the 5-point Laplacian of the whole (unbounded) grid, the fixed
// cells eliminated. Restricted to the unknowns U it is (L_{:,U})^T L_{:,U}: symmetric and
// positive definite (L_{U,U}, the Dirichlet Laplacian, is already non-singular), but its
// condition number grows like h^-4. CG alone would need O(n^2) iterations; preconditioned by
// L_{U,U}^-2, applied as two cycles of the mg preconditioner of the 5-point Dirichlet
// Laplacian, the count stays moderate (docs/settings.md has the measured counts).
#include "potential/biharmonic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/potential/setting_potential.hpp"
#include "solver/pcg.hpp"
#include "solver/solvers.hpp"

namespace ghpf::detail {

namespace {

constexpr int kDefaultMaxIterations = 2000;

struct Offset {
  int di;
  int dj;
  double w;
};
// del^4 = L^2, L = 4 - (E + W + N + S): 20 at the centre, -8 beside it, 2 on the diagonals and
// 1 two cells away along the axes.
constexpr Offset kStencil[13] = {{0, 0, 20.0},  {1, 0, -8.0}, {-1, 0, -8.0}, {0, 1, -8.0},
                                 {0, -1, -8.0}, {1, 1, 2.0},  {-1, 1, 2.0},  {1, -1, 2.0},
                                 {-1, -1, 2.0}, {2, 0, 1.0},  {-2, 0, 1.0},  {0, 2, 1.0},
                                 {0, -2, 1.0}};

class Biharmonic {
 public:
  explicit Biharmonic(const Field<CellState>& state)
      : nx_(state.nx()), ny_(state.ny()), unknown_(state.size(), 0) {
    const auto& s = state.storage();
    for (std::size_t c = 0; c < s.size(); ++c) unknown_[c] = s[c] == CellState::kActive;
  }

  bool unknown(int i, int j) const {
    return i >= 0 && j >= 0 && i < nx_ && j < ny_ && unknown_[index(i, j)];
  }
  bool unknown(std::size_t c) const { return unknown_[c] != 0; }
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(i);
  }

  // y = A x over the unknowns, fixed cells (and beyond the edge) counted as 0; y = 0 elsewhere.
  void apply(std::span<const double> x, std::span<double> y) const {
#pragma omp parallel for schedule(static)
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const std::size_t c = index(i, j);
        if (!unknown_[c]) {
          y[c] = 0.0;
          continue;
        }
        double sum = 0.0;
        for (const Offset& o : kStencil) {
          if (unknown(i + o.di, j + o.dj)) sum += o.w * x[index(i + o.di, j + o.dj)];
        }
        y[c] = sum;
      }
    }
  }

  // b = -(A_{U,F} V_F): the fixed data moved to the right-hand side. V_F is 0 at the goal and 1
  // at every other fixed cell, inside the map or beyond its edge.
  std::vector<double> rhs(const Field<CellState>& state) const {
    std::vector<double> b(state.size(), 0.0);
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const std::size_t c = index(i, j);
        if (!unknown_[c]) continue;
        double sum = 0.0;
        for (const Offset& o : kStencil) {
          const int a = i + o.di;
          const int bj = j + o.dj;
          if (unknown(a, bj)) continue;
          const bool inside = a >= 0 && bj >= 0 && a < nx_ && bj < ny_;
          const double fixed = inside && state(a, bj) == CellState::kSink ? 0.0 : 1.0;
          sum += o.w * fixed;
        }
        b[c] = -sum;
      }
    }
    return b;
  }

  // The 5-point Dirichlet Laplacian L_{U,U} in the form every ghpf solver takes.
  StencilSystem laplacian() const {
    StencilSystem a;
    a.nx = nx_;
    a.ny = ny_;
    const std::size_t n = unknown_.size();
    a.east.assign(n, 0.0);
    a.north.assign(n, 0.0);
    a.diag_extra.assign(n, 0.0);
    a.unknown = unknown_;
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        const std::size_t c = index(i, j);
        if (!unknown_[c]) continue;
        if (unknown(i + 1, j)) a.east[c] = 1.0;
        if (unknown(i, j + 1)) a.north[c] = 1.0;
        for (const Offset& o :
             {Offset{1, 0, 0}, Offset{-1, 0, 0}, Offset{0, 1, 0}, Offset{0, -1, 0}})
          if (!unknown(i + o.di, j + o.dj)) a.diag_extra[c] += 1.0;
      }
    }
    return a;
  }

  double norm(std::span<const double> v) const {
    double s = 0.0;
    for (std::size_t c = 0; c < v.size(); ++c) s += unknown_[c] ? v[c] * v[c] : 0.0;
    return std::sqrt(s);
  }

 private:
  int nx_;
  int ny_;
  std::vector<std::uint8_t> unknown_;
};

// M^-1 = B^2, B one mg cycle of the Dirichlet Laplacian: A = L_{U,U}^2 + (PSD boundary rows).
class SquaredLaplacian final : public Preconditioner {
 public:
  explicit SquaredLaplacian(StencilSystem laplacian)
      : laplacian_(std::move(laplacian)),
        mg_(make_multigrid_preconditioner(laplacian_)),
        half_(laplacian_.size(), 0.0) {}
  void apply(std::span<const double> r, std::span<double> z) override {
    mg_->apply(r, half_);
    mg_->apply(half_, z);
  }

 private:
  StencilSystem laplacian_;
  std::unique_ptr<Preconditioner> mg_;
  std::vector<double> half_;
};

void check_stop(const SolveControl& control, int iteration) {
  if (control.stop.stop_requested()) {
    throw Error(ErrorCode::kCancelled,
                "biharmonic solve cancelled at iteration " + std::to_string(iteration));
  }
}

}  // namespace

SolveReport solve_biharmonic(const Field<CellState>& state, const PotentialOptions& options,
                             const SolveControl& control, std::span<double> x) {
  if (options.solver != "mg") {
    throw Error(ErrorCode::kUsage,
                "the biharmonic setting solves with its own CG preconditioned "
                "by mg; solver '" +
                    options.solver + "' does not apply");
  }
  // The thread guard of every solve (solver/solve_threads.hpp): its mg preconditioners do not
  // go through solve_preconditioned.
  const detail::SolveThreads threads(state.size(), options.solver_params.threads);
  const auto t0 = std::chrono::steady_clock::now();
  const Biharmonic a(state);
  const std::size_t n = state.size();
  std::size_t unknowns = 0;
  for (std::size_t c = 0; c < n; ++c) unknowns += a.unknown(c) ? 1 : 0;
  if (unknowns > kBiharmonicMaxUnknowns) {
    throw Error(ErrorCode::kTooLarge, "the biharmonic setting takes up to " +
                                          std::to_string(kBiharmonicMaxUnknowns) +
                                          " unknowns (512^2); this map has " +
                                          std::to_string(unknowns) + " (docs/settings.md)");
  }
  const std::vector<double> b = a.rhs(state);
  SquaredLaplacian m(a.laplacian());
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Flexible PCG (Polak-Ribiere beta: the mg cycles vary slightly from one call to the next),
  // from x = 1 at the unknowns (the fixed data's value almost everywhere).
  const auto t1 = std::chrono::steady_clock::now();
  SolveReport report;
  report.solver = "biharmonic-pcg(mg^2)";
  report.setup_seconds = setup;
  report.threads = threads.threads();
  const SolverParams& params = options.solver_params;
  const int max_iterations =
      params.max_iterations > 0 ? params.max_iterations : kDefaultMaxIterations;
  std::vector<double> u(n, 0.0), r(n), z(n), p(n), q(n), r_old(n);
  for (std::size_t c = 0; c < n; ++c) u[c] = a.unknown(c) ? 1.0 : 0.0;
  a.apply(u, q);
  for (std::size_t c = 0; c < n; ++c) r[c] = a.unknown(c) ? b[c] - q[c] : 0.0;
  const double b_norm = a.norm(b);
  double r_norm = a.norm(r);
  report.initial_residual = r_norm;
  const double target = std::max(params.rel_tol * b_norm, params.abs_tol);
  auto finish = [&](bool converged) {
    for (std::size_t c = 0; c < n; ++c)
      if (a.unknown(c)) x[c] = u[c];
    report.final_residual = r_norm;
    report.relative_residual = b_norm > 0.0 ? r_norm / b_norm : r_norm;
    report.converged = converged;
    report.solve_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    return report;
  };
  if (r_norm <= target) return finish(true);
  m.apply(r, z);
  p = z;
  double rz = dot(r, z);
  for (int it = 1; it <= max_iterations; ++it) {
    check_stop(control, it);
    a.apply(p, q);
    const double pq = dot(p, q);
    if (!(pq > 0.0)) break;
    const double alpha = rz / pq;
    r_old = r;
    for (std::size_t c = 0; c < n; ++c) {
      u[c] += alpha * p[c];
      r[c] -= alpha * q[c];
    }
    report.iterations = it;
    r_norm = a.norm(r);
    if (control.progress) control.progress(it, b_norm > 0.0 ? r_norm / b_norm : r_norm);
    if (r_norm <= target) break;
    m.apply(r, z);
    double rz_new = 0.0;
    double zr_old = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
      rz_new += z[c] * r[c];
      zr_old += z[c] * r_old[c];
    }
    const double beta = (rz_new - zr_old) / rz;
    rz = rz_new;
    for (std::size_t c = 0; c < n; ++c) p[c] = z[c] + beta * p[c];
  }
  // The reported residual is the true one, b - A u, not the recurrence's.
  a.apply(u, q);
  for (std::size_t c = 0; c < n; ++c) r[c] = a.unknown(c) ? b[c] - q[c] : 0.0;
  r_norm = a.norm(r);
  return finish(r_norm <= target);
}

}  // namespace ghpf::detail
