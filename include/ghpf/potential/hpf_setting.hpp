// SPDX-License-Identifier: Apache-2.0
// The four HPF settings of the paper's Fig. 7: which boundary value problem gives V.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ghpf {

/// Boundary value problem solved for V (docs/settings.md). Only kNeumann needs a start; the
/// others give a policy towards the goal from every admissible cell at once.
enum class HpfSetting {
  /// eq. (10): div(P grad V) = 0, V(start) = 1, V(goal) = 0, zero flux through the map edge
  /// and into P = 0 (homogeneous Neumann). The default.
  kNeumann,
  /// div(P grad V) = 0, V(goal) = 0, a uniform inflow through every admissible map-edge face
  /// (non-homogeneous Neumann) that the goal absorbs; zero flux into P = 0. V is scaled to
  /// [0, 1].
  kNeumannInflow,
  /// div(P grad V) = 0, V = 1 on the map edge and on the faces of P = 0 cells, V(goal) = 0.
  kDirichlet,
  /// del^4 V = 0 (13-point operator) on the cells with P > 0 connected to the goal, V = 1 on a
  /// two-cell band of forbidden and outside cells (V = 1 and zero normal difference: the
  /// clamped-plate data), V(goal) = 0. Uses P only through its support.
  kBiharmonic,
};

/// "neumann", "neumann-inflow", "dirichlet", "biharmonic".
std::string_view hpf_setting_name(HpfSetting setting);

/// The setting of a name written by hpf_setting_name; nullopt for anything else.
std::optional<HpfSetting> parse_hpf_setting(std::string_view name);

/// Every name, in the order of the enum.
std::vector<std::string> hpf_setting_names();

/// Whether the setting needs a start (only kNeumann: its source is the start).
inline bool needs_start(HpfSetting setting) {
  return setting == HpfSetting::kNeumann;
}

}  // namespace ghpf
