# SPDX-License-Identifier: Apache-2.0
# `cmake --install`: headers, the libraries as ghpf:: targets (CMake package config, version
# file) and a pkg-config file ghpf.pc; the ghpf tool if built. README.md "Using ghpf as a library".
include(CMakePackageConfigHelpers)

set(GHPF_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ghpf
    CACHE STRING "Where ghpfConfig.cmake goes, relative to the prefix")

set(libraries ghpf_core ghpf_io ghpf_render)
if(TARGET ghpf_maptools)
  list(APPEND libraries ghpf_maptools)
endif()
# The static core links hypre (and MPI) through this interface target when built with them.
if(GHPF_USES_HYPRE)
  list(APPEND libraries ghpf_hypre_deps)
else()
  set(GHPF_USES_HYPRE OFF)
endif()
install(TARGETS ${libraries} EXPORT ghpfTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ghpf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT ghpfTargets NAMESPACE ghpf:: DESTINATION ${GHPF_CMAKE_INSTALL_DIR})
if(TARGET ghpf)
  install(TARGETS ghpf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(NOT GHPF_USES_OPENMP)
  set(GHPF_USES_OPENMP OFF)
endif()
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/ghpfConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/ghpfConfig.cmake
                              INSTALL_DESTINATION ${GHPF_CMAKE_INSTALL_DIR})
# 0.x: a minor release may break the API, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ghpfConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ghpfConfig.cmake ${PROJECT_BINARY_DIR}/ghpfConfigVersion.cmake
        DESTINATION ${GHPF_CMAKE_INSTALL_DIR})

# pkg-config: with static archives (the default) yaml-cpp, libpng and OpenMP are needed by every
# link, so they are public (Requires, Libs); with shared libraries only by the libraries
# themselves (Requires.private, Libs.private).
set(openmp "")
if(GHPF_USES_OPENMP)
  set(openmp " ${OpenMP_CXX_FLAGS}")
endif()
if(GHPF_USES_HYPRE)
  # As -L/-l: pkg-config users (and CMake's FindPkgConfig) put bare paths before the objects.
  foreach(lib IN LISTS HYPRE_LIBRARY MPI_CXX_LIBRARIES)
    get_filename_component(dir "${lib}" DIRECTORY)
    get_filename_component(name "${lib}" NAME_WE)
    string(REGEX REPLACE "^lib" "" name "${name}")
    string(APPEND openmp " -L${dir} -l${name}")
  endforeach()
endif()
get_target_property(core_type ghpf_core TYPE)
if(core_type STREQUAL "STATIC_LIBRARY")
  set(GHPF_PC_REQUIRES_FIELD Requires)
  set(GHPF_PC_LIBS "${openmp}")
  set(GHPF_PC_LIBS_PRIVATE "")
else()
  set(GHPF_PC_REQUIRES_FIELD Requires.private)
  set(GHPF_PC_LIBS "")
  set(GHPF_PC_LIBS_PRIVATE "Libs.private:${openmp}")
endif()
# Relocatable: the prefix is found from the .pc file's own folder, so `cmake --install --prefix`
# elsewhere (as the package test does) still gives a correct file.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(GHPF_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH up "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
  string(REGEX REPLACE "/$" "" up "${up}")
  set(GHPF_PC_PREFIX "\${pcfiledir}/${up}")
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/ghpf.pc.in ${PROJECT_BINARY_DIR}/ghpf.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/ghpf.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
