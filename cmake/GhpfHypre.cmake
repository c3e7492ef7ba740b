# SPDX-License-Identifier: Apache-2.0
# The optional hypre backend (solvers hypre-pfmg and hypre-boomeramg, docs/solver.md).
# Debian's libhypre-dev ships neither a CMake config nor a pkg-config file, so the header and the
# library are found directly; hypre is built with MPI, so MPI comes too (from C++, without the
# MPI C++ bindings: MPI_CXX_SKIP_MPICXX).
# GHPF_HYPRE: AUTO (default: use it when found), ON (required), OFF (never).
# Defines GHPF_HAVE_HYPRE and, when true, the interface target ghpf_hypre_deps.
set(GHPF_HYPRE AUTO CACHE STRING "hypre backend: AUTO (if found), ON (required) or OFF")
set_property(CACHE GHPF_HYPRE PROPERTY STRINGS AUTO ON OFF)

set(GHPF_HAVE_HYPRE FALSE)
if(NOT GHPF_HYPRE STREQUAL "OFF")
  find_path(HYPRE_INCLUDE_DIR HYPRE_struct_ls.h PATH_SUFFIXES hypre)
  find_library(HYPRE_LIBRARY NAMES HYPRE)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX QUIET)
  if(HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY AND MPI_CXX_FOUND)
    set(GHPF_HAVE_HYPRE TRUE)
    add_library(ghpf_hypre_deps INTERFACE)
    target_include_directories(ghpf_hypre_deps SYSTEM INTERFACE ${HYPRE_INCLUDE_DIR})
    target_link_libraries(ghpf_hypre_deps INTERFACE ${HYPRE_LIBRARY} MPI::MPI_CXX)
    message(STATUS "hypre backend: ${HYPRE_LIBRARY} (MPI ${MPI_CXX_VERSION})")
  elseif(GHPF_HYPRE STREQUAL "ON")
    message(FATAL_ERROR "GHPF_HYPRE=ON but hypre (HYPRE_struct_ls.h, libHYPRE) or MPI was not "
                        "found; on Debian: apt-get install libhypre-dev")
  else()
    message(STATUS "hypre backend: not found (optional; Debian package libhypre-dev)")
  endif()
endif()
