# SPDX-License-Identifier: Apache-2.0
# The ghpf command-line tool: one file per subcommand, main.cpp dispatches (docs/cli.md).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

add_executable(ghpf
  main.cpp
  bench_command.cpp
  bench_movingai.cpp
  bench_movingai3d.cpp
  bench_replan.cpp
  bench_records.cpp
  cli_error.cpp
  cli_values.cpp
  compare_command.cpp
  compare_report.cpp
  drift_plan.cpp
  file_guard.cpp
  interrupt.cpp
  map_blur.cpp
  map_combine.cpp
  map_command.cpp
  map_convert.cpp
  map_noise.cpp
  map_options.cpp
  map_quantise.cpp
  map_risk.cpp
  map_show.cpp
  map_terrain.cpp
  plan_command.cpp
  plan_distributed.cpp
  plan_outputs.cpp
  plan_pipeline.cpp
  plan_report.cpp
  problem_options.cpp
  progress.cpp
  simulate_command.cpp
  starts_file.cpp
  volume_problem.cpp
)
set_target_properties(ghpf PROPERTIES OUTPUT_NAME ghpf)
# The version shown by `ghpf --version` comes from project(VERSION ...), never from a header.
target_compile_definitions(ghpf PRIVATE GHPF_VERSION="${PROJECT_VERSION}")
target_link_libraries(ghpf PRIVATE
  ghpf::core ghpf::io ghpf::render ghpf::maptools
  CLI11::CLI11 nlohmann_json::nlohmann_json
  ghpf_build_flags)
# `mpirun -np N ghpf plan`: the distributed pipeline, where MPI and hypre are (docs/distributed.md).
if(TARGET ghpf_distributed)
  target_link_libraries(ghpf PRIVATE ghpf::distributed)
endif()
