# SPDX-License-Identifier: Apache-2.0
find_package(GTest REQUIRED)
include(GoogleTest)

# Where the tests find data: small files shipped in tests/data, and the public data beside the
# checkout (../shared/data) that CI also has.
set(GHPF_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
get_filename_component(GHPF_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

# ghpf_add_test(NAME src.cpp... LIBS lib... [ENV VAR=value...]): one GoogleTest executable, tests
# discovered by ctest, run with the environment given.
function(ghpf_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS;ENV" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main ghpf_build_flags)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_definitions(${name} PRIVATE
    GHPF_TEST_DATA_DIR="${GHPF_TEST_DATA_DIR}"
    GHPF_SHARED_DATA_DIR="${GHPF_SHARED_DATA_DIR}")
  # Prefixed with the executable ("core_tests.Path.Smooth...") so `ctest -R core` selects a suite.
  set(properties TIMEOUT 600)
  if(ARG_ENV)
    list(APPEND properties ENVIRONMENT "${ARG_ENV}")
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

add_subdirectory(core)
add_subdirectory(baselines)
add_subdirectory(io)
add_subdirectory(render)
add_subdirectory(maptools)
add_subdirectory(distributed)
add_subdirectory(fuzz)
if(GHPF_BUILD_APPS)
  add_subdirectory(cli)
endif()
if(GHPF_PYTHON_BUILT)
  add_subdirectory(python)
endif()
# The installed-package test runs in the Release tree; a sanitizer tree's archives would need
# the sanitizer runtimes in every consumer (tests/package passes them, but CI runs it in Release).
if(GHPF_INSTALL AND NOT GHPF_SANITIZE)
  add_subdirectory(package)
endif()
