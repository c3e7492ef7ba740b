# SPDX-License-Identifier: Apache-2.0
# The `ghpf` Python module (pybind11), built against an interpreter that has NumPy.
#
# Which interpreter: -DPython3_EXECUTABLE=/path/to/python3 if given; otherwise the first
# `python3` on PATH that can `import numpy` (so a pyenv or venv python3 without NumPy ahead of
# Debian's /usr/bin/python3 on PATH is skipped, not used). Nothing is built, and a status line
# says why, when no such interpreter, its headers or pybind11 are found.

if(NOT Python3_EXECUTABLE)
  function(ghpf_python_has_numpy result candidate)
    execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE rc
                    OUTPUT_QUIET ERROR_QUIET)
    if(NOT rc EQUAL 0)
      set(${result} FALSE PARENT_SCOPE)
    endif()
  endfunction()
  find_program(GHPF_PYTHON_WITH_NUMPY NAMES python3 VALIDATOR ghpf_python_has_numpy
               DOC "Python interpreter with NumPy for the ghpf module")
  if(GHPF_PYTHON_WITH_NUMPY)
    set(Python3_EXECUTABLE "${GHPF_PYTHON_WITH_NUMPY}")
  endif()
endif()

find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND)
  message(STATUS "ghpf: Python module not built: no python3 with NumPy and headers found "
                 "(set Python3_EXECUTABLE)")
  return()
endif()
# pybind11 sees Python3_FOUND and uses this interpreter (its FindPython mode).
find_package(pybind11 2.10 CONFIG)
if(NOT pybind11_FOUND)
  message(STATUS "ghpf: Python module not built: pybind11 not found")
  return()
endif()
message(STATUS "ghpf: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}, "
               "NumPy ${Python3_NumPy_VERSION})")

# The static ghpf libraries go into a shared module.
set_target_properties(ghpf_core ghpf_io ghpf_maptools ghpf_render PROPERTIES
                      POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(ghpf_python MODULE NO_EXTRAS
  src/module.cpp
  src/arrays.cpp
  src/baselines.cpp
  src/drift.cpp
  src/errors.cpp
  src/maps.cpp
  src/maptools.cpp
  src/metrics.cpp
  src/planner.cpp
  src/plan_options.cpp
  src/render.cpp
  src/results.cpp
  src/simulate.cpp
  src/solve.cpp
  src/solve_guard.cpp
  src/volume.cpp
)
set_target_properties(ghpf_python PROPERTIES OUTPUT_NAME ghpf
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ghpf_module)
target_compile_definitions(ghpf_python PRIVATE GHPF_VERSION="${PROJECT_VERSION}")
target_link_libraries(ghpf_python PRIVATE ghpf::core ghpf::io ghpf::maptools ghpf::render
                                          ghpf_build_flags)
# The stubs sit beside the module, where type checkers and IDEs look for them.
add_custom_command(TARGET ghpf_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/ghpf.pyi
          ${CMAKE_CURRENT_BINARY_DIR}/ghpf_module/ghpf.pyi
  VERBATIM)

set(GHPF_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the ghpf module, relative to the prefix")
install(TARGETS ghpf_python LIBRARY DESTINATION ${GHPF_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES ghpf.pyi DESTINATION ${GHPF_PYTHON_INSTALL_DIR} COMPONENT python)

set(GHPF_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR}/ghpf_module PARENT_SCOPE)
set(GHPF_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
set(GHPF_PYTHON_BUILT ON PARENT_SCOPE)
