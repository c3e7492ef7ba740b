# SPDX-License-Identifier: Apache-2.0
# Runs the ghpf binary once and checks what the user would see: exit code, stdout, stderr, and
# which files exist afterwards. Driven by ghpf_cli_test() in CMakeLists.txt; run as
#   cmake -DGHPF=... -DARGS=a|b|c -DEXIT=0 [-D...] -P expect.cmake
# Lists arrive joined with "|" because ";" would be split by add_test itself.
cmake_minimum_required(VERSION 3.25)

foreach(var ARGS WRAP CREATES ABSENT JSON_KEYS FILE_JSON MAGIC FILE_REGEX SAME)
  string(REPLACE "|" ";" ${var} "${${var}}")
endforeach()

set(failures "")
macro(fail message)
  string(APPEND failures "  - ${message}\n")
endmacro()

# File names are relative to the output folder, which is also the working directory.
foreach(var CREATES ABSENT)
  list(TRANSFORM ${var} PREPEND "${OUT_DIR}/")
endforeach()

# A fresh output folder per test, so "this file does not exist" means this run did not make it.
file(REMOVE_RECURSE "${OUT_DIR}")
file(MAKE_DIRECTORY "${OUT_DIR}")

execute_process(
  COMMAND ${WRAP} "${GHPF}" ${ARGS}
  WORKING_DIRECTORY "${OUT_DIR}"
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  TIMEOUT 30)

if(NOT "${rc}" STREQUAL "${EXIT}")
  fail("exit code ${rc}, expected ${EXIT}")
endif()
if(DEFINED STDERR_REGEX AND NOT err MATCHES "${STDERR_REGEX}")
  fail("stderr does not match '${STDERR_REGEX}'")
endif()
if(DEFINED STDOUT_REGEX AND NOT out MATCHES "${STDOUT_REGEX}")
  fail("stdout does not match '${STDOUT_REGEX}'")
endif()
# Scripts read errors with `head -1`: an error must be exactly one line.
if(ONE_LINE_STDERR AND NOT err MATCHES "^[^\n]+\n$")
  fail("stderr is not exactly one line")
endif()
if(EMPTY_STDERR AND NOT err STREQUAL "")
  fail("stderr is not empty")
endif()
if(ONE_LINE_STDOUT AND NOT out MATCHES "^[^\n]+\n$")
  fail("stdout is not exactly one line")
endif()
if(EMPTY_STDOUT AND NOT out STREQUAL "")
  fail("stdout is not empty")
endif()

# string(JSON) is a real parser: a key found means the whole document parsed.
# Nested keys are written with dots: times.solve_s, poses.0.pose.
foreach(key IN LISTS JSON_KEYS)
  string(REPLACE "." ";" parts "${key}")
  string(JSON value ERROR_VARIABLE json_error GET "${out}" ${parts})
  if(json_error)
    fail("stdout JSON has no '${key}': ${json_error}")
  endif()
endforeach()

foreach(file IN LISTS CREATES)
  if(NOT EXISTS "${file}")
    fail("${file} was not written")
  else()
    file(SIZE "${file}" size)
    if(size EQUAL 0)
      fail("${file} is empty")
    endif()
  endif()
endforeach()
foreach(file IN LISTS ABSENT)
  if(EXISTS "${file}")
    fail("${file} exists but must not")
  endif()
endforeach()
# Nothing but the named outputs may appear: no temporary of an atomic write, no partial file.
file(GLOB_RECURSE present LIST_DIRECTORIES false "${OUT_DIR}/*" "${OUT_DIR}/.*")
foreach(file IN LISTS present)
  if(NOT file IN_LIST CREATES)
    fail("unexpected file left: ${file}")
  endif()
endforeach()

# Pairs: FILE_JSON file key, MAGIC file hex-prefix, FILE_REGEX file regex (a line matches),
# SAME file reference.
macro(for_pairs list body)
  list(LENGTH ${list} n)
  if(n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(k RANGE 0 ${last} 2)
      math(EXPR k1 "${k} + 1")
      list(GET ${list} ${k} first)
      list(GET ${list} ${k1} second)
      cmake_language(CALL ${body} "${OUT_DIR}/${first}" "${second}")
    endforeach()
  endif()
endmacro()

function(check_json_key file key)
  if(EXISTS "${file}")
    file(READ "${file}" text)
    string(REPLACE "." ";" parts "${key}")
    string(JSON value ERROR_VARIABLE json_error GET "${text}" ${parts})
    if(json_error)
      set(failures "${failures}  - ${file} has no '${key}': ${json_error}\n" PARENT_SCOPE)
    endif()
  endif()
endfunction()
function(check_magic file hex)
  if(EXISTS "${file}")
    string(LENGTH "${hex}" digits)
    math(EXPR bytes "${digits} / 2")
    file(READ "${file}" head LIMIT ${bytes} HEX)
    if(NOT head STREQUAL "${hex}")
      set(failures "${failures}  - ${file} starts with ${head}, expected ${hex}\n" PARENT_SCOPE)
    endif()
  endif()
endfunction()
# Line by line through file(STRINGS), which also reads the text header of a binary .npy.
function(check_file_regex file regex)
  if(EXISTS "${file}")
    file(STRINGS "${file}" lines REGEX "${regex}")
    if(NOT lines)
      set(failures "${failures}  - ${file} does not match '${regex}'\n" PARENT_SCOPE)
    endif()
  endif()
endfunction()
for_pairs(FILE_JSON check_json_key)
for_pairs(MAGIC check_magic)
for_pairs(FILE_REGEX check_file_regex)
# SAME file reference: the output is byte for byte the reference (an absolute path).
function(check_same file reference)
  if(EXISTS "${file}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${file}" "${reference}"
                    RESULT_VARIABLE differ)
    if(differ)
      set(failures "${failures}  - ${file} differs from ${reference}\n" PARENT_SCOPE)
    endif()
  endif()
endfunction()
for_pairs(SAME check_same)

if(failures)
  string(REPLACE ";" " " shown "${ARGS}")
  message(FATAL_ERROR "ghpf ${shown}\n${failures}--- exit ${rc}\n--- stdout:\n${out}\n"
                      "--- stderr:\n${err}")
endif()
