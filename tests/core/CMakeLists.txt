# SPDX-License-Identifier: Apache-2.0
ghpf_add_test(core_tests
  test_grid.cpp
  test_validate.cpp
  test_solvers.cpp
  test_mg_solver.cpp
  test_potential_analytic.cpp
  test_potential_properties.cpp
  test_path.cpp
  test_metrics.cpp
  test_policy.cpp
  test_planner.cpp
  test_fan.cpp
  test_gamma.cpp
  test_setting_potential.cpp
  test_biharmonic.cpp
  test_plan_starts.cpp
  test_planner_session.cpp
  test_dimensions.cpp
  test_solve_threads.cpp
  LIBS ghpf::core)
# test_solve_threads.cpp tests an internal header (solver/solve_threads.hpp).
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)

# The same solver test bodies on the hypre backend (when built), in an executable of its own: it
# starts MPI, whose start-up allocations OpenMPI never frees, so under ASan (GHPF_SANITIZE) leak
# detection is off for these tests only; every other ASan/UBSan check stays on.
if(GHPF_HAVE_HYPRE)
  set(hypre_test_env "")
  if(GHPF_SANITIZE)
    set(hypre_test_env ENV "ASAN_OPTIONS=detect_leaks=0")
  endif()
  ghpf_add_test(hypre_solver_tests test_solvers.cpp LIBS ghpf::core
                ${hypre_test_env})
  target_compile_definitions(hypre_solver_tests PRIVATE GHPF_TEST_HYPRE_SOLVERS=1)
endif()

# The risk objective (screened Poisson, potential/screened_potential.hpp): guarantees, accuracy
# against the exact least-risk reference, 2D and 3D.
ghpf_add_test(risk_tests test_screened_potential.cpp LIBS ghpf::core)

# Issue 14: bit-identical V and path run to run for a thread count (sets the OpenMP threads).
ghpf_add_test(determinism_tests test_determinism.cpp LIBS ghpf::core)
if(GHPF_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(determinism_tests PRIVATE OpenMP::OpenMP_CXX)
  endif()
endif()

# Issue 14: 1,000 plans in one process, bad inputs mixed in, resident memory flat.
ghpf_add_test(soak_tests test_soak.cpp LIBS ghpf::core)

# The path guarantees on the MovingAI maps in ../shared/data (needs the map reader).
ghpf_add_test(path_movingai_tests test_path_movingai.cpp LIBS ghpf::core ghpf::io)

# The drift-sensitive planner of section IV: fields, resampling, eq. (15)-(17), the measures.
ghpf_add_test(drift_tests
  test_drift_field.cpp
  test_drift_planner.cpp
  test_drift_metrics.cpp
  LIBS ghpf::core)

# Planning in volumes: the 7-point solve and the windows (the 3D path, policy and score tests
# are in core_tests, beside their 2D forms).
ghpf_add_test(volume_tests test_volume_potential.cpp test_volume_window.cpp
  LIBS ghpf::core)

# The 3D path guarantees on a window of the MovingAI Warframe map in ../shared/data.
ghpf_add_test(volume_movingai_tests test_volume_path_movingai.cpp LIBS ghpf::core ghpf::io)

# Goal-seeking robustness: the policy agent against path replay under kicks and drift.
ghpf_add_test(simulate_tests test_simulate.cpp LIBS ghpf::core)
