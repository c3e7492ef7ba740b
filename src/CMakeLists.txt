# SPDX-License-Identifier: Apache-2.0
# ghpf::core: grid, operator, solvers, policy, tracing, metrics, baselines (A*, D* Lite, fast
# marching). No third-party dependency but the optional hypre backend (cmake/GhpfHypre.cmake).
# The fuzz tree (GHPF_FUZZ, tests/fuzz) builds the parsers and only the core they call: a
# clang + sanitizer build of every solver would add an hour to CI on two cores for code no
# harness reaches.
if(GHPF_FUZZ)
  add_library(ghpf_core STATIC
    error.cpp
    limits.cpp
    grid/validate.cpp
    potential/drift_field.cpp
    potential/drift_resample.cpp
  )
  target_include_directories(ghpf_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_include_directories(ghpf_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(ghpf_core PUBLIC cxx_std_20)
  target_link_libraries(ghpf_core PRIVATE ghpf_build_flags)
  add_subdirectory(io)
  return()
endif()

add_library(ghpf_core
  # cross-cutting: typed errors and size limits
  error.cpp
  limits.cpp
  # grid: geometry, fields, validation, windows of a volume
  grid/validate.cpp
  grid/window.cpp
  # solver: the stencil system, the registry, CG and the aggregation multigrid
  solver/stencil.cpp
  solver/pcg.cpp
  solver/solve_threads.cpp
  solver/cg_solver.cpp
  solver/solver.cpp
  solver/mg/levels.cpp
  solver/mg/fine_level.cpp
  solver/mg/mg_solver.cpp
  # potential: assembly of eq. (10), the settings of Fig. 7, the drift field
  potential/potential.cpp
  potential/hpf_setting.cpp
  potential/setting_potential.cpp
  potential/screened_potential.cpp
  potential/biharmonic.cpp
  potential/drift_field.cpp
  potential/drift_resample.cpp
  # path: the policy u = -grad V, the tracer and its fallback
  path/policy.cpp
  path/descent.cpp
  path/tracer.cpp
  # metrics: scores of a path (eq. 5) and of a drift plan (eq. 13)
  metrics/metrics.cpp
  metrics/drift_metrics.cpp
  metrics/path_distance.cpp
  # plan: the front doors
  plan/planner.cpp
  plan/planner_session.cpp
  plan/anderson_mixing.cpp
  plan/drift_planner.cpp
  plan/simulate.cpp
  # baselines: A*, D* Lite, fast marching
  baselines/grid_graph.cpp
  baselines/astar.cpp
  baselines/dstar_lite.cpp
  baselines/fast_marching.cpp
  baselines/geodesic.cpp
  baselines/least_risk.cpp
  baselines/comparison.cpp
)
add_library(ghpf::core ALIAS ghpf_core)
set_target_properties(ghpf_core PROPERTIES EXPORT_NAME core)
target_include_directories(ghpf_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(ghpf_core PUBLIC cxx_std_20)
# Internal headers are named from src/ ("solver/pcg.hpp"), so their folders show the pipeline.
target_include_directories(ghpf_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# BUILD_INTERFACE: the warning and sanitizer flags never reach the installed package.
target_link_libraries(ghpf_core PRIVATE $<BUILD_INTERFACE:ghpf_build_flags>)
if(GHPF_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(ghpf_core PRIVATE OpenMP::OpenMP_CXX)
    set(GHPF_USES_OPENMP ON PARENT_SCOPE)  # the installed package must find it too
  endif()
endif()

if(GHPF_HAVE_HYPRE)
  target_sources(ghpf_core PRIVATE
    solver/hypre/hypre_runtime.cpp
    solver/hypre/hypre_monitor.cpp
    solver/hypre/hypre_objects.cpp
    solver/hypre/pfmg_solver.cpp
    solver/hypre/boomeramg_solver.cpp)
  target_link_libraries(ghpf_core PRIVATE ghpf_hypre_deps)
  set(GHPF_USES_HYPRE ON PARENT_SCOPE)  # the installed package must find hypre and MPI too
  target_compile_definitions(ghpf_core PRIVATE GHPF_HAVE_HYPRE=1)
endif()

add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(maptools)
if(GHPF_HAVE_HYPRE)
  add_subdirectory(distributed)
endif()
