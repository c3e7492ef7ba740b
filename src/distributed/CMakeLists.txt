# SPDX-License-Identifier: Apache-2.0
# ghpf::distributed: eq. (10) across the ranks of an MPI communicator (docs/distributed.md).
# Built only with the hypre backend, which brings MPI (cmake/GhpfHypre.cmake).
add_library(ghpf_distributed
  band.cpp              # the row decomposition, the halo exchange, errors agreed across ranks
  connectivity.cpp      # the cells connected to the start, across bands
  band_potential.cpp    # assembly on band + halo, the checks, the solve, V
  ij_solve.cpp          # hypre-boomeramg on IJ/ParCSR over the communicator
  struct_solve.cpp      # hypre-pfmg on Struct over the communicator
  parallel_output.cpp   # V as one .npy written by all ranks
  band_trace.cpp        # the path, traced on each band and handed across band boundaries
)
add_library(ghpf::distributed ALIAS ghpf_distributed)
set_target_properties(ghpf_distributed PROPERTIES EXPORT_NAME distributed)
target_include_directories(ghpf_distributed PRIVATE ${PROJECT_SOURCE_DIR}/src)
# mpi.h is in the public header: MPI reaches every consumer.
target_link_libraries(ghpf_distributed
  PUBLIC ghpf_core ghpf_hypre_deps
  PRIVATE ghpf_io $<BUILD_INTERFACE:ghpf_build_flags>)
target_compile_definitions(ghpf_distributed PUBLIC GHPF_HAVE_DISTRIBUTED=1)
