// SPDX-License-Identifier: Apache-2.0
// The path guarantees checked from every admissible cell, on maps and volumes alike: the trace
// reaches the goal (Prop. 6) and never enters a cell that is not admissible (Prop. 1).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/potential/potential.hpp"

namespace ghpf::testing {

/// P = 1 where admissible, 0 elsewhere: evaluate_path's exact cell crossing then reports any
/// visit to a non-admissible cell as min_fitness == 0.
template <int D>
Fitness<D> admissible_mask(const BasicPotential<D>& pot) {
  Fitness<D> m(pot.v.geometry(), 0.0);
  for (std::size_t c = 0; c < m.size(); ++c) {
    m.storage()[c] = is_admissible(pot.state.storage()[c]) ? 1.0 : 0.0;
  }
  return m;
}

/// The admissible cells of a solved field, in storage order.
template <int D>
std::vector<Index<D>> admissible_cells(const BasicPotential<D>& pot) {
  std::vector<Index<D>> out;
  for (std::size_t c = 0; c < pot.state.size(); ++c) {
    if (is_admissible(pot.state.storage()[c])) out.push_back(pot.v.geometry().cell_of_index(c));
  }
  return out;
}

/// Traces from the centre (+ `offset`, metres) of each of the given admissible cells to `goal`
/// with one tracer and checks both guarantees; returns the paths checked, stopping at the first
/// failure.
template <int D>
int expect_reaches_goal_from(const BasicPotential<D>& pot, const std::vector<Index<D>>& starts,
                             const Vec<D>& goal, const std::string& what = "",
                             const Vec<D>& offset = {}) {
  const Policy<D> policy(pot);
  BasicPathTracer<D> tracer(pot, policy);
  const Fitness<D> mask = admissible_mask(pot);
  const Geometry<D>& g = pot.v.geometry();
  int checked = 0;
  for (const Index<D>& c : starts) {
    const BasicTracedPath<D> path = tracer.trace(g.cell_center(c) + offset, goal);
    EXPECT_TRUE(path.reached_goal()) << what << " from " << index_text(c);
    EXPECT_EQ(path.points.back(), goal) << what << " from " << index_text(c);
    const PathMetrics m = evaluate_path(mask, path.points);
    EXPECT_GT(m.min_fitness, 0.0) << what << ": entered a non-admissible cell from "
                                  << index_text(c);
    if (m.min_fitness == 0.0 || !path.reached_goal()) return checked;
    ++checked;
  }
  return checked;
}

/// The same from an off-centre point of every admissible cell (where the interpolated policy is
/// least symmetric).
template <int D>
int expect_reaches_goal_from_everywhere(const BasicPotential<D>& pot, const Vec<D>& goal,
                                        const std::string& what = "") {
  Vec<D> offset{};
  for (int axis = 0; axis < D; ++axis) {
    offset[axis] = (axis == 1 ? -0.15 : 0.2) * pot.v.geometry().resolution;
  }
  const int checked = expect_reaches_goal_from(pot, admissible_cells(pot), goal, what, offset);
  EXPECT_GT(checked, 0) << what;
  return checked;
}

/// The same for the field of eq. (10) from s to t, traced to the centre of t.
template <int D>
int expect_reaches_goal_from_everywhere(const Fitness<D>& p, Index<D> s, Index<D> t,
                                        const std::string& what) {
  const BasicPotential<D> pot = solve_potential(p, s, t);
  return expect_reaches_goal_from_everywhere(pot, p.geometry().cell_center(t), what);
}

}  // namespace ghpf::testing
