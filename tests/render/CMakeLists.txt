# SPDX-License-Identifier: Apache-2.0
ghpf_add_test(render_tests test_plan_picture.cpp test_raster.cpp LIBS ghpf::render)
# The raster tests reach the renderer's private headers (src/render/*.hpp).
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)

# A picture gallery to judge the renderer by eye (not a test): render_gallery OUTPUT_DIR.
add_executable(render_gallery EXCLUDE_FROM_ALL render_gallery.cpp)
target_link_libraries(render_gallery PRIVATE ghpf::render ghpf_build_flags)
target_include_directories(render_gallery PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
