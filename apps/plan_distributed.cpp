// SPDX-License-Identifier: Apache-2.0
#include "plan_distributed.hpp"

#include <cstdlib>
#include <string>

#if GHPF_HAVE_DISTRIBUTED
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_values.hpp"
#include "ghpf/distributed.hpp"
#include "ghpf/elapsed.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/io/path_io.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/plan/planner.hpp"
#include "plan_outputs.hpp"
#include "problem_ends.hpp"
#endif

#include "ghpf/error.hpp"

namespace ghpf::cli {

namespace {

int env_int(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atoi(v) : 0;
}

}  // namespace

bool launched_as_ranks() {
  if (const char* force = std::getenv("GHPF_DISTRIBUTED"); force && std::string(force) == "1") {
    return true;
  }
  return env_int("OMPI_COMM_WORLD_SIZE") > 1 || env_int("PMI_SIZE") > 1;
}

#if !GHPF_HAVE_DISTRIBUTED

int run_plan_distributed(const PlanArgs&) {
  throw Error(ErrorCode::kUsage,
              "this ghpf was built without MPI and hypre: it cannot plan across ranks");
}

#else

namespace {

using Clock = std::chrono::steady_clock;
using Json = nlohmann::ordered_json;

using ghpf::detail::seconds_since;

// MPI for the length of the run. Finalised last, after hypre's objects are gone (the plan's
// scope closes first); hypre's own finalisation at exit does not call MPI.
class MpiSession {
 public:
  MpiSession() {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      int provided = 0;
      if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        throw Error(ErrorCode::kInternal, "MPI_Init_thread failed");
      }
      ours_ = true;
    }
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  ~MpiSession() {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (ours_ && !finalised) MPI_Finalize();
  }

 private:
  bool ours_ = false;
};

/// Every option the distributed pipeline does not take, refused by name (kUsage), so none is
/// silently ignored. The same on every rank: the command line is.
void refuse_unsupported(const PlanArgs& a) {
  auto refuse = [](const std::string& what) {
    throw Error(ErrorCode::kUsage,
                what +
                    " is not supported across MPI ranks yet (docs/distributed.md); run "
                    "without mpirun for it");
  };
  if (a.map_format != "auto") refuse("--map-format " + a.map_format);
  const std::string ext = lower_extension(a.map);
  if (ext != ".npy" && ext != ".pgm") refuse("a map other than .npy or .pgm (" + a.map + ")");
  if (a.resolution != 0.0) refuse("--resolution");
  if (!a.origin.empty()) refuse("--origin");
  if (!a.scen.empty()) refuse("--scen");
  if (!a.starts_file.empty()) refuse("--starts");
  if (a.setting != "neumann") refuse("--setting " + a.setting);
  if (a.objective != "harmonic") refuse("--objective " + a.objective);
  if (a.epsilon != 0.0) refuse("--epsilon");
  if (a.fan != 0) refuse("--fan");
  if (a.drift.given()) refuse("--drift");
  if (!a.policy_file.empty()) refuse("--policy");
  if (!a.png_file.empty()) refuse("--png");
  if (a.progress) refuse("--progress");
  if (a.solver != "hypre-boomeramg" && a.solver != "hypre-pfmg") {
    refuse("--solver " + a.solver + " (give --solver hypre-boomeramg or hypre-pfmg)");
  }
  if (!a.potential_file.empty()) check_output_file(a.potential_file, "--potential", {".npy"});
  if (!a.path_file.empty()) check_output_file(a.path_file, "--path", {".json", ".csv"});
}

// The single-process placement (problem_ends.hpp) on the whole grid's geometry, which every
// rank knows from the map's header; here both ends are required.
template <int D>
BasicEndpoint<D> place(const Geometry<D>& g, const std::string& point, const std::string& cell,
                       const char* name) {
  const EndSpec<D> spec = parse_end<D>(point, cell, name);
  if (!spec.point && !spec.cell) {
    throw Error(ErrorCode::kUsage, std::string("plan: give --") + name +
                                       (D == 2 ? " X,Y or --" : " X,Y,Z or --") + name +
                                       (D == 2 ? "-cell I,J" : "-cell I,J,K"));
  }
  if (spec.cell) return at_cell<D>(g, *spec.cell, name);
  return {*spec.point, locate(g, *spec.point, name)};
}

template <int D>
Json point_json(const Vec<D>& p, const Index<D>& c) {
  Json j = {{"x", p.x}, {"y", p.y}};
  if constexpr (D == 3) j["z"] = p.z;
  std::vector<int> cell;
  for (int axis = 0; axis < D; ++axis) cell.push_back(c[axis]);
  j["cell"] = cell;
  return j;
}

template <int D>
int run(const PlanArgs& a, MPI_Comm comm) {
  const auto began = Clock::now();
  int rank = 0;
  int size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  PlanOptions options;
  io::FitnessBlock<D> block;
  distributed::Band band;
  Index<D> start{}, goal{};
  Vec<D> start_point{}, goal_point{};
  // The command line and the map's header: every rank reads the same and fails alike; the
  // block's own values are checked by the solve.
  distributed::collectively(comm, [&] {
    refuse_unsupported(a);
    options = plan_options(static_cast<const SolverArgs&>(a));
    // A binary PGM is a map read by rows too; its samples / maxval are P, as load_map reads it.
    const bool pgm = lower_extension(a.map) == ".pgm";
    int rows = 1;
    if (pgm) {
      rows = io::pgm_size(a.map)[1];
    } else {
      const std::vector<std::size_t> shape = io::npy_shape(a.map);
      if (shape.size() == static_cast<std::size_t>(D)) rows = static_cast<int>(shape[0]);
    }
    band = distributed::band_of(rows, rank, size);
    if constexpr (D == 2) {
      if (pgm) {
        block = io::read_pgm_fitness_block(a.map, band.local_first(), band.local_count());
      }
    }
    if (!pgm) block = io::read_npy_fitness_block<D>(a.map, band.local_first(), band.local_count());
    const BasicEndpoint<D> s = place<D>(block.whole, a.start, a.start_cell, "start");
    const BasicEndpoint<D> t = place<D>(block.whole, a.goal, a.goal_cell, "goal");
    start_point = s.point;
    start = s.cell;
    goal_point = t.point;
    goal = t.cell;
  });
  const double load_s = seconds_since(began);

  const auto t_solve = Clock::now();
  distributed::DistributedOptions dopt;
  dopt.comm = comm;
  dopt.potential = options.potential;
  distributed::BandPotential<D> pot =
      distributed::solve_band_potential<D>(block.block, block.whole, band, start, goal, dopt);
  block.block = Fitness<D>{};  // P is not needed past the solve
  const double solve_s = seconds_since(t_solve);

  const auto t_write = Clock::now();
  if (!a.potential_file.empty()) {
    distributed::write_potential_npy<D>(a.potential_file, pot, comm);
    distributed::collectively(comm, [&] {
      if (rank != 0) return;
      const std::vector<std::size_t> shape = [&] {
        std::vector<std::size_t> s;
        for (int axis = D - 1; axis >= 0; --axis) {
          s.push_back(static_cast<std::size_t>(pot.whole.extent(axis)));
        }
        return s;
      }();
      if constexpr (D == 2) {
        io::write_grid_sidecar(a.potential_file, pot.whole, shape, potential_meaning<D>(a), "1");
      } else {
        io::write_volume_sidecar(a.potential_file, pot.whole, shape, potential_meaning<D>(a), "1");
      }
    });
  }
  const double write_s = seconds_since(t_write);

  // The path: traced band by band, handed to the next rank at each band crossing; only its
  // points come to rank 0 (docs/distributed.md, "The path"). No cell of V is gathered.
  const auto t_trace = Clock::now();
  distributed::BandPath<D> path;
  double length = 0.0;
  if (!a.path_file.empty()) {
    path = distributed::trace_band_path<D>(pot, start_point, goal_point, options.trace, comm);
    distributed::collectively(comm, [&] {
      if (rank != 0) return;
      if (!path.reached_goal()) {
        throw Error(ErrorCode::kInternal, "start: the traced path stopped before the goal (" +
                                              std::to_string(path.points.size()) + " points)");
      }
      for (std::size_t k = 1; k < path.points.size(); ++k) {
        length += norm(path.points[k] - path.points[k - 1]);
      }
      io::write_path(a.path_file, std::span<const Vec<D> >(path.points), a.frame_id);
    });
  }
  const double trace_s = seconds_since(t_trace);

  // Per-rank peak memory, gathered for the summary.
  const auto rss = static_cast<unsigned long long>(distributed::peak_rss_bytes());
  std::vector<unsigned long long> all_rss(static_cast<std::size_t>(size));
  MPI_Gather(&rss, 1, MPI_UNSIGNED_LONG_LONG, all_rss.data(), 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
  if (rank != 0 || a.quiet) return 0;
  const SolveReport& r = pot.report;
  if (a.json) {
    Json j;
    j["schema"] = "ghpf.plan_summary/1";
    j["setting"] = "neumann";
    j["objective"] = "harmonic";
    j["ranks"] = size;
    j["status"] = a.path_file.empty() ? "solved" : "reached";
    if (!a.path_file.empty()) {
      j["length_m"] = length;
      j["points"] = path.points.size();
      j["reached_goal"] = path.reached_goal();
      j["rk4_steps"] = path.rk4_steps;
      j["fallback_steps"] = path.fallback_steps;
      j["handoffs"] = path.handoffs;
      j["gathered_cells"] = 0;  // cells of V or roles gathered on one rank: none (the path alone)
    }
    j["solver"] = r.solver;
    j["iterations"] = r.iterations;
    j["relative_residual"] = r.relative_residual;
    j["tolerance"] = options.potential.solver_params.rel_tol;
    j["converged"] = r.converged;
    j["unknowns"] = pot.unknowns;
    j["excluded_cells"] = pot.excluded_cells;
    j["forbidden_cells"] = pot.forbidden_cells;
    j["connectivity_rounds"] = pot.connectivity_rounds;
    j["times"] = {{"load_s", load_s},
                  {"solve_s", solve_s},
                  {"setup_s", r.setup_seconds},
                  {"iterate_s", r.solve_seconds},
                  {"write_s", write_s},
                  {"trace_s", trace_s},
                  {"total_s", seconds_since(began)}};
    Json per_rank = Json::array();
    for (int k = 0; k < size; ++k) {
      const distributed::Band b = distributed::band_of(pot.whole.extent(D - 1), k, size);
      per_rank.push_back({{"rank", k},
                          {"first_row", b.first},
                          {"rows", b.count},
                          {"peak_rss_bytes", all_rss[static_cast<std::size_t>(k)]}});
    }
    j["per_rank"] = per_rank;
    std::vector<int> extents;
    for (int axis = 0; axis < D; ++axis) extents.push_back(pot.whole.extent(axis));
    j["map"] = {{"file", a.map},
                {"kind", lower_extension(a.map) == ".pgm" ? "image" : "npy"},
                {"shape", extents},
                {"resolution", pot.whole.resolution}};
    j["start"] = point_json<D>(start_point, start);
    j["goal"] = point_json<D>(goal_point, goal);
    Json outputs = Json::object();
    if (!a.path_file.empty()) outputs["path"] = a.path_file;
    if (!a.potential_file.empty()) {
      outputs["potential"] = a.potential_file;
      outputs["potential_sidecar"] = io::sidecar_path(a.potential_file).string();
    }
    j["outputs"] = outputs;
    std::cout << j.dump() << '\n';
  } else {
    unsigned long long peak = 0;
    for (const auto b : all_rss) peak = std::max(peak, b);
    // The single-process summary line's style (docs/cli.md), with the ranks and their memory.
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "ghpf: " << size << " ranks, ";
    if (!a.path_file.empty()) line << "path " << length << " m, ";
    line << r.iterations << " iterations (" << r.solver << "), residual " << std::scientific
         << std::setprecision(1) << r.relative_residual << ", " << pot.excluded_cells
         << " cells excluded, solve " << std::fixed << std::setprecision(2) << solve_s
         << " s, peak " << peak / (1024 * 1024) << " MiB a rank, total " << seconds_since(began)
         << " s";
    std::cout << line.str() << '\n';
  }
  return 0;
}

}  // namespace

int run_plan_distributed(const PlanArgs& a) {
  const MpiSession mpi;
  // A 3-D .npy is a volume; the header is read by every rank (a bad file fails alike).
  std::size_t dims = 2;
  distributed::collectively(MPI_COMM_WORLD, [&] {
    if (lower_extension(a.map) == ".npy") dims = io::npy_dimensions(a.map);
  });
  return dims == 3 ? run<3>(a, MPI_COMM_WORLD) : run<2>(a, MPI_COMM_WORLD);
}

#endif

}  // namespace ghpf::cli
