# SPDX-License-Identifier: Apache-2.0
# libFuzzer harnesses for every parser (docs/reliability.md). With GHPF_FUZZ=ON (clang, a tree of
# its own: build/fuzz from `bash scripts/bootstrap.sh test`) each is a libFuzzer binary with ASan
# and UBSan, run by scripts/fuzz.sh. In the ordinary trees each harness is linked with
# regress_main.cpp instead and ctest runs it once on its seeds and on every input a fuzzer has
# found (regressions/<harness>/), so a finding stays fixed in the Release and sanitizer trees too.
set(ghpf_fuzz_harnesses
  pgm png npy_dict npy nav2_yaml movingai_map movingai_scen movingai_3dmap movingai_3dscen vtk
  path drift starts dem netcdf)
set(GHPF_FUZZ_HARNESSES ${ghpf_fuzz_harnesses} CACHE INTERNAL "the libFuzzer harnesses")

find_package(CLI11 CONFIG REQUIRED)
add_custom_target(fuzz_all)
foreach(h IN LISTS ghpf_fuzz_harnesses)
  if(GHPF_FUZZ)
    add_executable(fuzz_${h} fuzz_${h}.cpp)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${h} fuzz_${h}.cpp regress_main.cpp)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
    endif()
    add_test(NAME fuzz.${h}.regressions COMMAND fuzz_${h} ${inputs})
    # The sanitizer tree's LeakSanitizer skips only the third-party leaks of lsan.supp.
    set_tests_properties(fuzz.${h}.regressions PROPERTIES TIMEOUT 60 LABELS fuzz ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
  endif()
  # The in-memory entry points (decode_pgm, parse_npy_dict) are internal headers of ghpf::io.
  target_include_directories(fuzz_${h} PRIVATE ${PROJECT_SOURCE_DIR}/src/io)
  target_link_libraries(fuzz_${h} PRIVATE ghpf::io ghpf_build_flags)
  add_dependencies(fuzz_all fuzz_${h})
endforeach()
# The --starts reader lives with the CLI.
target_sources(fuzz_starts PRIVATE ${PROJECT_SOURCE_DIR}/apps/starts_file.cpp
                                   ${PROJECT_SOURCE_DIR}/apps/cli_values.cpp)
target_include_directories(fuzz_starts PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(fuzz_starts PRIVATE CLI11::CLI11)
# The DEM harness runs `ghpf map terrain`'s steps after the reader too (the fuzz tree builds no
# ghpf::maptools; terrain.cpp needs only the core's errors and limits).
target_sources(fuzz_dem PRIVATE ${PROJECT_SOURCE_DIR}/src/maptools/terrain.cpp)
