# SPDX-License-Identifier: Apache-2.0
# cmake -DBUILD_DIR=... -DPREFIX=... -DLIBDIR=lib -P install_fresh.cmake: `cmake --install` into an empty
# PREFIX, so nothing from an earlier install can make the consumer build pass.
# and a fresh consumer build (pkg_check_modules caches what it found)
file(REMOVE_RECURSE "${PREFIX}" "${CONSUMER_DIR}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed (${rc})")
endif()
foreach(file include/ghpf/plan/planner.hpp ${LIBDIR}/cmake/ghpf/ghpfConfig.cmake
             ${LIBDIR}/cmake/ghpf/ghpfConfigVersion.cmake ${LIBDIR}/pkgconfig/ghpf.pc)
  if(NOT EXISTS "${PREFIX}/${file}")
    message(FATAL_ERROR "cmake --install did not write ${PREFIX}/${file}")
  endif()
endforeach()
