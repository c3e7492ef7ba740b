# SPDX-License-Identifier: Apache-2.0
# End-to-end cases of `ghpf map ...` (docs/cli.md, docs/maptools.md). Included from
# CMakeLists.txt, so ghpf_cli_test, ${data} and ${gen} are those of that file.

# A costmap strip: FREE_SPACE, 100, LETHAL, NO_INFORMATION (nav2_costmap_2d values).
file(WRITE ${gen}/costmap_strip.pgm "P2\n4 1\n255\n0 100 254 255\n")
# A path through the gap of wall_gap.yaml (row j = 9) and one that leaves the map.
file(WRITE ${gen}/through_gap.csv "x,y\n-0.75,0.3\n0.75,0.3\n")
file(WRITE ${gen}/leaves_map.csv "x,y\n-0.75,0.3\n5.0,0.3\n")
file(WRITE ${gen}/bad_path.csv "x,y\n1,2\nthree,4\n")
set(dem ${GHPF_SHARED_DATA_DIR}/terrain/jacksboro_elevation_m.npy)
set(georef ${GHPF_SHARED_DATA_DIR}/terrain/jacksboro_elevation_m.json)
set(open ${data}/open_4x6.npy)

# ---- 0: success --------------------------------------------------------------------------------
ghpf_cli_test(map_help EXIT 0 ARGS map --help
  STDOUT "convert.*blur.*combine.*terrain.*quantise.*noise.*risk.*show")
# wall_gap.yaml is trinary: its 3 x 3 grey patch is unknown (9 cells), its wall 10 cells.
ghpf_cli_test(map_convert_nav2_unknown EXIT 0
  ARGS map convert --map ${data}/wall_gap.yaml --unknown 0.3 --out p.npy
  CREATES p.npy p.npy.json FILE_JSON p.npy.json resolution
  STDOUT "^ghpf map convert: wrote p.npy: 20 x 12 cells of 0.1 m, P mean 0\\.9[0-9]+ .* 10 forbidden, 9 unknown set to 0.3\n$")
ghpf_cli_test(map_convert_to_nav2 EXIT 0 ARGS map convert --map ${open} --out m.yaml
  CREATES m.yaml m.pgm FILE_REGEX m.yaml "^mode: scale$" m.yaml "^image: m.pgm$"
  MAGIC m.pgm 5035)
# Costs 0, 100, 254, 255 -> P 1, 1 - 100/253, 0, unknown (0.5): mean 0.526.
ghpf_cli_test(map_convert_costmap EXIT 0
  ARGS map convert --map ${gen}/costmap_strip.pgm --as costmap --out p.npy
  CREATES p.npy p.npy.json STDOUT "P mean 0\\.526 .* 1 forbidden, 1 unknown set to 0.5")
# A blur keeps a uniform map uniform and fills unknown cells from their known neighbours.
ghpf_cli_test(map_blur_uniform EXIT 0 ARGS map blur --map ${open} --sigma 2.5 --times 3 --out b.npy
  CREATES b.npy b.npy.json STDOUT "P mean 1\\.000 \\(min 1\\.000, max 1\\.000\\)")
ghpf_cli_test(map_blur_unknown EXIT 0 ARGS map blur --map ${data}/wall_gap.yaml --sigma 0.15
  --out b.png CREATES b.png MAGIC b.png 89504e470d0a1a0a STDOUT ", 0 unknown set to")
ghpf_cli_test(map_combine EXIT 0
  ARGS map combine --map ${data}/wall_gap.pgm --map ${data}/wall_gap.pgm --out c.npy
  CREATES c.npy c.npy.json STDOUT "10 forbidden")
# P >= 0.6 -> free: the grey patch (P = 128/255) joins the wall, 10 + 9 forbidden cells.
ghpf_cli_test(map_quantise EXIT 0 ARGS map quantise --map ${data}/wall_gap.pgm --threshold 0.6
  --out q.pgm CREATES q.pgm STDOUT "P mean 0\\.921 .* 19 forbidden")
ghpf_cli_test(map_noise EXIT 0
  ARGS map noise --size 50,40 --resolution 0.5 --origin 1,2 --seed 9 --low 0.2 --high 0.4
  --out n.npy CREATES n.npy n.npy.json FILE_REGEX n.npy "'shape': \\(40, 50\\)"
  STDOUT "50 x 40 cells of 0.5 m, P mean 0\\.(29|30)[0-9] \\(min 0\\.2[0-9]+, max 0\\.[34][0-9]+\\)")
if(EXISTS ${dem})
  # The shipped demo map is this command's output, byte for byte (maps/README.md).
  ghpf_cli_test(map_terrain_jacksboro EXIT 0
    ARGS map terrain --dem ${dem} --georef ${georef} --resolution 90 --s0 0.25 --s-max 0.5
    --levels 100 --out jacksboro.yaml
    CREATES jacksboro.yaml jacksboro.pgm
    SAME jacksboro.pgm ${PROJECT_SOURCE_DIR}/maps/jacksboro/jacksboro.pgm
         jacksboro.yaml ${PROJECT_SOURCE_DIR}/maps/jacksboro/jacksboro.yaml
    STDOUT "333 x 353 cells of 90 m")
endif()
# Risk 1/P is 1 on free cells and 2 on the unknown patch (P = 0.5): the patch is the top level,
# 9 of the 230 admissible cells; the path through the gap stays out of it.
ghpf_cli_test(map_risk_json EXIT 0
  ARGS map risk --map ${data}/wall_gap.yaml --path ${gen}/through_gap.csv --levels 0.85,0.95
  --json --png r.png --png-size 100
  CREATES r.png MAGIC r.png 89504e470d0a1a0a
  STDOUT "\"max_risk\":2\\.0,.*\"area_share\":0\\.0391304347826087[0-9]*,\"path_share\":0\\.0}"
  JSON_KEYS levels.1.threshold levels.0.area_share png)
# Costs 0, 100, 254, 255 -> P 1, 0.605, 0, unknown -> 0.5: risks 1, 1.65, inf, 2; the cell of
# risk 2 is the one admissible cell of the three at or above 0.95 * 2.
ghpf_cli_test(map_risk_costmap EXIT 0
  ARGS map risk --map ${gen}/costmap_strip.pgm --as costmap --levels 0.95 --json
  STDOUT "\"max_risk\":2\\.0,.*\"area_share\":0\\.3333333333333333[0-9]*}")
ghpf_cli_test(map_show EXIT 0 ARGS map show --map ${data}/wall_gap.yaml --path ${gen}/through_gap.csv
  --png s.png --png-size 64 CREATES s.png MAGIC s.png 89504e470d0a1a0a)

# ---- 2: usage ----------------------------------------------------------------------------------
ghpf_cli_test(map_usage_no_tool EXIT 2 ARGS map STDERR "subcommand")
ghpf_cli_test(map_usage_blur_no_sigma EXIT 2 ARGS map blur --map ${open} --out b.npy
  STDERR "--sigma" ABSENT b.npy)
ghpf_cli_test(map_usage_blur_bad_sigma EXIT 2 ARGS map blur --map ${open} --sigma 0 --out b.npy
  STDERR "--sigma: must be a positive number" ABSENT b.npy)
ghpf_cli_test(map_usage_bad_out EXIT 2 ARGS map convert --map ${open} --out p.txt
  STDERR "--out: 'p.txt' must end in .npy or .yaml" ABSENT p.txt)
ghpf_cli_test(map_usage_overwrite_input EXIT 2 ARGS map convert --map ${open} --out ${open}
  STDERR "would overwrite the input")
ghpf_cli_test(map_usage_combine_one EXIT 2 ARGS map combine --map ${open} --out c.npy
  STDERR "two or more layers" ABSENT c.npy)
ghpf_cli_test(map_usage_combine_grids EXIT 2
  ARGS map combine --map ${open} --map ${data}/wall_gap.yaml --out c.npy
  STDERR "are not on the same grid" ABSENT c.npy c.npy.json)
ghpf_cli_test(map_usage_quantise_zero EXIT 2 ARGS map quantise --map ${open} --threshold 0
  --out q.npy STDERR "threshold" ABSENT q.npy)
ghpf_cli_test(map_usage_noise_size EXIT 2 ARGS map noise --size 0,5 --out n.npy STDERR "--size")
ghpf_cli_test(map_usage_noise_range EXIT 2 ARGS map noise --size 5,5 --low 0.6 --high 0.5
  --out n.npy STDERR "--low < --high" ABSENT n.npy)
ghpf_cli_test(map_usage_terrain_unplaced EXIT 2 ARGS map terrain --dem ${open} --out t.npy
  STDERR "--dem-resolution" ABSENT t.npy)
ghpf_cli_test(map_usage_risk_levels EXIT 2 ARGS map risk --map ${open} --levels 0.5,1.5
  STDERR "--levels")
ghpf_cli_test(map_usage_resolution_nav2 EXIT 2
  ARGS map blur --map ${data}/wall_gap.yaml --resolution 2 --sigma 1 --out b.npy
  STDERR "places itself" ABSENT b.npy)

# ---- 3: io, 4: format, 5: invalid map, 6: invalid problem --------------------------------------
ghpf_cli_test(map_io_missing_map EXIT 3 ARGS map blur --map no_such.npy --sigma 1 --out b.npy
  STDERR "no_such.npy" ABSENT b.npy)
ghpf_cli_test(map_io_out_folder EXIT 3 ARGS map noise --size 4,4 --out no_dir/n.npy
  STDERR "folder 'no_dir' does not exist")
ghpf_cli_test(map_io_missing_georef EXIT 3 ARGS map terrain --dem ${open} --georef none.json
  --out t.npy STDERR "none.json" ABSENT t.npy)
ghpf_cli_test(map_format_bad_path EXIT 4 ARGS map risk --map ${data}/wall_gap.yaml
  --path ${gen}/bad_path.csv --png r.png STDERR "bad_path.csv:3" ABSENT r.png)
ghpf_cli_test(map_format_garbage_npy EXIT 4 ARGS map convert --map ${gen}/garbage.npy --out p.npy
  STDERR "garbage.npy" ABSENT p.npy)
if(EXISTS ${georef})
  ghpf_cli_test(map_format_georef_mismatch EXIT 4 ARGS map terrain --dem ${open} --georef ${georef}
    --out t.npy STDERR "shape_rows_cols" ABSENT t.npy)
endif()
ghpf_cli_test(map_invalid_nan EXIT 5 ARGS map blur --map ${data}/nan.npy --sigma 1 --out b.npy
  STDERR "nan.npy" ABSENT b.npy)
ghpf_cli_test(map_invalid_costmap_value EXIT 5 ARGS map convert --map ${data}/negative.npy
  --as costmap --out p.npy STDERR "cell \\(2, 1\\)" ABSENT p.npy)
ghpf_cli_test(map_problem_path_leaves EXIT 6 ARGS map risk --map ${data}/wall_gap.yaml
  --path ${gen}/leaves_map.csv --png r.png STDERR "leaves the map" ABSENT r.png)
