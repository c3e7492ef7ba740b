# SPDX-License-Identifier: Apache-2.0
find_package(benchmark REQUIRED)

# Solver and planner benchmarks (Google Benchmark). Run: build/release/bench/ghpf_bench
# --benchmark_repetitions=5 --benchmark_report_aggregates_only=true; see docs/solver.md.
add_executable(ghpf_bench
  bench_solver.cpp
  bench_plan.cpp
  bench_maps.cpp
  bench_drift.cpp
  bench_session.cpp
)
target_link_libraries(ghpf_bench PRIVATE ghpf::core ghpf::io benchmark::benchmark_main ghpf_build_flags)
target_compile_definitions(ghpf_bench PRIVATE
  GHPF_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  GHPF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Whole-map plans of MovingAI 3D problems (a harness: one plan of the 89M-voxel map takes
# minutes). Run: build/release/bench/ghpf_bench_movingai3d MAP.3dmap SCEN.3dscen --count N;
# see docs/solver.md, "Volumes".
find_package(nlohmann_json CONFIG REQUIRED)
add_executable(ghpf_bench_movingai3d movingai3d.cpp)
target_link_libraries(ghpf_bench_movingai3d PRIVATE
  ghpf::core ghpf::io nlohmann_json::nlohmann_json ghpf_build_flags)

# The solver table of issue 3 (docs/solver.md, "Benchmark table"): a harness of its own, each case
# in a child process so its peak memory can be measured. Run: build/release/bench/ghpf_solver_table
# --help; a quick subset: --sizes 256 --kinds noise,maze --repeats 1.
find_package(CLI11 CONFIG REQUIRED)
add_executable(ghpf_solver_table
  solver_table.cpp
  table_case.cpp
  table_maps.cpp
  bench_maps.cpp
)
target_link_libraries(ghpf_solver_table PRIVATE ghpf::core ghpf::io CLI11::CLI11 ghpf_build_flags)
target_compile_definitions(ghpf_solver_table PRIVATE
  GHPF_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# Quick side-by-side harness (no Google Benchmark): ghpf_mg_compare KIND SIZE SOLVER...
add_executable(ghpf_mg_compare mg_compare.cpp)
target_link_libraries(ghpf_mg_compare PRIVATE ghpf::core ghpf::io ghpf_build_flags)
target_compile_definitions(ghpf_mg_compare PRIVATE
  GHPF_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
