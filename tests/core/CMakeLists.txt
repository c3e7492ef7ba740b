# SPDX-License-Identifier: Apache-2.0
ghpf_add_test(core_tests
  test_grid.cpp
  test_validate.cpp
  test_solvers.cpp
  test_solvers_3d.cpp
  test_potential_analytic.cpp
  test_potential_properties.cpp
  test_path.cpp
  test_metrics.cpp
  test_policy.cpp
  test_planner.cpp
  LIBS ghpf::core)

# The path guarantees on the MovingAI maps in ../shared/data (needs the map reader).
ghpf_add_test(path_movingai_tests test_path_movingai.cpp LIBS ghpf::core ghpf::io)

# The drift-sensitive planner of section IV: fields, resampling, eq. (15)-(17), the measures.
ghpf_add_test(drift_tests
  test_drift_field.cpp
  test_drift_planner.cpp
  test_drift_metrics.cpp
  LIBS ghpf::core)

# Planning in volumes: the 7-point solve, the 3D policy, tracer and scores.
ghpf_add_test(volume_tests test_volume_potential.cpp test_volume_path.cpp LIBS ghpf::core)

# The 3D path guarantees on a window of the MovingAI Warframe map in ../shared/data.
ghpf_add_test(volume_movingai_tests test_volume_path_movingai.cpp LIBS ghpf::core ghpf::io)
