# SPDX-License-Identifier: Apache-2.0
# A separate project that uses an installed ghpf (tests/package): examples/cpp/minimal_plan.cpp
# built twice, through find_package(ghpf CONFIG) and through pkg-config (ghpf.pc).
cmake_minimum_required(VERSION 3.25)
project(ghpf_consumer LANGUAGES CXX)

set(GHPF_REQUIRED_VERSION 0.1 CACHE STRING "Version asked of find_package(ghpf)")
set(GHPF_EXAMPLE_SOURCE "" CACHE FILEPATH "examples/cpp/minimal_plan.cpp of the ghpf source")
set(GHPF_TEST_MAP "" CACHE FILEPATH "a nav2 map to plan on")

find_package(ghpf ${GHPF_REQUIRED_VERSION} CONFIG REQUIRED)
foreach(target ghpf::core ghpf::io ghpf::render ghpf::maptools)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "the installed package has no ${target}")
  endif()
endforeach()
add_executable(plan_cmake ${GHPF_EXAMPLE_SOURCE})
target_link_libraries(plan_cmake PRIVATE ghpf::io)

find_package(PkgConfig REQUIRED)
# pkg_check_modules looks in <CMAKE_PREFIX_PATH>/lib/pkgconfig first, so the installed ghpf.pc
# is found, and yaml-cpp and libpng where the system keeps them.
pkg_check_modules(GHPF_PC REQUIRED IMPORTED_TARGET ghpf=${ghpf_VERSION})
add_executable(plan_pkgconfig ${GHPF_EXAMPLE_SOURCE})
target_link_libraries(plan_pkgconfig PRIVATE PkgConfig::GHPF_PC)

enable_testing()
foreach(exe plan_cmake plan_pkgconfig)
  add_test(NAME ${exe}.builtin COMMAND ${exe})
  add_test(NAME ${exe}.nav2 COMMAND ${exe} ${GHPF_TEST_MAP} -0.75 -0.35 0.75 -0.35)
  set_tests_properties(${exe}.builtin ${exe}.nav2 PROPERTIES
                       PASS_REGULAR_EXPRESSION "reached goal: yes")
endforeach()
