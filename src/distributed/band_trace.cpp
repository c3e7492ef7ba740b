// SPDX-License-Identifier: Apache-2.0
// The path traced across the bands: each rank traces on its own band + halo while the point is in
// its rows, then hands the trace to the owner of the rows it entered (docs/distributed.md,
// "The path"); only the path's points are gathered on rank 0.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "ghpf/distributed.hpp"
#include "ghpf/path/policy.hpp"

namespace ghpf::distributed {

namespace {

// The broadcast of a handoff: what happened, whose turn it is next, and the trace's state.
enum Slot : int {
  kEnd,  // 0 continue, 1 reached the goal, 2 look-ahead, 3 the owner failed
  kNext,
  kMode,
  kLeftSource,
  kBest,
  kSinceProgress,
  kArc,
  kRk4,
  kSlide,
  kFallback,
  kPos,  // D coordinates, grid of the whole
};

// The band's fields lent to a BasicPotential for the trace, and given back however it ends.
template <int D>
class Lent {
 public:
  explicit Lent(BandPotential<D>& band) : band_(band) {
    local.v = std::move(band.v);
    local.state = std::move(band.state);
  }
  Lent(const Lent&) = delete;
  Lent& operator=(const Lent&) = delete;
  ~Lent() {
    band_.v = std::move(local.v);
    band_.state = std::move(local.state);
  }
  BasicPotential<D> local;

 private:
  BandPotential<D>& band_;
};

}  // namespace

template <int D>
BandPath<D> trace_band_path(BandPotential<D>& potential, const Vec<D>& start, const Vec<D>& goal,
                            const TraceOptions& options, MPI_Comm comm) {
  int rank = 0;
  int size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const Geometry<D>& whole = potential.whole;
  const Band band = potential.band;
  const int rows = whole.extent(D - 1);
  const int shift = band.local_first();  // whole row = local row + shift (exact in doubles)

  Lent<D> lent(potential);
  BasicPotential<D>& local = lent.local;
  local.start = potential.start;
  local.goal = potential.goal;
  local.start[D - 1] -= shift;
  local.goal[D - 1] -= shift;
  local.unknowns = potential.unknowns;
  const Policy<D> policy(local);

  // BasicPathTracer's step cap, from the whole grid.
  double extents = 0.0;
  for (int axis = 0; axis < D; ++axis) extents += whole.extent(axis);
  const double budget_cells =
      8.0 * extents + 4.0 * std::min(static_cast<double>(potential.unknowns), 1e7);
  const long max_steps = static_cast<long>(budget_cells / options.step_cells) + 1000;

  std::vector<Band> bands;
  for (int r = 0; r < size; ++r) bands.push_back(band_of(rows, r, size));
  auto owner_of = [&](double row_coordinate) {
    // As Geometry::cell_at_grid: the grid's upper edge belongs to its last row.
    const double row = std::min(std::floor(row_coordinate), rows - 1.0);
    for (int r = 0; r < size; ++r) {
      if (row >= bands[r].first && row < bands[r].first + bands[r].count) return r;
    }
    return -1;
  };

  ghpf::detail::TraceLeg<D> leg;
  leg.pos = whole.world_to_grid(start);
  int owner = owner_of(leg.pos[D - 1]);
  if (owner < 0) throw Error(ErrorCode::kInvalidProblem, "path start is outside the grid");

  constexpr int kSlots = kPos + D;
  std::vector<double> mine;  // (leg number, x, y[, z]) per point traced here
  std::vector<Vec<D>> points;
  BandPath<D> out;
  Error failure(ErrorCode::kInternal, "");
  bool failed = false;
  // Each leg ends in a crossing, the goal or the look-ahead; a trace that crosses more often
  // than it may take steps is a bug.
  const long max_legs = max_steps + 1000;
  for (long legs = 0;; ++legs) {
    double msg[kSlots] = {};
    if (rank == owner) {
      double end = 3;
      int next = -1;
      try {
        if (legs > max_legs) {
          throw Error(ErrorCode::kInternal, "the traced path crossed the bands too often");
        }
        leg.pos[D - 1] -= shift;
        points.clear();
        const ghpf::detail::LegEnd e = ghpf::detail::trace_leg<D>(
            local, policy, options, band.first - shift, band.first - shift + band.count, max_steps,
            goal, leg, points);
        leg.pos[D - 1] += shift;
        for (const Vec<D>& p : points) {
          mine.push_back(static_cast<double>(legs));
          for (int axis = 0; axis < D; ++axis) mine.push_back(p[axis]);
        }
        if (e == ghpf::detail::LegEnd::kReachedGoal) {
          end = 1;
        } else if (e == ghpf::detail::LegEnd::kLookAhead) {
          end = 2;
        } else {
          next = owner_of(leg.pos[D - 1]);
          if (next < 0 || next == rank) {
            throw Error(ErrorCode::kInternal, "the traced path left the grid");
          }
          end = 0;
        }
      } catch (const Error& e) {
        failed = true;
        failure = e;
      } catch (const std::bad_alloc&) {
        failed = true;
        failure = Error(ErrorCode::kTooLarge, "out of memory");
      } catch (const std::exception& e) {
        failed = true;
        failure = Error(ErrorCode::kInternal, std::string("internal error: ") + e.what());
      }
      msg[kEnd] = failed ? 3 : end;
      msg[kNext] = next;
      msg[kMode] = static_cast<double>(static_cast<int>(leg.mode));
      msg[kLeftSource] = leg.left_source ? 1 : 0;
      msg[kBest] = leg.best;
      msg[kSinceProgress] = leg.since_progress;
      msg[kArc] = leg.arc;
      msg[kRk4] = static_cast<double>(leg.rk4_steps);
      msg[kSlide] = static_cast<double>(leg.slide_steps);
      msg[kFallback] = static_cast<double>(leg.fallback_steps);
      for (int axis = 0; axis < D; ++axis) msg[kPos + axis] = leg.pos[axis];
    }
    MPI_Bcast(msg, kSlots, MPI_DOUBLE, owner, comm);
    leg.mode = static_cast<typename ghpf::detail::TraceLeg<D>::Mode>(static_cast<int>(msg[kMode]));
    leg.left_source = msg[kLeftSource] != 0;
    leg.best = msg[kBest];
    leg.since_progress = msg[kSinceProgress];
    leg.arc = msg[kArc];
    leg.rk4_steps = static_cast<long>(msg[kRk4]);
    leg.slide_steps = static_cast<long>(msg[kSlide]);
    leg.fallback_steps = static_cast<long>(msg[kFallback]);
    for (int axis = 0; axis < D; ++axis) leg.pos[axis] = msg[kPos + axis];
    const int end = static_cast<int>(msg[kEnd]);
    if (end == 3) break;
    if (end != 0) {
      out.status = end == 1 ? TraceStatus::kReachedGoal : TraceStatus::kLookAhead;
      break;
    }
    owner = static_cast<int>(msg[kNext]);
    ++out.handoffs;
  }
  // The owner's error, on every rank (the others did not fail).
  agree_on_error(comm, failed ? &failure : nullptr);
  out.rk4_steps = leg.rk4_steps;
  out.slide_steps = leg.slide_steps;
  out.fallback_steps = leg.fallback_steps;

  // The points to rank 0, in leg order: the path's size, never the grid's.
  constexpr int kStride = D + 1;
  const long long count = static_cast<long long>(mine.size());
  std::vector<long long> counts(static_cast<std::size_t>(size));
  MPI_Gather(&count, 1, MPI_LONG_LONG, counts.data(), 1, MPI_LONG_LONG, 0, comm);
  std::vector<int> sizes(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
  std::vector<double> all;
  if (rank == 0) {
    long long total = 0;
    // The step cap bounds a path well below 2^31 values (int counts of MPI).
    for (int r = 0; r < size; ++r) {
      sizes[r] = static_cast<int>(counts[r]);
      offsets[r] = static_cast<int>(total);
      total += counts[r];
    }
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(mine.data(), static_cast<int>(count), MPI_DOUBLE, all.data(), sizes.data(),
              offsets.data(), MPI_DOUBLE, 0, comm);
  if (rank == 0) {
    const std::size_t n = all.size() / kStride;
    std::vector<std::size_t> order(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return all[a * kStride] < all[b * kStride];
    });
    out.points.reserve(n);
    for (const std::size_t k : order) {
      Vec<D> p{};
      for (int axis = 0; axis < D; ++axis) p[axis] = all[k * kStride + 1 + axis];
      out.points.push_back(p);
    }
    if (!out.points.empty()) out.points.front() = start;  // the start as given, not re-rounded
  }
  return out;
}

template BandPath<2> trace_band_path<2>(BandPotential<2>&, const Vec<2>&, const Vec<2>&,
                                        const TraceOptions&, MPI_Comm);
template BandPath<3> trace_band_path<3>(BandPotential<3>&, const Vec<3>&, const Vec<3>&,
                                        const TraceOptions&, MPI_Comm);

}  // namespace ghpf::distributed
