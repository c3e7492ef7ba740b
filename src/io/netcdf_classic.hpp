// SPDX-License-Identifier: Apache-2.0
// Internal: the header of a NetCDF classic file checked against the file's size before
// libnetcdf reads it.
#pragma once

#include <filesystem>

namespace ghpf::io::detail {

/// For a classic NetCDF file (magic "CDF" and version 1, 2 or 5: classic, 64-bit offset,
/// 64-bit data), walks the header and checks that every count, name, attribute and fixed-size
/// variable it declares fits in the bytes the file has. libnetcdf 4.9 allocates by the declared
/// lengths before reading them: a 755-byte file declaring a name of 5e18 bytes asked calloc
/// for it (found by the netcdf fuzzer; tests/fuzz/regressions/netcdf). Error(kFormat) naming
/// the file for a header that does not fit; other files (NetCDF-4 is HDF5) are left alone.
void check_netcdf_classic_header(const std::filesystem::path& file);

}  // namespace ghpf::io::detail
