# SPDX-License-Identifier: Apache-2.0
# ghpf CLI test map (nav2 map_server format): 2 m x 1.2 m, wall with a gap near the north edge.
image: wall_gap.pgm
mode: trinary
resolution: 0.1
origin: [-1.0, -0.6, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.25
