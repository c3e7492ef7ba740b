# SPDX-License-Identifier: Apache-2.0
# ghpf::io: map, image, array and path files. Third-party libraries stay private.
find_package(yaml-cpp CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
# NetCDF drift fields (docs/drift.md): Debian's libnetcdf-dev ships a CMake package.
find_package(netCDF CONFIG REQUIRED)

add_library(ghpf_io
  atomic_file.cpp
  dem.cpp
  drift_csv.cpp
  drift_netcdf.cpp
  drift_npy.cpp
  drift_spec.cpp
  grid_sidecar.cpp
  image.cpp
  image_pgm.cpp
  image_png.cpp
  io_error.cpp
  map_loader.cpp
  map_writer.cpp
  movingai_map.cpp
  movingai_scen.cpp
  movingai_3d.cpp
  netcdf_classic.cpp
  nav2_occupancy.cpp
  nav2_yaml.cpp
  npy_header.cpp
  npy_read.cpp
  npy_write.cpp
  path_io.cpp
  path_read.cpp
  text_parse.cpp
  volume_loader.cpp
  vtk_image.cpp
)
add_library(ghpf::io ALIAS ghpf_io)
set_target_properties(ghpf_io PROPERTIES EXPORT_NAME io)
# A static ghpf_io hands yaml-cpp and libpng on to the final link (cmake/ghpfConfig.cmake.in
# finds them, and netCDF); the header-only JSON library and the build flags stay in this tree.
target_link_libraries(ghpf_io
  PUBLIC ghpf_core
  PRIVATE $<BUILD_INTERFACE:ghpf_build_flags> yaml-cpp PNG::PNG netCDF::netcdf
          $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
