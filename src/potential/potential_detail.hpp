// SPDX-License-Identifier: Apache-2.0
// Internal header: the pieces of solve_potential that the other settings share.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <vector>

#include "ghpf/potential/potential.hpp"

namespace ghpf::detail {

/// Error(kUsage) for gamma outside [1, kMaxGamma] or a floor outside [0, 1].
void check_conductivity_options(double gamma, double floor);

/// sigma of one cell: max(P^gamma, kMinSharpenedConductivity) where P > 0 and gamma != 1, then
/// max(., floor). conductivity() applies it to every cell; a session to the cells it changed,
/// with the same bits.
inline double conductivity_of(double p, double gamma, double floor) {
  double v = p;
  if (gamma != 1.0 && v > 0.0) v = std::max(std::pow(v, gamma), kMinSharpenedConductivity);
  if (floor > 0.0) v = std::max(v, floor);
  return v;
}

/// Harmonic mean: the series conductance of two half cells, and exactly 0 if either is 0.
inline double harmonic_mean(double a, double b) {
  return (a > 0.0 && b > 0.0) ? 2.0 * a * b / (a + b) : 0.0;
}

/// The faces of p along every axis, each from its two cells: faces[c] along `axis` is
/// face_of_pair(p[c], p[c + stride]), and 0 on the last slice (closed). face_conductances and
/// fitted_risk_faces build their faces with it.
template <int D, class FaceOfPair>
FaceConductances faces_from(const Fitness<D>& p, FaceOfPair face_of_pair) {
  const Geometry<D>& g = p.geometry();
  const std::size_t n = g.cell_count();
  const std::vector<double>& s = p.storage();
  FaceConductances f;
  for (int axis = 0; axis < D; ++axis) {
    std::vector<double>& faces = f.along(axis);
    faces.assign(n, 0.0);
    const std::size_t stride = g.stride(axis);
    for (std::size_t c = 0; c < n; ++c) {
      if (g.cell_of_index(c)[axis] + 1 < g.extent(axis)) {
        faces[c] = face_of_pair(s[c], s[c + stride]);
      }
    }
  }
  return f;
}

/// face_conductances again on the faces of the cells in `changed` (their own and their lower
/// neighbours' faces), after sigma changed there: the same bits as a full face_conductances.
template <int D>
void update_faces(const Fitness<D>& sigma, std::span<const std::size_t> changed,
                  FaceConductances& faces);

/// The roles of a goal-rooted problem (the settings other than neumann): the cells connected to
/// out.goal through `faces` are unknowns, the goal the sink. Error(kNoPath) when the goal has no
/// neighbour to connect to.
template <int D>
void classify_towards_goal(const Fitness<D>& sigma, const FaceConductances& faces,
                           BasicPotential<D>& out);

/// The dirichlet setting's data: V = 1 on the map edge and on every face of a P = 0 cell, added
/// to the diagonal and the right-hand side of the active cells beside them.
template <int D>
void add_dirichlet_walls(const Fitness<D>& sigma, const Field<CellState, D>& state,
                         AssembledSystem& s);

/// Rows `rows` of assemble_system (with add_dirichlet_walls when `walls`) again, after the faces
/// or sigma around them changed and the roles did not: each row's couplings, diagonal extra and
/// right-hand side summed in the order of the full assembly, so the same bits.
template <int D>
void reassemble_rows(const Fitness<D>& sigma, const FaceConductances& faces,
                     const Field<CellState, D>& state, bool walls,
                     std::span<const std::size_t> rows, AssembledSystem& s);

/// Error(kInvalidProblem) naming `what` if c is outside the grid or sigma(c) = 0.
template <int D>
void check_endpoint(const Fitness<D>& sigma, Index<D> c, const char* what);

/// Cells reachable from `from` through faces of positive conductance (4- / 6-connected): 1,
/// else 0.
template <int D>
std::vector<std::uint8_t> reachable(const Geometry<D>& g, const FaceConductances& f, Index<D> from);

/// reachable's search, resumable: marks in `seen` every cell reachable from the cells in `queue`
/// (already marked) through faces of positive conductance, emptying the queue. The distributed
/// pass (src/distributed/connectivity.cpp) resumes it as the halo brings new cells.
template <int D>
void grow_reachable(const Geometry<D>& g, const FaceConductances& f, std::deque<std::size_t>& queue,
                    std::vector<std::uint8_t>& seen);

/// "nx x ny" (x nz): a grid's size as the error messages give it.
template <int D>
std::string size_text(const Geometry<D>& g);

/// Sets out.state from `connected` (reachable's mark): connected cells active, other cells with
/// sigma > 0 excluded, the rest forbidden; counts each role into out.
template <int D>
void assign_cell_states(const Fitness<D>& sigma, const std::vector<std::uint8_t>& connected,
                        BasicPotential<D>& out);

/// Error(kNotConverged) with the solver's figures unless `report` converged.
void require_converged(const SolveReport& report, const PotentialOptions& options);

}  // namespace ghpf::detail
