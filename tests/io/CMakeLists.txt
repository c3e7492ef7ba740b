# SPDX-License-Identifier: Apache-2.0
# The tests parse written JSON with nlohmann-json; the library's own copy of it stays private.
find_package(nlohmann_json CONFIG REQUIRED)
ghpf_add_test(io_tests
  test_atomic_file.cpp
  test_image.cpp
  test_map_loader.cpp
  test_movingai.cpp
  test_nav2_map.cpp
  test_npy.cpp
  test_path_io.cpp
  test_volume_io.cpp
  test_path_read.cpp
  test_map_writer.cpp
  test_dem.cpp
  test_reliability.cpp
  LIBS ghpf::io nlohmann_json::nlohmann_json)

# Drift readers; the tests write tiny NetCDF files with the netCDF C API themselves.
find_package(netCDF CONFIG REQUIRED)
ghpf_add_test(drift_io_tests test_drift_io.cpp LIBS ghpf::io netCDF::netcdf)
