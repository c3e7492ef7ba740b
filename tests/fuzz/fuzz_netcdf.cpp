// SPDX-License-Identifier: Apache-2.0
// Fuzz harness: load_drift of a NetCDF file (classic, 64-bit offset, CDF5 or NetCDF-4/HDF5,
// through libnetcdf) resampled onto an 8 x 6 map. Byte 0 picks the options: bits 0-1 the
// --drift-time index, bit 2 a --drift-region, bit 3 --drift-vars U,V; the rest is the file.
#include "ghpf/io/drift_io.hpp"

#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view rest = ghpf::fuzz::as_text(data, size).substr(1);
  ghpf::io::DriftLoadOptions options;
  options.time_index = data[0] & 3;
  if ((data[0] & 4) != 0) options.region = std::array<double, 4>{-10.0, -5.0, 10.0, 5.0};
  if ((data[0] & 8) != 0) {
    // Moved in, not assigned from a literal: GCC 12 warns falsely (-Wrestrict) on the latter.
    options.u_variable = std::string(1, 'U');
    options.v_variable = std::string(1, 'V');
  }
  ghpf::GridGeometry map;
  map.nx = 8;
  map.ny = 6;
  map.resolution = 0.5;
  ghpf::fuzz::expect_ghpf_errors_only(
      [&] { ghpf::io::load_drift(ghpf::fuzz::as_file(rest, ".nc").string(), map, options); });
  return 0;
}
