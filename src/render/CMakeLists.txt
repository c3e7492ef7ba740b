# SPDX-License-Identifier: Apache-2.0
# ghpf::render: pictures of plans (P, V, policy, paths) as RGB images. Rasterises on its own;
# it owns its picture type (render/rgb_image.hpp) and needs no I/O library.
add_library(ghpf_render
  arrow.cpp
  arrow_layer.cpp
  canvas.cpp
  colormap.cpp
  contour_layer.cpp
  disc.cpp
  line.cpp
  map_samples.cpp
  mask.cpp
  overlay_layer.cpp
  picture_frame.cpp
  plan_picture.cpp
  shading_layer.cpp
  volume_picture.cpp
)
add_library(ghpf::render ALIAS ghpf_render)
set_target_properties(ghpf_render PROPERTIES EXPORT_NAME render)
target_link_libraries(ghpf_render PUBLIC ghpf_core PRIVATE $<BUILD_INTERFACE:ghpf_build_flags>)
