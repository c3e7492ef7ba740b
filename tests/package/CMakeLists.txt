# SPDX-License-Identifier: Apache-2.0
# The installed package as a user sees it: install this tree into a prefix inside the build
# folder (fixture), then build and run tests/package/consumer against it with
# `ctest --build-and-test`, through find_package(ghpf CONFIG) and through pkg-config.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
                 -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DCONSUMER_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_fresh.cmake)
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP ghpf_installed TIMEOUT 120)

set(consumer_options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
                     -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                     -DGHPF_EXAMPLE_SOURCE=${PROJECT_SOURCE_DIR}/examples/cpp/minimal_plan.cpp
                     -DGHPF_TEST_MAP=${PROJECT_SOURCE_DIR}/tests/cli/data/wall_gap.yaml)
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND consumer_options -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
if(GHPF_SANITIZE)
  # The archives were built instrumented; their consumer must link the sanitizer runtimes.
  list(APPEND consumer_options "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined"
                               "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()

add_test(NAME package.consumer
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 ${CMAKE_CURRENT_BINARY_DIR}/consumer
                 --build-generator ${CMAKE_GENERATOR} --build-noclean
                 --build-options ${consumer_options}
                 --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)
set_tests_properties(package.consumer PROPERTIES FIXTURES_REQUIRED ghpf_installed TIMEOUT 300)

# The version file refuses a release that is not 0.<same minor>.
add_test(NAME package.version_refused
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -B ${CMAKE_CURRENT_BINARY_DIR}/consumer_other_version
                 -G ${CMAKE_GENERATOR} ${consumer_options}
                 -DGHPF_REQUIRED_VERSION=${PROJECT_VERSION_MAJOR}.99)
set_tests_properties(package.version_refused PROPERTIES FIXTURES_REQUIRED ghpf_installed
                     PASS_REGULAR_EXPRESSION "considered but not accepted" TIMEOUT 120)
