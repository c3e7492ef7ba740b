# SPDX-License-Identifier: Apache-2.0
# ghpf::maptools: making and transforming P maps (docs/maptools.md). No third-party dependency.
add_library(ghpf_maptools
  blur.cpp
  combine.cpp
  cost.cpp
  layer.cpp
  noise.cpp
  quantise.cpp
  risk.cpp
  terrain.cpp
)
add_library(ghpf::maptools ALIAS ghpf_maptools)
set_target_properties(ghpf_maptools PROPERTIES EXPORT_NAME maptools)
target_link_libraries(ghpf_maptools PUBLIC ghpf_core PRIVATE $<BUILD_INTERFACE:ghpf_build_flags>)
