# Made by `ghpf map terrain`: P = exp(-(slope/0.25)^2), P = 0 where slope > 0.5, in steps of 1/100
# from jacksboro_elevation_m.npy; x east, y north, origin the DEM's south-west corner
image: jacksboro.pgm
mode: scale
resolution: 90
origin: [0, 0, 0.0]
negate: 0
occupied_thresh: 1.0
free_thresh: 0.0
