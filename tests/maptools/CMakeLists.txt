# SPDX-License-Identifier: Apache-2.0
ghpf_add_test(maptools_tests
  test_blur.cpp
  test_cost.cpp
  test_layers.cpp
  test_noise.cpp
  test_risk.cpp
  test_terrain.cpp
  LIBS ghpf::maptools)
