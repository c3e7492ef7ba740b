// SPDX-License-Identifier: Apache-2.0
// Internal: Anderson acceleration of a fixed-point iteration x = G(x) (Walker & Ni 2011).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

namespace ghpf::detail {

/// Keeps the last `depth` differences of iterates and residuals f = G(x) - x and proposes
///   x+ = x + beta f - (dX + beta dF) gamma,  gamma = argmin |f - dF gamma|,
/// which is the damped Picard step x + beta f when the history is empty. Only the entries with
/// mask[c] != 0 take part (the unknowns); the others are left as they are.
class AndersonMixing {
 public:
  AndersonMixing(std::size_t depth, std::span<const std::uint8_t> mask);

  /// x is the current iterate, g = G(x); x is overwritten with the next iterate.
  void step(std::span<double> x, std::span<const double> g, double beta);

  /// Forgets the history (after a step that made things worse).
  void reset();

  std::size_t history() const { return d_f_.size(); }

 private:
  std::size_t depth_;
  std::span<const std::uint8_t> mask_;
  std::vector<double> last_x_, last_f_;
  bool has_last_ = false;
  std::deque<std::vector<double>> d_x_, d_f_;
};

}  // namespace ghpf::detail
