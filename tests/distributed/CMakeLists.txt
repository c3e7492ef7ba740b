# SPDX-License-Identifier: Apache-2.0
# The distributed plan (docs/distributed.md): the block reader, and `mpirun -np K ghpf plan`
# against the single-process solve on 1..4 ranks.
ghpf_add_test(distributed_tests test_block_read.cpp test_trace_leg.cpp LIBS ghpf::io ghpf::core)

if(NOT GHPF_BUILD_APPS OR NOT TARGET ghpf_distributed)
  message(STATUS "ghpf: distributed plan tests skipped: ghpf built without MPI and hypre")
  return()
endif()
find_program(GHPF_MPIRUN NAMES mpirun mpiexec)
find_package(Python3 COMPONENTS Interpreter QUIET)
if(NOT GHPF_MPIRUN OR NOT Python3_Interpreter_FOUND)
  message(STATUS "ghpf: distributed plan tests skipped: mpirun or python3 not found "
                 "(Debian: apt-get install openmpi-bin)")
  return()
endif()
# OpenMPI refuses to run as root unless told; CI containers often are root.
set(mpirun_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
# OpenMPI never frees its start-up allocations: under ASan (GHPF_SANITIZE) leak detection is off
# for these tests only, as for the hypre solver tests (tests/core/CMakeLists.txt).
if(GHPF_SANITIZE)
  list(APPEND mpirun_env "ASAN_OPTIONS=detect_leaks=0")
endif()
set(cases obstacles pfmg pgm corridor volume errors)
# The memory case compares the ranks' peak RSS: under ASan each process's shadow memory and
# quarantine add megabytes that differ from rank to rank (measured 8 MB apart on 1024^2), so it
# runs in the uninstrumented trees only.
if(NOT GHPF_SANITIZE)
  list(APPEND cases memory)
endif()
foreach(case IN LISTS cases)
  add_test(NAME distributed_plan.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/distributed_plan.py
                   $<TARGET_FILE:ghpf> ${GHPF_MPIRUN}
                   ${CMAKE_CURRENT_BINARY_DIR}/work/${case} ${case})
  set_tests_properties(distributed_plan.${case} PROPERTIES TIMEOUT 60
                       ENVIRONMENT "${mpirun_env}" PROCESSORS 2)
endforeach()
