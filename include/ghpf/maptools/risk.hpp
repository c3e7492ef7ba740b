// SPDX-License-Identifier: Apache-2.0
// Risk levels of a map and how much of a path runs through them (paper Sec. V.4, Fig. 19).
#pragma once

#include <span>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::maptools {

/// Risk per cell. The paper defines risk as 1/P (Sec. II, the integrand of eq. 5): kInverse.
/// kComplement (1 - P) is offered because under 1/P the few cells of smallest P dominate the
/// maximum, so "95% of the maximum risk" is a tiny set on most maps.
enum class RiskMeasure { kInverse, kComplement };

/// Cells whose risk exceeds fractions of the largest risk over the admissible (P > 0) cells.
struct RiskLevels {
  Field<int> level;                ///< per cell: how many thresholds its risk is >= to; P = 0
                                   ///< cells (infinite risk) are above every threshold
  double max_risk = 0.0;           ///< over the cells with P > 0
  std::vector<double> fractions;   ///< ascending, in (0, 1]
  std::vector<double> thresholds;  ///< fractions[k] * max_risk
  std::vector<double> area_share;  ///< share of the admissible (P > 0) cells at or above
                                   ///< threshold k
};

/// Error(kUsage) unless fractions are in (0, 1]; Error(kInvalidMap) if no cell has P > 0.
RiskLevels risk_levels(const FitnessMap& p, std::span<const double> fractions,
                       RiskMeasure measure = RiskMeasure::kInverse);

/// A picture of the levels as a grey map: 1 (white) below every threshold, 0 (black) at or above
/// all of them, evenly spaced greys in between (one level: black on white, as in Fig. 19).
FitnessMap risk_shade(const RiskLevels& levels);

/// Share of a path's length (world metres) that lies in cells at or above each threshold,
/// measured exactly by splitting each segment at the cell boundaries it crosses. Next to
/// RiskLevels::area_share it says whether the path keeps away from the risky cells: a path that
/// ignored them would spend about their area share of its length in them.
std::vector<double> path_share(const RiskLevels& levels, std::span<const Vec2> path);

}  // namespace ghpf::maptools
