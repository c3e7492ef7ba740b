// SPDX-License-Identifier: Apache-2.0
// Fuzz harness: load_drift: a drift CSV or (ny, nx, 2) .npy resampled onto an 8 x 6 map; the first
// byte picks which.
#include "ghpf/io/drift_io.hpp"

#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ghpf::fuzz::as_text(data, size);
  if (size == 0) return 0;
  const bool csv = (data[0] & 1) != 0;
  const std::string_view rest = text.substr(1);
  ghpf::GridGeometry map;
  map.nx = 8;
  map.ny = 6;
  map.resolution = 0.5;
  ghpf::fuzz::expect_ghpf_errors_only([&] {
    ghpf::io::load_drift(ghpf::fuzz::as_file(rest, csv ? ".csv" : ".npy").string(), map);
  });
  return 0;
}
