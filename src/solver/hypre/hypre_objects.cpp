// SPDX-License-Identifier: Apache-2.0
#include "solver/hypre/hypre_objects.hpp"

namespace ghpf::detail {

void StructObjects::create(MPI_Comm comm, int dim, int entries, HYPRE_Int lower[3],
                           HYPRE_Int upper[3]) {
  check_hypre(HYPRE_StructGridCreate(comm, dim, &grid), "StructGridCreate");
  check_hypre(HYPRE_StructGridSetExtents(grid, lower, upper), "StructGridSetExtents");
  check_hypre(HYPRE_StructGridAssemble(grid), "StructGridAssemble");
  check_hypre(HYPRE_StructStencilCreate(dim, entries, &stencil), "StructStencilCreate");
  for (int e = 0; e < entries; ++e) {
    HYPRE_Int offset[3] = {kStructOffsets[e][0], kStructOffsets[e][1], kStructOffsets[e][2]};
    check_hypre(HYPRE_StructStencilSetElement(stencil, e, offset), "StructStencilSetElement");
  }
  check_hypre(HYPRE_StructMatrixCreate(comm, grid, stencil, &matrix), "StructMatrixCreate");
  check_hypre(HYPRE_StructMatrixInitialize(matrix), "StructMatrixInitialize");
  check_hypre(HYPRE_StructVectorCreate(comm, grid, &b), "StructVectorCreate");
  check_hypre(HYPRE_StructVectorCreate(comm, grid, &x), "StructVectorCreate");
  check_hypre(HYPRE_StructVectorInitialize(b), "StructVectorInitialize");
  check_hypre(HYPRE_StructVectorInitialize(x), "StructVectorInitialize");
}

ParCsrSystem IjObjects::parcsr() const {
  ParCsrSystem s;
  HYPRE_IJMatrixGetObject(matrix, reinterpret_cast<void**>(&s.a));
  HYPRE_IJVectorGetObject(b, reinterpret_cast<void**>(&s.b));
  HYPRE_IJVectorGetObject(x, reinterpret_cast<void**>(&s.x));
  return s;
}

void IjObjects::create_amg() {
  check_hypre(HYPRE_BoomerAMGCreate(&amg), "BoomerAMGCreate");
  HYPRE_BoomerAMGSetMaxIter(amg, 1);
  HYPRE_BoomerAMGSetTol(amg, 0.0);
  HYPRE_BoomerAMGSetStrongThreshold(amg, 0.25);
}

}  // namespace ghpf::detail
