// SPDX-License-Identifier: Apache-2.0
#include "ghpf/maptools/cost.hpp"

#include <cmath>
#include <sstream>

#include "ghpf/error.hpp"

namespace ghpf::maptools {
namespace {

// nav2_costmap_2d/cost_values.hpp
constexpr double kInscribed = 253.0;
constexpr double kLethal = 254.0;
constexpr double kNoInformation = 255.0;

[[noreturn]] void bad_cell(const GridGeometry& g, std::size_t k, double v, const char* expected) {
  const CellIndex c = g.cell_of_index(k);
  std::ostringstream msg;
  msg << "value at cell (" << c.i << ", " << c.j << ") is " << v << "; expected " << expected;
  throw Error(ErrorCode::kInvalidMap, msg.str());
}

bool is_integer_in(double v, double lo, double hi) {
  return v >= lo && v <= hi && std::floor(v) == v;
}

}  // namespace

Layer occupancy_to_layer(const Field<std::int8_t>& occupancy) {
  Layer out(occupancy.geometry());
  for (std::size_t k = 0; k < occupancy.size(); ++k) {
    const int occ = occupancy.storage()[k];
    if (occ == -1) {
      out.storage()[k] = kUnknown;
    } else if (occ >= 0 && occ <= 100) {
      out.storage()[k] = 1.0 - occ / 100.0;
    } else {
      bad_cell(occupancy.geometry(), k, occ, "an occupancy 0..100 or -1 (unknown)");
    }
  }
  return out;
}

Layer occupancy_values_to_layer(const Field<double>& occupancy) {
  Field<std::int8_t> occ(occupancy.geometry());
  for (std::size_t k = 0; k < occupancy.size(); ++k) {
    const double v = occupancy.storage()[k];
    if (!is_integer_in(v, -1.0, 100.0)) {
      bad_cell(occupancy.geometry(), k, v, "an integer occupancy 0..100 or -1 (unknown)");
    }
    occ.storage()[k] = static_cast<std::int8_t>(v);
  }
  return occupancy_to_layer(occ);
}

Layer costmap_to_layer(const Field<double>& cost) {
  Layer out(cost.geometry());
  for (std::size_t k = 0; k < cost.size(); ++k) {
    const double c = cost.storage()[k];
    if (!is_integer_in(c, 0.0, kNoInformation)) {
      bad_cell(cost.geometry(), k, c, "an integer cost 0..255");
    }
    double& p = out.storage()[k];
    if (c == kNoInformation) {
      p = kUnknown;
    } else if (c == kInscribed || c == kLethal) {
      p = 0.0;
    } else {
      p = 1.0 - c / kInscribed;
    }
  }
  return out;
}

}  // namespace ghpf::maptools
