// SPDX-License-Identifier: Apache-2.0
#include <string>

#include "ghpf/error.hpp"
#include "ghpf/solver/solver.hpp"
#include "solver/solvers.hpp"

#ifdef GHPF_HAVE_HYPRE
#include "solver/hypre/hypre_solvers.hpp"
#endif

namespace ghpf {

std::vector<std::string> solver_names() {
#ifdef GHPF_HAVE_HYPRE
  return {"mg", "cg", "hypre-pfmg", "hypre-boomeramg"};
#else
  return {"mg", "cg"};
#endif
}

std::unique_ptr<LinearSolver> make_solver(std::string_view name) {
  if (name == "mg") return std::make_unique<detail::MultigridCgSolver>();
  if (name == "cg") return std::make_unique<detail::JacobiCgSolver>();
#ifdef GHPF_HAVE_HYPRE
  if (name == "hypre-pfmg") return std::make_unique<detail::HyprePfmgCgSolver>();
  if (name == "hypre-boomeramg") return std::make_unique<detail::HypreBoomerAmgCgSolver>();
#endif
  std::string choices;
  for (const std::string& n : solver_names()) choices += (choices.empty() ? "" : ", ") + n;
  throw Error(ErrorCode::kUsage,
              "unknown solver '" + std::string(name) + "' (choose one of " + choices + ")");
}

}  // namespace ghpf
