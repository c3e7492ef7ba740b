// SPDX-License-Identifier: Apache-2.0
#include "ghpf/potential/hpf_setting.hpp"

#include <array>
#include <utility>

namespace ghpf {

namespace {

constexpr std::array<std::pair<HpfSetting, std::string_view>, 4> kNames = {{
    {HpfSetting::kNeumann, "neumann"},
    {HpfSetting::kNeumannInflow, "neumann-inflow"},
    {HpfSetting::kDirichlet, "dirichlet"},
    {HpfSetting::kBiharmonic, "biharmonic"},
}};

}  // namespace

std::string_view hpf_setting_name(HpfSetting setting) {
  for (const auto& [s, name] : kNames) {
    if (s == setting) return name;
  }
  return "unknown";
}

std::optional<HpfSetting> parse_hpf_setting(std::string_view name) {
  for (const auto& [s, n] : kNames) {
    if (n == name) return s;
  }
  return std::nullopt;
}

std::vector<std::string> hpf_setting_names() {
  std::vector<std::string> names;
  for (const auto& entry : kNames) names.emplace_back(entry.second);
  return names;
}

}  // namespace ghpf
