// SPDX-License-Identifier: Apache-2.0
// Fuzz harness: read_dem and what `ghpf map terrain` does with its result (resample, slope, P).
// Input layout: byte 0 picks how the elevation .npy is placed (bit 0: a georeference JSON, else
// bit 1: a ghpf sidecar beside it, bit 2: a --dem-resolution), byte 1 the output cell size
// (2^((b - 128) / 4) metres), bytes 2-3 the length n of the JSON (little-endian), then the n
// bytes of the JSON (the georeference or the sidecar), then the .npy.
#include <cmath>
#include <filesystem>
#include <optional>
#include <system_error>

#include "ghpf/io/dem.hpp"
#include "ghpf/maptools/terrain.hpp"

#include "fuzz_util.hpp"

namespace {

// Whether the resample that `resolution` asks for is small enough to run on every input, or
// so large that it must be refused before anything is allocated. In between it is a real
// allocation of up to the memory limit: correct, but too slow to repeat a million times.
bool worth_resampling(const ghpf::io::Dem& dem, double resolution) {
  const double nx = dem.z.nx() * dem.dx / resolution;
  const double ny = dem.z.ny() * dem.dy / resolution;
  const double cells = nx * ny;
  return !std::isfinite(cells) || cells <= 65536.0 || cells > 1e13;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const bool georef = (data[0] & 1) != 0;
  const bool sidecar = !georef && (data[0] & 2) != 0;
  const bool given_resolution = !georef && (data[0] & 4) != 0;
  const double resolution = std::exp2((static_cast<int>(data[1]) - 128) / 4.0);
  const std::size_t json_size = std::min<std::size_t>(data[2] | (data[3] << 8), size - 4);
  const std::string_view text = ghpf::fuzz::as_text(data, size);
  const std::string_view json = text.substr(4, json_size);
  const std::string_view npy_bytes = text.substr(4 + json_size);

  const std::filesystem::path npy = ghpf::fuzz::as_file(npy_bytes, ".npy");
  // The sidecar sits beside the .npy; the one of an earlier input must not place this one.
  std::filesystem::path beside = npy;
  beside += ".json";
  std::error_code ignored;
  if (sidecar) {
    ghpf::fuzz::as_file(json, ".npy.json");
  } else {
    std::filesystem::remove(beside, ignored);
  }
  const std::optional<std::filesystem::path> georef_file =
      georef ? std::optional(ghpf::fuzz::as_file(json, ".georef.json")) : std::nullopt;

  ghpf::fuzz::expect_ghpf_errors_only([&] {
    const ghpf::io::Dem dem = ghpf::io::read_dem(
        npy, georef_file, given_resolution ? std::optional(resolution * 3.0) : std::nullopt);
    // What read_dem promises: finite elevations on cells of a positive size whose extent, the
    // area `ghpf map terrain` resamples, is finite.
    if (!(dem.dx > 0.0 && dem.dy > 0.0 && std::isfinite(dem.dx * dem.z.nx()) &&
          std::isfinite(dem.dy * dem.z.ny()) && std::isfinite(dem.origin.x) &&
          std::isfinite(dem.origin.y))) {
      __builtin_trap();
    }
    for (const double z : dem.z.storage()) {
      if (!std::isfinite(z)) __builtin_trap();
    }
    if (!worth_resampling(dem, resolution)) return;
    const ghpf::Field<double> h =
        ghpf::maptools::resample_bilinear({dem.z, dem.dx, dem.dy}, resolution);
    ghpf::maptools::slope_to_fitness(ghpf::maptools::slope(h), {});
  });
  return 0;
}
