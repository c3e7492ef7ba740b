# SPDX-License-Identifier: Apache-2.0
# The Python module's tests: pytest (Debian python3-pytest) under the interpreter the module was
# built for, one ctest case per file. Not in GHPF_SANITIZE trees (no module there: see the top
# CMakeLists.txt).
execute_process(COMMAND ${GHPF_PYTHON_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest
                OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(STATUS "ghpf: Python tests not registered: ${GHPF_PYTHON_EXECUTABLE} has no pytest")
  return()
endif()

set(files test_arrays.py test_baselines.py test_drift.py test_errors.py test_gamma.py
          test_interrupt.py test_maptools.py test_objective.py test_plan.py test_planner.py test_render.py test_settings.py test_simulate.py
          test_soak.py test_solve.py test_stubs.py test_volume.py)
# One OpenMP thread: these test the bindings (the C++ suites test the threaded solver), and on a
# busy machine spinning OpenMP workers made small solves here 20x slower (docs/python.md).
set(env "PYTHONPATH=${GHPF_PYTHON_MODULE_DIR}" "GHPF_REPO=${PROJECT_SOURCE_DIR}"
        "GHPF_SHARED_DATA=${GHPF_SHARED_DATA_DIR}"
        "PYTHONDONTWRITEBYTECODE=1" "OMP_NUM_THREADS=1")
if(TARGET ghpf)
  list(APPEND env "GHPF_CLI=$<TARGET_FILE:ghpf>")
endif()
foreach(file IN LISTS files)
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${GHPF_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${env}" TIMEOUT 60 LABELS python)
endforeach()
