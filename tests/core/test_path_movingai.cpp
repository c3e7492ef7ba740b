// SPDX-License-Identifier: Apache-2.0
// The path guarantees on real benchmark maps (MovingAI, ../shared/data): from the scenario
// start and from sampled admissible cells the path reaches the goal and never enters a blocked
// or excluded cell.
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "ghpf/io/movingai.hpp"
#include "ghpf/metrics/metrics.hpp"
#include "ghpf/path/policy.hpp"
#include "ghpf/path/tracer.hpp"
#include "ghpf/potential/potential.hpp"
#include "guarantees.hpp"

namespace ghpf {
namespace {

const std::filesystem::path kData = GHPF_SHARED_DATA_DIR "/movingai";

struct MapCase {
  const char* map;
  const char* scen;
};

// Names the case in test listings (otherwise gtest prints its bytes).
void PrintTo(const MapCase& c, std::ostream* os) {
  *os << c.map;
}

class MovingAiMaps : public ::testing::TestWithParam<MapCase> {};

TEST_P(MovingAiMaps, ReachesGoalFromSampledCellsWithoutEnteringBlockedCells) {
  const MapCase mc = GetParam();
  const std::filesystem::path map_path = kData / "maps" / mc.map;
  const std::filesystem::path scen_path = kData / "scenarios" / mc.scen;
  if (!std::filesystem::exists(map_path)) GTEST_SKIP() << "no shared data at " << map_path;
  const FitnessMap p = io::read_movingai_map(map_path);
  const std::vector<io::ScenarioEntry> scen = io::read_movingai_scen(scen_path);
  ASSERT_FALSE(scen.empty());
  std::mt19937 rng(42);
  // The longest problems are the hardest: take the last scenario.
  for (const std::size_t k : {scen.size() - 1}) {
    const io::ScenarioEntry& e = scen[k];
    const CellIndex s = io::scenario_start_cell(e);
    const CellIndex t = io::scenario_goal_cell(e);
    const Potential pot = solve_potential(p, s, t);
    const std::vector<CellIndex> admissible = testing::admissible_cells(pot);
    std::vector<CellIndex> starts{s};
    std::uniform_int_distribution<std::size_t> pick(0, admissible.size() - 1);
    for (int n = 0; n < 12; ++n) starts.push_back(admissible[pick(rng)]);
    const Vec2 goal = p.geometry().cell_center(t);
    const std::string what = std::string(mc.map) + " scenario " + std::to_string(k);
    ASSERT_EQ(testing::expect_reaches_goal_from(pot, starts, goal, what),
              static_cast<int>(starts.size()));
    // Sanity of the scores: the 8-connected optimum cannot cut corners, an any-angle path can
    // (by up to 2 - sqrt(2) per turn in a one-cell corridor), so compare with the straight line.
    const PolicyField policy(pot);
    const PathMetrics m =
        evaluate_path(p, trace_path(pot, policy, p.geometry().cell_center(s), goal).points);
    EXPECT_GE(m.length, norm(goal - p.geometry().cell_center(s)));
    EXPECT_LE(m.length, 1.5 * e.optimal_length) << mc.map;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Shared, MovingAiMaps,
    ::testing::Values(MapCase{"dao/arena.map", "dao/arena.map.scen"},
                      MapCase{"dao/den312d.map", "dao/den312d.map.scen"},
                      MapCase{"cities/Berlin_0_256.map", "cities/Berlin_0_256.map.scen"},
                      MapCase{"mazes/maze512-1-0.map", "mazes/maze512-1-0.map.scen"},
                      MapCase{"random/random512-10-0.map", "random/random512-10-0.map.scen"},
                      MapCase{"rooms/8room_000.map", "rooms/8room_000.map.scen"},
                      MapCase{"bg512/AR0011SR.map", "bg512/AR0011SR.map.scen"}),
    [](const ::testing::TestParamInfo<MapCase>& info) {
      std::string name = std::filesystem::path(info.param.map).stem().string();
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

}  // namespace
}  // namespace ghpf
