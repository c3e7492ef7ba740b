// SPDX-License-Identifier: Apache-2.0
#include "solver/hypre/hypre_objects.hpp"

#include <algorithm>
#include <utility>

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

void IjObjects::assemble(MPI_Comm comm, const StencilSystem& a, std::span<const double> b,
                         std::span<const double> x, std::span<const HYPRE_BigInt> id,
                         std::size_t cell_begin, std::size_t cell_end, HYPRE_BigInt lower,
                         HYPRE_BigInt upper) {
  const auto own = static_cast<std::size_t>(upper - lower + 1);
  check_hypre(HYPRE_IJMatrixCreate(comm, lower, upper, lower, upper, &matrix), "IJMatrixCreate");
  check_hypre(HYPRE_IJMatrixSetObjectType(matrix, HYPRE_PARCSR), "IJMatrixSetObjectType");
  {
    std::vector<HYPRE_Int> sizes(own, a.has_up() ? 7 : 5);
    check_hypre(HYPRE_IJMatrixSetRowSizes(matrix, sizes.data()), "IJMatrixSetRowSizes");
  }
  check_hypre(HYPRE_IJMatrixInitialize(matrix), "IJMatrixInitialize");

  // One grid row of cells at a time: up to 5 (7 in 3D) entries per matrix row.
  const std::size_t n = static_cast<std::size_t>(a.nx);
  const std::size_t s = a.layer();
  const bool up = a.has_up();
  std::vector<HYPRE_Int> ncols;
  std::vector<HYPRE_BigInt> rows_here, cols;
  std::vector<double> values;
  for (std::size_t r0 = cell_begin; r0 < cell_end; r0 += n) {
    const std::size_t j = (r0 / n) % static_cast<std::size_t>(a.ny);
    const std::size_t k = r0 / s;
    ncols.clear();
    rows_here.clear();
    cols.clear();
    values.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t c = r0 + i;
      if (id[c] < 0) continue;
      HYPRE_Int count = 1;
      cols.push_back(id[c]);
      values.push_back(a.diagonal(c));
      auto couple = [&](std::size_t other, double g) {
        if (g != 0.0 && id[other] >= 0) {
          cols.push_back(id[other]);
          values.push_back(-g);
          ++count;
        }
      };
      if (i > 0) couple(c - 1, a.east[c - 1]);
      if (i + 1 < n) couple(c + 1, a.east[c]);
      if (j > 0) couple(c - n, a.north[c - n]);
      if (j + 1 < static_cast<std::size_t>(a.ny)) couple(c + n, a.north[c]);
      if (up && k > 0) couple(c - s, a.up[c - s]);
      if (up && k + 1 < static_cast<std::size_t>(a.nz)) couple(c + s, a.up[c]);
      rows_here.push_back(id[c]);
      ncols.push_back(count);
    }
    if (rows_here.empty()) continue;
    check_hypre(HYPRE_IJMatrixSetValues(matrix, static_cast<HYPRE_Int>(rows_here.size()),
                                        ncols.data(), rows_here.data(), cols.data(), values.data()),
                "IJMatrixSetValues");
  }
  check_hypre(HYPRE_IJMatrixAssemble(matrix), "IJMatrixAssemble");

  // The unknowns of the range come in cell order, which is their rows' order.
  std::vector<HYPRE_BigInt> indices;
  std::vector<double> b_values, x_values;
  indices.reserve(own);
  for (std::size_t c = cell_begin; c < cell_end; ++c) {
    if (id[c] < 0) continue;
    indices.push_back(id[c]);
    b_values.push_back(b[c]);
    x_values.push_back(x[c]);
  }
  for (auto [vector, values_in] :
       {std::pair{&this->b, &b_values}, std::pair{&this->x, &x_values}}) {
    check_hypre(HYPRE_IJVectorCreate(comm, lower, upper, vector), "IJVectorCreate");
    check_hypre(HYPRE_IJVectorSetObjectType(*vector, HYPRE_PARCSR), "IJVectorSetObjectType");
    check_hypre(HYPRE_IJVectorInitialize(*vector), "IJVectorInitialize");
    if (!indices.empty()) {
      check_hypre(HYPRE_IJVectorSetValues(*vector, static_cast<HYPRE_Int>(indices.size()),
                                          indices.data(), values_in->data()),
                  "IJVectorSetValues");
    }
    check_hypre(HYPRE_IJVectorAssemble(*vector), "IJVectorAssemble");
  }
}

void IjObjects::copy_solution(std::span<const HYPRE_BigInt> id, std::size_t cell_begin,
                              std::size_t cell_end, std::span<double> x_out) const {
  std::vector<HYPRE_BigInt> indices;
  for (std::size_t c = cell_begin; c < cell_end; ++c) {
    if (id[c] >= 0) indices.push_back(id[c]);
  }
  if (indices.empty()) return;
  std::vector<double> values(indices.size());
  check_hypre(HYPRE_IJVectorGetValues(x, static_cast<HYPRE_Int>(indices.size()), indices.data(),
                                      values.data()),
              "IJVectorGetValues");
  std::size_t k = 0;
  for (std::size_t c = cell_begin; c < cell_end; ++c) {
    if (id[c] >= 0) x_out[c] = values[k++];
  }
}

void StructObjects::create_pfmg(MPI_Comm comm) {
  check_hypre(HYPRE_StructPFMGCreate(comm, &pfmg), "StructPFMGCreate");
  HYPRE_StructPFMGSetMaxIter(pfmg, 1);
  HYPRE_StructPFMGSetTol(pfmg, 0.0);
  HYPRE_StructPFMGSetZeroGuess(pfmg);
  HYPRE_StructPFMGSetRAPType(pfmg, 0);
  HYPRE_StructPFMGSetRelaxType(pfmg, 1);
  HYPRE_StructPFMGSetNumPreRelax(pfmg, 1);
  HYPRE_StructPFMGSetNumPostRelax(pfmg, 1);
  HYPRE_StructPFMGSetSkipRelax(pfmg, 1);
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
