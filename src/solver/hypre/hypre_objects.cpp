// SPDX-License-Identifier: Apache-2.0
#include "solver/hypre/hypre_objects.hpp"

#include <algorithm>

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

void StructObjects::set_row(const StencilSystem& a, int j, int k, HYPRE_Int lo[3], HYPRE_Int hi[3],
                            int entries, bool with_up, std::span<const double> b,
                            std::span<const double> x, std::vector<double>& values,
                            std::vector<double>& b_row, std::vector<double>& x_row) {
  const auto e_count = static_cast<std::size_t>(entries);
  const std::size_t n = static_cast<std::size_t>(a.nx);
  const std::size_t s = a.layer();
  values.resize(e_count * n);
  b_row.resize(n);
  x_row.resize(n);
  const std::size_t base = (static_cast<std::size_t>(k) * a.ny + j) * n;
  for (int i = 0; i < a.nx; ++i) {
    const std::size_t c = base + static_cast<std::size_t>(i);
    double* v = &values[e_count * static_cast<std::size_t>(i)];
    std::fill(v, v + entries, 0.0);
    if (!a.unknown[c]) {  // identity row, decoupled: every face of c is 0
      v[0] = 1.0;
      b_row[i] = x_row[i] = 0.0;
      continue;
    }
    v[0] = a.diagonal(c);
    v[1] = i > 0 ? -a.east[c - 1] : 0.0;
    v[2] = -a.east[c];
    v[3] = j > 0 ? -a.north[c - n] : 0.0;
    v[4] = -a.north[c];
    if (with_up) {
      v[5] = k > 0 ? -a.up[c - s] : 0.0;
      v[6] = -a.up[c];
    }
    b_row[i] = b[c];
    x_row[i] = x[c];
  }
  HYPRE_Int entry_index[kStructStencilEntries] = {0, 1, 2, 3, 4, 5, 6};
  check_hypre(HYPRE_StructMatrixSetBoxValues(matrix, lo, hi, entries, entry_index, values.data()),
              "StructMatrixSetBoxValues");
  check_hypre(HYPRE_StructVectorSetBoxValues(this->b, lo, hi, b_row.data()),
              "StructVectorSetBoxValues");
  check_hypre(HYPRE_StructVectorSetBoxValues(this->x, lo, hi, x_row.data()),
              "StructVectorSetBoxValues");
}

void StructObjects::assemble() {
  check_hypre(HYPRE_StructMatrixAssemble(matrix), "StructMatrixAssemble");
  check_hypre(HYPRE_StructVectorAssemble(b), "StructVectorAssemble");
  check_hypre(HYPRE_StructVectorAssemble(x), "StructVectorAssemble");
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
