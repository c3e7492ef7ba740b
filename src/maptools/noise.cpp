// SPDX-License-Identifier: Apache-2.0
#include "ghpf/maptools/noise.hpp"

#include <cmath>
#include <random>

#include "ghpf/error.hpp"

namespace ghpf::maptools {

FitnessMap white_noise(const GridGeometry& geometry, std::uint64_t seed, double low, double high) {
  if (!(low >= 0.0 && low < high && high <= 1.0)) {
    throw Error(ErrorCode::kUsage, "noise: need 0 <= --low < --high <= 1");
  }
  FitnessMap p(geometry);
  std::mt19937_64 engine(seed);
  constexpr double kScale = 0x1p-53;
  for (double& v : p.storage()) {
    const double u = (static_cast<double>(engine() >> 11) + 0.5) * kScale;  // in (0, 1)
    v = low + (high - low) * u;
  }
  return p;
}

}  // namespace ghpf::maptools
