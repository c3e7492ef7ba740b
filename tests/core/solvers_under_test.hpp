// SPDX-License-Identifier: Apache-2.0
// Which solvers a solver test executable runs, and the name each gets in test listings.
// core_tests runs the built-in solvers; hypre_solver_tests (built with GHPF_TEST_HYPRE_SOLVERS
// when the hypre backend is) runs the same test bodies on the hypre backend, in executables of
// its own so that only they get the ctest environment hypre needs (tests/core/CMakeLists.txt).
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <string_view>
#include <vector>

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

/// gtest parameter names allow only [A-Za-z0-9_]: "hypre-pfmg" is listed as hypre_pfmg.
inline std::string solver_test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

}  // namespace ghpf::testing
