// SPDX-License-Identifier: Apache-2.0
// Eq. (10) on a band of rows: the single-process assembly run on band + halo (its owned rows are
// the whole grid's rows; the halo's cells become off-rank columns), the cut-off cells found
// across bands, the solve over the communicator.
#include <cmath>
#include <sstream>
#include <vector>

#include "distributed/band_detail.hpp"
#include "ghpf/distributed.hpp"
#include "ghpf/grid/validate.hpp"
#include "potential/potential_detail.hpp"
#include "solver/hypre/hypre_runtime.hpp"

namespace ghpf::distributed {

namespace {

// The local index of a cell of the whole grid in band + halo, or -1 outside it; `owned_only`:
// -1 also in the halo.
template <int D>
long long local_index(const Geometry<D>& local, const Band& band, Index<D> c, bool owned_only) {
  const int row = c[D - 1];
  const int lo = owned_only ? band.first : band.local_first();
  const int hi = owned_only ? band.first + band.count : band.local_first() + band.local_count();
  if (row < lo || row >= hi) return -1;
  c[D - 1] = row - band.local_first();
  return static_cast<long long>(local.index(c));
}

// validate_fitness over the owned cells, naming the cell of the whole grid: the lowest failing
// rank has the first bad cell in the single-process order, so the message is the same.
template <int D>
void validate_owned(const Fitness<D>& p, const Band& band) {
  const Geometry<D>& g = p.geometry();
  if (!(g.resolution > 0.0) || !std::isfinite(g.resolution)) {
    throw Error(ErrorCode::kInvalidMap, "map: resolution must be a positive number");
  }
  for (int axis = 0; axis < D; ++axis) {
    if (!std::isfinite(g.origin[axis])) {
      throw Error(ErrorCode::kInvalidMap, "map: origin must be finite");
    }
  }
  const std::size_t row = detail::row_cells(g);
  const std::vector<double>& values = p.storage();
  for (std::size_t n = static_cast<std::size_t>(band.halo_below) * row;
       n < static_cast<std::size_t>(band.halo_below + band.count) * row; ++n) {
    const double v = values[n];
    const char* problem = fitness_value_problem(v);
    if (problem == nullptr) continue;
    Index<D> c = g.cell_of_index(n);
    c[D - 1] += band.local_first();
    std::ostringstream msg;
    msg << "map: P at " << kCellWord<D> << " " << index_text(c) << " " << problem << " (" << v
        << "); P must lie in [0, 1]";
    throw Error(ErrorCode::kInvalidMap, msg.str());
  }
}

// check_endpoint of potential.cpp: outside (every rank knows), forbidden (the owner knows).
template <int D>
void check_endpoint(const Fitness<D>& sigma, const Geometry<D>& whole, const Band& band, Index<D> c,
                    const char* what) {
  const std::string name = std::string(what) + " " + kCellWord<D> + " " + index_text(c);
  if (!whole.contains(c)) {
    throw Error(ErrorCode::kInvalidProblem,
                name + " is outside the " + ghpf::detail::size_text(whole) + " " + kGridWord<D>);
  }
  const long long k = local_index(sigma.geometry(), band, c, true);
  if (k >= 0 && !(sigma.storage()[static_cast<std::size_t>(k)] > 0.0)) {
    throw Error(ErrorCode::kInvalidProblem, name + " is forbidden (P = 0)");
  }
}

std::uint64_t sum_over(MPI_Comm comm, std::uint64_t mine) {
  std::uint64_t total = 0;
  MPI_Allreduce(&mine, &total, 1, MPI_UINT64_T, MPI_SUM, comm);
  return total;
}

double sum_over(MPI_Comm comm, double mine) {
  double total = 0.0;
  MPI_Allreduce(&mine, &total, 1, MPI_DOUBLE, MPI_SUM, comm);
  return total;
}

}  // namespace

template <int D>
BandPotential<D> solve_band_potential(const Fitness<D>& local_p, const Geometry<D>& whole,
                                      const Band& band, Index<D> start, Index<D> goal,
                                      const DistributedOptions& options) {
  MPI_Comm comm = options.comm;
  const PotentialOptions& po = options.potential;
  const Geometry<D>& g = local_p.geometry();
  Fitness<D> sigma;
  collectively(comm, [&] {
    ghpf::detail::hypre_communicator();  // HYPRE_Init once (MPI is the caller's)
    if (po.setting != HpfSetting::kNeumann || po.objective != Objective::kHarmonic) {
      throw Error(ErrorCode::kUsage,
                  "the distributed solve takes the neumann setting and the harmonic objective");
    }
    if (po.solver != "hypre-boomeramg" && po.solver != "hypre-pfmg") {
      throw Error(ErrorCode::kUsage, "--solver " + po.solver +
                                         ": the distributed solve runs hypre-boomeramg or "
                                         "hypre-pfmg");
    }
    if (local_p.size() != g.cell_count() || g.extent(D - 1) != band.local_count()) {
      throw Error(ErrorCode::kInternal, "solve_band_potential: the block is not band + halo");
    }
    ghpf::detail::check_conductivity_options(po.gamma, po.floor);
    validate_owned(local_p, band);
    sigma = conductivity(local_p, po.gamma, po.floor);
  });
  // The order of solve_potential's checks, each agreed before the next.
  collectively(comm, [&] {
    if (start == goal && whole.contains(start)) {
      throw Error(ErrorCode::kInvalidProblem, std::string("start and goal lie in the same ") +
                                                  kCellWord<D> + " " + index_text(start) +
                                                  "; nothing to plan");
    }
  });
  collectively(comm, [&] { check_endpoint(sigma, whole, band, start, "start"); });
  collectively(comm, [&] { check_endpoint(sigma, whole, band, goal, "goal"); });

  BandPotential<D> out;
  out.whole = whole;
  out.band = band;
  out.start = start;
  out.goal = goal;
  FaceConductances faces = face_conductances(sigma);
  const std::vector<std::uint8_t> connected = detail::reachable_across(
      comm, band, g, faces, local_index(g, band, start, true), out.connectivity_rounds);
  {
    const long long k = local_index(g, band, goal, true);
    const int mine = k >= 0 && connected[static_cast<std::size_t>(k)] ? 1 : 0;
    int reached = 0;
    MPI_Allreduce(&mine, &reached, 1, MPI_INT, MPI_MAX, comm);
    if (!reached) {
      throw Error(ErrorCode::kNoPath, std::string("no path: goal ") + kCellWord<D> + " " +
                                          index_text(goal) + " is not connected to start " +
                                          kCellWord<D> + " " + index_text(start) + " through " +
                                          kCellWord<D> + "s with P > 0");
    }
  }

  // The roles of assign_cell_states on band + halo (the halo's flags are their owners'), counted
  // over the owned rows.
  out.state = Field<CellState, D>(g, CellState::kForbidden);
  const std::size_t row = detail::row_cells(g);
  const std::size_t own_begin = static_cast<std::size_t>(band.halo_below) * row;
  const std::size_t own_end = own_begin + static_cast<std::size_t>(band.count) * row;
  std::uint64_t active = 0, excluded = 0, forbidden = 0;
  for (std::size_t c = 0; c < g.cell_count(); ++c) {
    const bool owned = c >= own_begin && c < own_end;
    CellState& s = out.state.storage()[c];
    if (connected[c]) {
      s = CellState::kActive;
      active += owned;
    } else if (sigma.storage()[c] > 0.0) {
      s = CellState::kExcluded;
      excluded += owned;
    } else {
      forbidden += owned;
    }
  }
  out.unknowns = sum_over(comm, active) - 2;
  out.excluded_cells = sum_over(comm, excluded);
  out.forbidden_cells = sum_over(comm, forbidden);
  if (const long long k = local_index(g, band, start, false); k >= 0) {
    out.state.storage()[static_cast<std::size_t>(k)] = CellState::kSource;
  }
  if (const long long k = local_index(g, band, goal, false); k >= 0) {
    out.state.storage()[static_cast<std::size_t>(k)] = CellState::kSink;
  }

  std::vector<double> x(g.cell_count(), 0.0);
  {
    AssembledSystem sys = assemble_system(faces, out.state);
    faces = FaceConductances{};
    sigma = Fitness<D>{};
    const StencilSystem& a = sys.system;
    out.report = po.solver == "hypre-pfmg"
                     ? detail::solve_pfmg(comm, band, a, sys.rhs, x, po.solver_params)
                     : detail::solve_boomeramg(comm, band, a, sys.rhs, x, po.solver_params);
    // ghpf's stopping rule on the whole grid, as finish_solve: ||b - A x|| <= max(rel_tol ||b||,
    // abs_tol), the norms summed over the owned rows (the halo's x from its owners).
    detail::exchange_halo(comm, band, row, std::span<double>(x));
    std::vector<double> r(a.size());
    residual(a, sys.rhs, x, r);
    double rr = 0.0, bb = 0.0;
    for (std::size_t c = own_begin; c < own_end; ++c) {
      if (!a.unknown[c]) continue;
      rr += r[c] * r[c];
      bb += sys.rhs[c] * sys.rhs[c];
    }
    const double r_norm = std::sqrt(sum_over(comm, rr));
    const double b_norm = std::sqrt(sum_over(comm, bb));
    out.report.initial_residual = b_norm;  // from x = 0
    out.report.final_residual = r_norm;
    out.report.relative_residual = b_norm > 0.0 ? r_norm / b_norm : r_norm;
    out.report.converged =
        r_norm <= std::max(po.solver_params.rel_tol * b_norm, po.solver_params.abs_tol);
    out.report.threads = 1;
  }
  ghpf::detail::require_converged(out.report, po);
  const std::vector<CellState>& s = out.state.storage();
  for (std::size_t c = 0; c < x.size(); ++c) {
    if (s[c] != CellState::kActive) x[c] = s[c] == CellState::kSink ? 0.0 : 1.0;
  }
  out.v = Field<double, D>(g, std::move(x));
  return out;
}

template BandPotential<2> solve_band_potential<2>(const Fitness<2>&, const Geometry<2>&,
                                                  const Band&, Index<2>, Index<2>,
                                                  const DistributedOptions&);
template BandPotential<3> solve_band_potential<3>(const Fitness<3>&, const Geometry<3>&,
                                                  const Band&, Index<3>, Index<3>,
                                                  const DistributedOptions&);

}  // namespace ghpf::distributed
