// SPDX-License-Identifier: Apache-2.0
// Number formatting shared by every command's summary line and JSON report, so that the same
// value prints the same way in `plan`, `compare`, `bench` and the volume and drift reports.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

namespace ghpf::cli {

using Json = nlohmann::ordered_json;

/// printf into a std::string (the report lines are short; longer output is cut at 511 bytes).
std::string format(const char* pattern, auto... values) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, pattern, values...);
  return buffer;
}

/// Metres with as many decimals as a reader can use: 123.4 m but 0.85 m.
inline std::string metres(double value) {
  if (!std::isfinite(value)) return format("%g m", value);
  return format(std::fabs(value) >= 10.0 ? "%.1f m" : "%.2f m", value);
}

/// A JSON number, or null where the value is not finite (JSON has no NaN or infinity).
inline Json number(double value) {
  return std::isfinite(value) ? Json(value) : Json(nullptr);
}

}  // namespace ghpf::cli
