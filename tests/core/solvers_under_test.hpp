// SPDX-License-Identifier: Apache-2.0
// Which solvers a solver test executable runs, in which dimensions, and the name each gets in
// test listings.
// core_tests runs the built-in solvers; hypre_solver_tests (built with GHPF_TEST_HYPRE_SOLVERS
// when the hypre backend is) runs the same test bodies on the hypre backend, in executables of
// its own so that only they get the ctest environment hypre needs (tests/core/CMakeLists.txt).
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ghpf/potential/potential.hpp"
#include "ghpf/solver/solver.hpp"

namespace ghpf::testing {

inline bool is_hypre_solver(std::string_view name) {
  return name.starts_with("hypre-");
}

inline std::vector<std::string> solvers_under_test() {
#ifdef GHPF_TEST_HYPRE_SOLVERS
  constexpr bool kHypre = true;
#else
  constexpr bool kHypre = false;
#endif
  std::vector<std::string> out;
  for (const std::string& name : solver_names()) {
    if (is_hypre_solver(name) == kHypre) out.push_back(name);
  }
  return out;
}

/// A solver test's parameter: the solver and the dimension it runs in.
struct SolverCase {
  int dim;
  std::string solver;
};
inline void PrintTo(const SolverCase& c, std::ostream* os) {
  *os << c.solver << " " << c.dim << "d";
}

/// Every solver under test in both dimensions.
inline std::vector<SolverCase> solver_cases() {
  std::vector<SolverCase> out;
  for (const int dim : {2, 3}) {
    for (const std::string& name : solvers_under_test()) out.push_back({dim, name});
  }
  return out;
}

/// gtest parameter names allow only [A-Za-z0-9_]: "hypre-pfmg" in 3D is listed as hypre_pfmg_3d.
inline std::string solver_case_name(const ::testing::TestParamInfo<SolverCase>& info) {
  std::string name = info.param.solver + "_" + std::to_string(info.param.dim) + "d";
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

/// The fixture of a TEST_P over SolverCase: the options that pick the solver, the dimension.
class SolverTest : public ::testing::TestWithParam<SolverCase> {
 protected:
  PotentialOptions options() const {
    PotentialOptions o;
    o.solver = GetParam().solver;
    return o;
  }
  int dim() const { return GetParam().dim; }
};

/// Calls f(std::integral_constant<int, D>) for the run-time dimension `dim`: a TEST_P body over
/// SolverCase is then written once, `constexpr int D = decltype(d)::value;` inside.
template <class F>
void in_dimension(int dim, F&& f) {
  if (dim == 2) {
    f(std::integral_constant<int, 2>{});
  } else {
    f(std::integral_constant<int, 3>{});
  }
}

}  // namespace ghpf::testing
