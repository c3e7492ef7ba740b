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
    validate.cpp
    volume.cpp
    drift_field.cpp
    drift_resample.cpp
  )
  target_include_directories(ghpf_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_compile_features(ghpf_core PUBLIC cxx_std_20)
  target_link_libraries(ghpf_core PRIVATE ghpf_build_flags)
  add_subdirectory(io)
  return()
endif()

add_library(ghpf_core
  error.cpp
  grid.cpp
  limits.cpp
  validate.cpp
  stencil.cpp
  pcg.cpp
  cg_solver.cpp
  mg_levels.cpp
  mg_fine_level.cpp
  mg_solver.cpp
  mg_csr_solver.cpp
  solver_registry.cpp
  potential.cpp
  hpf_setting.cpp
  setting_potential.cpp
  biharmonic.cpp
  policy.cpp
  descent_tree.cpp
  path.cpp
  metrics.cpp
  planner.cpp
  simulate.cpp
  drift_field.cpp
  drift_resample.cpp
  anderson_mixing.cpp
  drift_planner.cpp
  drift_metrics.cpp
  volume.cpp
  volume_potential.cpp
  volume_policy.cpp
  volume_descent.cpp
  volume_path.cpp
  volume_metrics.cpp
  volume_planner.cpp
  volume_window.cpp
  baselines/grid_graph.cpp
  baselines/astar.cpp
  baselines/dstar_lite.cpp
  baselines/fast_marching.cpp
  baselines/geodesic.cpp
  baselines/comparison.cpp
)
add_library(ghpf::core ALIAS ghpf_core)
set_target_properties(ghpf_core PROPERTIES EXPORT_NAME core)
target_include_directories(ghpf_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(ghpf_core PUBLIC cxx_std_20)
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
    hypre/hypre_runtime.cpp
    hypre/hypre_monitor.cpp
    hypre/pfmg_solver.cpp
    hypre/boomeramg_solver.cpp)
  target_include_directories(ghpf_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ghpf_core PRIVATE ghpf_hypre_deps)
  set(GHPF_USES_HYPRE ON PARENT_SCOPE)  # the installed package must find hypre and MPI too
  target_compile_definitions(ghpf_core PRIVATE GHPF_HAVE_HYPRE=1)
endif()

add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(maptools)
