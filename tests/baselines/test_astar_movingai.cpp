// SPDX-License-Identifier: Apache-2.0
// A* on the MovingAI benchmark maps (../shared/data) reproduces the optimal lengths printed in
// their .scen files, to the precision they are printed with.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "ghpf/baselines/astar.hpp"
#include "ghpf/io/movingai.hpp"

namespace ghpf::baselines {
namespace {

const std::filesystem::path kData = GHPF_SHARED_DATA_DIR "/movingai";

struct ScenCase {
  const char* map;
  const char* scen;
  int stride;  ///< every stride-th problem (and always the last, the longest)
};

void PrintTo(const ScenCase& c, std::ostream* os) {
  *os << c.map;
}

// One unit of the last printed digit of each problem's optimal length ("3.41421" -> 1e-5, "4787"
// -> 1, "244.95" -> 1e-2): the mapf files truncate rather than round (64.899494936 is printed
// 64.89949493). Plus 1e-9 of the value: Berlin_0_256's 8-decimal values differ from the exact
// sums by up to 7e-8 (2e-10 relative), the rounding of the generator that wrote them.
std::vector<double> printed_tolerances(const std::filesystem::path& scen) {
  std::ifstream in(scen);
  std::string line;
  std::getline(in, line);  // version
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string last;
    for (std::string f; fields >> f;) last = f;
    if (last.empty()) continue;
    const std::size_t dot = last.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(last.size() - dot - 1);
    out.push_back(std::pow(10.0, -decimals) + 1e-9 * std::stod(last));
  }
  return out;
}

class ScenOptima : public ::testing::TestWithParam<ScenCase> {};

TEST_P(ScenOptima, AStarCostIsThePrintedOptimum) {
  const ScenCase sc = GetParam();
  const std::filesystem::path map_path = kData / sc.map;
  const std::filesystem::path scen_path = kData / sc.scen;
  if (!std::filesystem::exists(map_path)) GTEST_SKIP() << "no shared data at " << map_path;
  const FitnessMap p = io::read_movingai_map(map_path);
  const std::vector<io::ScenarioEntry> problems = io::read_movingai_scen(scen_path);
  const std::vector<double> tolerance = printed_tolerances(scen_path);
  ASSERT_EQ(problems.size(), tolerance.size());
  int checked = 0;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    if (k % static_cast<std::size_t>(sc.stride) != 0 && k + 1 != problems.size()) continue;
    const io::ScenarioEntry& e = problems[k];
    const CellIndex s = io::scenario_start_cell(e);
    const CellIndex t = io::scenario_goal_cell(e);
    if (s == t) continue;  // a zero-length problem: nothing to plan (check_problem refuses it)
    const GridPath path = astar(p, s, t);
    EXPECT_NEAR(path.cost, e.optimal_length, tolerance[k]) << sc.scen << " problem " << k;
    ++checked;
  }
  EXPECT_GE(checked, 15);
}

INSTANTIATE_TEST_SUITE_P(
    MovingAi, ScenOptima,
    ::testing::Values(
        ScenCase{"maps/dao/arena.map", "scenarios/dao/arena.map.scen", 1},
        ScenCase{"maps/dao/den312d.map", "scenarios/dao/den312d.map.scen", 1},
        ScenCase{"mapf/maps/maze-32-32-2.map", "mapf/scen-even/maze-32-32-2-even-1.scen", 1},
        ScenCase{"mapf/maps/room-32-32-4.map", "mapf/scen-random/room-32-32-4-random-1.scen", 1},
        ScenCase{"mapf/maps/warehouse-10-20-10-2-1.map",
                 "mapf/scen-even/warehouse-10-20-10-2-1-even-1.scen", 4},
        ScenCase{"maps/bg512/AR0011SR.map", "scenarios/bg512/AR0011SR.map.scen", 64},
        ScenCase{"maps/cities/Berlin_0_256.map", "scenarios/cities/Berlin_0_256.map.scen", 30},
        ScenCase{"maps/mazes/maze512-1-0.map", "scenarios/mazes/maze512-1-0.map.scen", 600},
        ScenCase{"maps/random/random512-10-0.map", "scenarios/random/random512-10-0.map.scen", 84},
        ScenCase{"maps/rooms/8room_000.map", "scenarios/rooms/8room_000.map.scen", 97}));

}  // namespace
}  // namespace ghpf::baselines
