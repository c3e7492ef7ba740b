// SPDX-License-Identifier: Apache-2.0
#include "ghpf/maptools/risk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ghpf/error.hpp"
#include "ghpf/metrics/metrics.hpp"

namespace ghpf::maptools {
namespace {

double cell_risk(double p, RiskMeasure measure) {
  if (p <= 0.0) return std::numeric_limits<double>::infinity();
  return measure == RiskMeasure::kInverse ? 1.0 / p : 1.0 - p;
}

}  // namespace

RiskLevels risk_levels(const FitnessMap& p, std::span<const double> fractions,
                       RiskMeasure measure) {
  RiskLevels out;
  out.fractions.assign(fractions.begin(), fractions.end());
  for (const double f : out.fractions) {
    if (!(f > 0.0 && f <= 1.0)) throw Error(ErrorCode::kUsage, "risk: levels must lie in (0, 1]");
  }
  if (out.fractions.empty()) throw Error(ErrorCode::kUsage, "risk: no levels");
  std::sort(out.fractions.begin(), out.fractions.end());

  bool any_admissible = false;
  for (const double v : p.storage()) {
    if (v > 0.0) {
      out.max_risk =
          any_admissible ? std::max(out.max_risk, cell_risk(v, measure)) : cell_risk(v, measure);
      any_admissible = true;
    }
  }
  if (!any_admissible) throw Error(ErrorCode::kInvalidMap, "risk: no cell has P > 0");
  for (const double f : out.fractions) out.thresholds.push_back(f * out.max_risk);

  out.level = Field<int>(p.geometry(), 0);
  std::vector<std::size_t> counts(out.thresholds.size(), 0);
  std::size_t admissible = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double r = cell_risk(p.storage()[k], measure);
    int level = 0;
    for (const double t : out.thresholds) {
      if (r >= t) ++level;
    }
    out.level.storage()[k] = level;
    if (p.storage()[k] <= 0.0) continue;  // forbidden: no path can go there, not counted
    ++admissible;
    for (int l = 0; l < level; ++l) ++counts[static_cast<std::size_t>(l)];
  }
  for (const std::size_t c : counts) {
    out.area_share.push_back(static_cast<double>(c) / static_cast<double>(admissible));
  }
  return out;
}

FitnessMap risk_shade(const RiskLevels& levels) {
  FitnessMap shade(levels.level.geometry());
  const double top = static_cast<double>(levels.thresholds.size());
  for (std::size_t k = 0; k < shade.size(); ++k) {
    shade.storage()[k] = 1.0 - levels.level.storage()[k] / top;
  }
  return shade;
}

std::vector<double> path_share(const RiskLevels& levels, std::span<const Vec2> path) {
  // evaluate_path integrates 1/P ds exactly, cell by cell. With P = 1/2 in the level and 1
  // elsewhere that integral is L + (length inside the level): one exact splitter for both.
  std::vector<double> shares;
  for (std::size_t l = 0; l < levels.thresholds.size(); ++l) {
    FitnessMap indicator(levels.level.geometry(), 1.0);
    for (std::size_t k = 0; k < indicator.size(); ++k) {
      if (levels.level.storage()[k] > static_cast<int>(l)) indicator.storage()[k] = 0.5;
    }
    const PathMetrics m = evaluate_path(indicator, path);
    if (!std::isfinite(m.risk)) {
      throw Error(ErrorCode::kInvalidProblem, "risk: the path leaves the map");
    }
    // The two sums round differently: a share at rounding level is no share at all.
    const double share = m.length > 0.0 ? (m.risk - m.length) / m.length : 0.0;
    shares.push_back(share < 1e-12 ? 0.0 : std::min(share, 1.0));
  }
  return shares;
}

}  // namespace ghpf::maptools
