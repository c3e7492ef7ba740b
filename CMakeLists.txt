# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(ghpf VERSION 0.1.0 DESCRIPTION "Motion planning with gamma-harmonic potential fields"
        LANGUAGES CXX)

option(GHPF_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(GHPF_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(GHPF_BUILD_APPS "Build the ghpf command-line tool" ON)
option(GHPF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GHPF_OPENMP "Use OpenMP in the solver" ON)
option(GHPF_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; ASan + UBSan)" OFF)
option(GHPF_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(GHPF_INSTALL "Generate the install rules (cmake --install)" ${PROJECT_IS_TOP_LEVEL})
option(GHPF_PYTHON "Build the Python module if pybind11 and a python3 with NumPy are found" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings and sanitizers live on an interface target that every ghpf target links privately,
# so consumers of the library never inherit them.
add_library(ghpf_build_flags INTERFACE)
target_compile_features(ghpf_build_flags INTERFACE cxx_std_20)
target_compile_options(ghpf_build_flags INTERFACE -Wall -Wextra -Wpedantic)
if(NOT GHPF_OPENMP)
  # Without OpenMP the solver's pragmas are meant to be ignored: no warning for each of them.
  target_compile_options(ghpf_build_flags INTERFACE -Wno-unknown-pragmas)
endif()
if(GHPF_SANITIZE)
  target_compile_options(ghpf_build_flags INTERFACE -fsanitize=address,undefined
                                                    -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(ghpf_build_flags INTERFACE -fsanitize=address,undefined)
endif()

if(GHPF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GHPF_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # fuzzer-no-link: coverage for libFuzzer in every ghpf object; only the harnesses link it.
  target_compile_options(ghpf_build_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                    -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(ghpf_build_flags INTERFACE -fsanitize=address,undefined)
endif()

include(cmake/GhpfHypre.cmake)
include(GNUInstallDirs)

add_subdirectory(src)
if(GHPF_BUILD_APPS)
  add_subdirectory(apps)
endif()
# An ASan-instrumented extension cannot be loaded by an uninstrumented python3 (the ASan runtime
# must come first), so the sanitizer tree builds and tests no Python module.
if(GHPF_PYTHON AND GHPF_SANITIZE)
  message(STATUS "ghpf: Python module not built in a GHPF_SANITIZE tree")
elseif(GHPF_PYTHON)
  add_subdirectory(python)
endif()
if(GHPF_BUILD_TESTS)
  enable_testing()
endif()
if(GHPF_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(GHPF_INSTALL)
  include(cmake/install.cmake)
endif()
if(GHPF_BUILD_TESTS)
  add_subdirectory(tests)
elseif(GHPF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(GHPF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
