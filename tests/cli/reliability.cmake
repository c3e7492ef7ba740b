# SPDX-License-Identifier: Apache-2.0
# Issue 14: bad inputs a hostile user tried, each refused with one line and its exit code
# (docs/reliability.md has the catalogue). Included from CMakeLists.txt; uses its ${data}, ${gen},
# ${yaml}, ${ok_ends} and ghpf_cli_test().

# ---- no output overwrites an input or another output (exit 2) ---------------------------------
# The inputs live in their own folder: a failing guard would overwrite them, not the test data.
set(guard ${gen}/guard)
file(MAKE_DIRECTORY ${guard})
file(WRITE ${guard}/s.csv "x,y\n0.05,-0.35\n")
file(COPY ${data}/wall_gap.scen ${data}/wall_gap.map ${data}/wall_gap.yaml ${data}/wall_gap.pgm
     DESTINATION ${guard})
file(COPY_FILE ${data}/wall_gap.scen ${guard}/scen.csv)
file(WRITE ${guard}/d.csv "x,y,u,v\n-1,-0.6,1,0\n1,-0.6,1,0\n-1,0.6,1,0.5\n1,0.6,1,0.5\n")
file(COPY_FILE ${data}/open_4x6.npy ${guard}/d.npy)
file(COPY_FILE ${data}/wall_gap.pgm ${guard}/map.png)
file(COPY_FILE ${data}/wall_gap.scen ${guard}/scen.jsonl)
file(REMOVE ${guard}/hard.csv ${guard}/link.csv)
file(CREATE_LINK ${guard}/s.csv ${guard}/hard.csv)
file(CREATE_LINK ${guard}/s.csv ${guard}/link.csv SYMBOLIC)
set(starts_setting --setting dirichlet --goal 0.75,-0.35)

ghpf_cli_test(usage_overwrite_starts EXIT 2
  ARGS plan --map ${yaml} ${starts_setting} --starts ${guard}/s.csv --path ${guard}/s.csv
  STDERR "--path '.*s.csv' would overwrite the input --starts '.*s.csv'")
ghpf_cli_test(usage_overwrite_starts_hard_link EXIT 2
  ARGS plan --map ${yaml} ${starts_setting} --starts ${guard}/s.csv --path ${guard}/hard.csv
  STDERR "--path '.*hard.csv' would overwrite the input --starts")
ghpf_cli_test(usage_overwrite_starts_symlink EXIT 2
  ARGS plan --map ${yaml} ${starts_setting} --starts ${guard}/link.csv
       --path ${guard}/../guard/s.csv
  STDERR "--path '.*' would overwrite the input --starts '.*link.csv'")
ghpf_cli_test(usage_overwrite_scen EXIT 2
  ARGS plan --map ${guard}/wall_gap.map --scen ${guard}/scen.csv --path ${guard}/scen.csv
  STDERR "--path '.*' would overwrite the input --scen")
ghpf_cli_test(usage_overwrite_drift_path EXIT 2
  ARGS plan --map ${yaml} ${ok_ends} --drift ${guard}/d.csv --path ${guard}/d.csv
  STDERR "--path '.*' would overwrite the input --drift")
ghpf_cli_test(usage_overwrite_drift_profile EXIT 2
  ARGS plan --map ${yaml} ${ok_ends} --drift ${guard}/d.csv --drift-profile ${guard}/d.csv
  STDERR "--drift-profile '.*' would overwrite the input --drift")
ghpf_cli_test(usage_overwrite_drift_potential EXIT 2
  ARGS plan --map ${yaml} ${ok_ends} --drift ${guard}/d.npy --potential ${guard}/d.npy
  STDERR "--potential '.*' would overwrite the input --drift")
ghpf_cli_test(usage_overwrite_drift_out EXIT 2
  ARGS plan --map ${yaml} ${ok_ends} --drift ${guard}/d.npy --drift-out ${guard}/d.npy
  STDERR "--drift-out '.*' would overwrite the input --drift")
ghpf_cli_test(usage_overwrite_drift_outputs EXIT 2
  ARGS plan --map ${yaml} ${ok_ends} --drift vortex:ccw --drift-profile p.csv --path p.csv
  STDERR "--drift-profile and --path both write 'p.csv'" ABSENT p.csv)
ghpf_cli_test(usage_overwrite_nav2_image EXIT 2
  ARGS map convert --map ${guard}/wall_gap.yaml --out ${guard}/wall_gap.pgm
  STDERR "--out '.*wall_gap.pgm' would overwrite the input '.*wall_gap.pgm'")
# A PGM named .png is still read (by its magic bytes), so it can collide with --png.
ghpf_cli_test(simulate_usage_overwrite_map EXIT 2
  ARGS simulate --map ${guard}/map.png --start-cell 2,2 --goal-cell 17,2 --trials 1
       --png ${guard}/map.png
  STDERR "--png '.*map.png' would overwrite the input --map '.*map.png'")
ghpf_cli_test(compare_usage_overwrite_map EXIT 2
  ARGS compare --map ${guard}/map.png --start-cell 2,2 --goal-cell 17,2 --png ${guard}/map.png
  STDERR "--png '.*map.png' would overwrite the input --map")
ghpf_cli_test(bench_usage_overwrite_scen EXIT 2
  ARGS bench movingai ${guard}/wall_gap.map ${guard}/scen.jsonl --jsonl ${guard}/scen.jsonl
  STDERR "--jsonl '.*scen.jsonl' would overwrite the input SCEN")

# ---- no endless reads: a device, pipe or socket is refused before reading (exit 3) -------------
if(EXISTS /dev/zero)
  foreach(format image movingai nav2 npy)
    ghpf_cli_test(io_dev_zero_${format} EXIT 3
      ARGS plan --map /dev/zero --map-format ${format} --start-cell 1,1 --goal-cell 2,2
      STDERR "/dev/zero: cannot read: a device, not a regular file")
  endforeach()
  file(WRITE ${gen}/dev_zero_image.yaml "image: /dev/zero\nresolution: 0.1\norigin: [0, 0, 0]\n"
       "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n")
  ghpf_cli_test(io_dev_zero_nav2_image EXIT 3
    ARGS plan --map ${gen}/dev_zero_image.yaml --start-cell 1,1 --goal-cell 2,2
    STDERR "/dev/zero: cannot read: a device")
  # A link named like a data file, to a device: the kind of the file it reaches counts.
  file(REMOVE ${gen}/zero.npy)
  file(CREATE_LINK /dev/zero ${gen}/zero.npy SYMBOLIC)
  ghpf_cli_test(io_dev_zero_drift EXIT 3 ARGS plan --map ${yaml} ${ok_ends} --drift ${gen}/zero.npy
    STDERR "zero.npy: cannot read: a device")
endif()

# ---- messages: plain ranges, the file blamed, nothing raw or unprintable echoed ----------------
ghpf_cli_test(usage_max_iter_negative EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --max-iter -3
  STDERR "--max-iter: must be a whole number from 0 to 2147483647, got '-3'")
ghpf_cli_test(usage_scen_index_huge EXIT 2
  ARGS plan --map ${data}/wall_gap.map --scen ${data}/wall_gap.scen --scen-index 1099511627776
  STDERR "--scen-index: must be a whole number from 0 to 2147483647, got '1099511627776'")
ghpf_cli_test(usage_drift_time_negative EXIT 2
  ARGS plan --map ${yaml} ${ok_ends} --drift vortex:ccw --drift-time -1 STDERR "whole number")
file(WRITE ${gen}/bad_json_path.json "not json at all")
ghpf_cli_test(format_path_json_raw EXIT 4
  ARGS map risk --map ${yaml} --path ${gen}/bad_json_path.json
  STDERR "bad_json_path.json: invalid JSON: parse error at line 1, column 2")
# A number beyond double's range is nlohmann::json's out_of_range, not a parse_error: it left the
# readers of paths, sidecars and DEM georeferences uncaught (exit 1; found by the dem fuzzer).
file(WRITE ${gen}/overflow_path.json "{\"schema\": \"ghpf.path/1\", \"poses\": [1e999]}")
ghpf_cli_test(format_path_json_number_overflow EXIT 4
  ARGS map risk --map ${yaml} --path ${gen}/overflow_path.json
  STDERR "overflow_path.json: invalid JSON: number overflow parsing '1e999'")
# Control bytes and invalid UTF-8 of a file come back escaped (\x01, \xff) and cut short.
string(ASCII 1 27 soh_esc)
string(REPEAT "junk " 200 long_junk)
file(WRITE ${gen}/starts_control.txt "x,y\n0.5${soh_esc}${long_junk}\n")
ghpf_cli_test(format_starts_control_bytes EXIT 4
  ARGS plan --map ${yaml} --setting dirichlet --goal 0.75,-0.35 --starts ${gen}/starts_control.txt
  STDERR "got '0.5\\\\x01\\\\x1bjunk junk .*[.][.][.]'")
# A 3-D .npy that is cut short, or whose shape cannot exist, is the file's error (exit 4), not
# a --start-cell usage error: the header alone decides it is a volume.
# (data/truncated3d.npy: shape (2, 3, 4) of float64 but 40 bytes of data; data/huge3d.npy:
# shape (2^20, 2^20, 2^20) and no data.)
ghpf_cli_test(format_npy3d_truncated EXIT 4
  ARGS plan --map ${data}/truncated3d.npy --start-cell 0,0,0 --goal-cell 1,1,1
  STDERR "truncated3d.npy: truncated .npy data")
ghpf_cli_test(format_npy3d_huge EXIT 4
  ARGS plan --map ${data}/huge3d.npy --start-cell 0,0,0 --goal-cell 1,1,1 STDERR "huge3d.npy")
# A small PNG declaring a large image is refused from its header and chunk lengths, before a
# row is allocated: data/small_declares_large.png (111 bytes) declares 4000 x 3000 16-bit RGBA
# pixels (96 MB inflated; ghpf allocated 113 MB before libpng found the data missing), and
# data/small_declares_huge.png (177 bytes) 100000 x 100000, beyond the cell limit.
ghpf_cli_test(format_png_small_declares_large EXIT 4
  ARGS map show --map ${data}/small_declares_large.png --png out.png ABSENT out.png
  STDERR "small_declares_large.png: corrupt PNG: 54 bytes of image data cannot hold 4000 x 3000 pixels")
ghpf_cli_test(too_large_png_small_declares_huge EXIT 8
  ARGS plan --map ${data}/small_declares_huge.png --start-cell 1,1 --goal-cell 2,2
  STDERR "small_declares_huge.png: grid 100000 x 100000 exceeds the [0-9]+ cells that fit")

# ---- accepted nonsense, now refused -----------------------------------------------------------
file(WRITE ${gen}/thresholds.yaml "image: ${data}/wall_gap.pgm\nresolution: 0.1\n"
     "origin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.2\nfree_thresh: 0.6\n")
ghpf_cli_test(format_nav2_thresholds EXIT 4 ARGS plan --map ${gen}/thresholds.yaml ${ok_ends}
  STDERR "thresholds.yaml:6: key 'free_thresh' \\(0.6\\) must be below 'occupied_thresh' \\(0.2\\)")
file(WRITE ${gen}/image_nul.yaml "image: \"wall_gap.pgm\\0.png\"\nresolution: 0.1\n"
     "origin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.25\n")
ghpf_cli_test(format_nav2_image_nul EXIT 4 ARGS plan --map ${gen}/image_nul.yaml ${ok_ends}
  STDERR "image_nul.yaml:1: key 'image' holds a NUL byte")
# (--drift= rather than --drift "": ctest drops empty arguments. From a shell, --drift "" says
# "--drift: must not be empty"; both are exit 2, where an empty SPEC used to plan without drift.)
ghpf_cli_test(usage_drift_empty EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --drift=
  STDERR "--drift")
file(WRITE ${gen}/drift_lonlat.csv "lon,lat,u,v\n10,50,1,0\n11,50,1,0\n10,51,0,1\n11,51,0,1\n")
# A lon/lat CSV is a complete grid (the reader refuses holes), so without --drift-region the map
# spans its extent, as a NetCDF grid's: kept, documented in docs/drift.md and reliability.md.
ghpf_cli_test(drift_lonlat_csv_whole_grid EXIT 0
  ARGS plan --map ${yaml} ${ok_ends} --drift ${gen}/drift_lonlat.csv --quiet)
ghpf_cli_test(drift_lonlat_csv_region EXIT 0
  ARGS plan --map ${yaml} ${ok_ends} --drift ${gen}/drift_lonlat.csv --drift-region 10,50,11,51
  --quiet)
