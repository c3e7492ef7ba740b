// SPDX-License-Identifier: Apache-2.0
#include <string>

#include "cg_solver.hpp"
#include "ghpf/error.hpp"
#include "ghpf/solver.hpp"

namespace ghpf {

std::vector<std::string> solver_names() {
  return {"mg", "cg"};
}

std::unique_ptr<LinearSolver> make_solver(std::string_view name) {
  if (name == "mg") return std::make_unique<detail::MultigridCgSolver>();
  if (name == "cg") return std::make_unique<detail::JacobiCgSolver>();
  throw Error(ErrorCode::kUsage, "unknown solver '" + std::string(name) + "' (choose mg or cg)");
}

}  // namespace ghpf
