# SPDX-License-Identifier: Apache-2.0
# Examples: a minimal C++ program (also built against the installed package by
# tests/package) and a Python script (examples/python, run by the Python tests).
add_executable(ghpf_minimal_plan cpp/minimal_plan.cpp)
set_target_properties(ghpf_minimal_plan PROPERTIES OUTPUT_NAME minimal_plan)
target_link_libraries(ghpf_minimal_plan PRIVATE ghpf::core ghpf::io ghpf_build_flags)

if(GHPF_BUILD_TESTS)
  add_test(NAME example.minimal_plan COMMAND ghpf_minimal_plan)
  add_test(NAME example.minimal_plan_nav2
           COMMAND ghpf_minimal_plan ${PROJECT_SOURCE_DIR}/tests/cli/data/wall_gap.yaml
                   -0.75 -0.35 0.75 -0.35)
  set_tests_properties(example.minimal_plan example.minimal_plan_nav2 PROPERTIES
                       PASS_REGULAR_EXPRESSION "reached goal: yes" TIMEOUT 60)
  if(GHPF_PYTHON_BUILT)
    add_test(NAME example.python_plan_nav2
             COMMAND ${GHPF_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/plan_nav2.py
                     --map ${PROJECT_SOURCE_DIR}/tests/cli/data/wall_gap.yaml
                     --start=-0.75,-0.35 --goal=0.75,-0.35
                     --out ${CMAKE_CURRENT_BINARY_DIR}/plan_nav2.png)
    set_tests_properties(example.python_plan_nav2 PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${GHPF_PYTHON_MODULE_DIR};MPLBACKEND=Agg;OMP_NUM_THREADS=1"
                         PASS_REGULAR_EXPRESSION "wrote .*plan_nav2.png" TIMEOUT 60)
  endif()
endif()
