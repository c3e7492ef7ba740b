# SPDX-License-Identifier: Apache-2.0
# The grid baselines (A*, D* Lite, fast marching) and the planner comparison.
ghpf_add_test(baselines_tests
  test_astar.cpp
  test_dstar_lite.cpp
  test_fast_marching.cpp
  test_least_risk.cpp
  test_no_path.cpp
  LIBS ghpf::core)

# The optimal lengths of the MovingAI .scen files in ../shared/data (needs the map reader).
ghpf_add_test(baselines_movingai_tests test_astar_movingai.cpp LIBS ghpf::core ghpf::io)
