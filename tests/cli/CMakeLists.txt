# SPDX-License-Identifier: Apache-2.0
# End-to-end tests of the ghpf binary: one ctest case per row of the exit-code table in
# docs/cli.md, plus the outputs of a successful plan. Each case runs expect.cmake.

set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${gen})

# ---- broken and oversized inputs, written at configure time (no binary files in git) ------------
file(WRITE ${gen}/garbage.yaml "image: [unclosed\n  resolution: : :\n")
file(WRITE ${gen}/no_resolution.yaml "image: ${data}/wall_gap.pgm\norigin: [0, 0, 0]\n")
file(WRITE ${gen}/missing_image.yaml
     "image: not_there.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
     "occupied_thresh: 0.65\nfree_thresh: 0.25\n")
file(WRITE ${gen}/truncated.pgm "P5\n20 12\n255\nonly a few bytes")
file(WRITE ${gen}/garbage.pgm "P5\n20 twelve\n255\n")
string(ASCII 137 80 78 71 13 10 26 10 png_signature)
file(WRITE ${gen}/garbage.png "${png_signature}this is not a chunk stream")
file(WRITE ${gen}/garbage.map "type octile\nheight 3\nwidth 4\nmap\n....\n..\n")
file(WRITE ${gen}/garbage.npy "this is not a NumPy file\n")
file(WRITE ${gen}/garbage.scen "version 1\n0\twall_gap.map\ttwenty\n")
# A header claiming 200000 x 200000 cells (4e10): must be refused before allocating.
file(WRITE ${gen}/huge.pgm "P5\n200000 200000\n255\n")
# An open 600 x 600 field: a CG solve to 1e-14 takes seconds, long enough to be interrupted.
string(REPEAT "." 600 row)
string(REPEAT "${row}\n" 600 rows)
file(WRITE ${gen}/open_600.map "type octile\nheight 600\nwidth 600\nmap\n${rows}")

# ghpf_cli_test(NAME EXIT code ARGS args... [STDERR regex] [STDOUT regex] [CREATES files...]
#   [ABSENT files...] [JSON_KEYS keys...] [FILE_JSON file key...] [MAGIC file hex...]
#   [FILE_REGEX file regex...] [SAME file reference...] [WRAP command...] [ALLOW_STDERR]
#   [ALLOW_STDOUT])
# Output file names are relative to a fresh folder that is also the working directory.
# Every failing case also checks that stderr is exactly one `ghpf: error:` line and (without
# --json) stdout is empty; every passing case that stderr is empty unless ALLOW_STDERR.
function(ghpf_cli_test name)
  cmake_parse_arguments(T "ALLOW_STDERR;ALLOW_STDOUT" "EXIT;STDERR;STDOUT"
                        "ARGS;CREATES;ABSENT;JSON_KEYS;FILE_JSON;MAGIC;FILE_REGEX;SAME;WRAP" ${ARGN})
  set(defs -DGHPF=$<TARGET_FILE:ghpf> -DEXIT=${T_EXIT}
           -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/out/${name})
  foreach(var ARGS CREATES ABSENT JSON_KEYS FILE_JSON MAGIC FILE_REGEX SAME WRAP)
    list(JOIN T_${var} "|" joined)
    list(APPEND defs "-D${var}=${joined}")
  endforeach()
  if(NOT T_EXIT EQUAL 0)
    list(APPEND defs -DONE_LINE_STDERR=ON)
    if(NOT DEFINED T_STDERR)
      set(T_STDERR ".")
    endif()
    set(T_STDERR "^ghpf: error: .*${T_STDERR}")
    if(NOT T_ALLOW_STDOUT)
      list(APPEND defs -DEMPTY_STDOUT=ON)
    endif()
  elseif(NOT T_ALLOW_STDERR)
    list(APPEND defs -DEMPTY_STDERR=ON)
  endif()
  if(DEFINED T_STDERR)
    list(APPEND defs "-DSTDERR_REGEX=${T_STDERR}")
  endif()
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DSTDOUT_REGEX=${T_STDOUT}")
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P
                                    ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 20 LABELS cli)
endfunction()

# A problem that has a path: west room to east room through the gap (docs/cli.md examples).
set(yaml ${data}/wall_gap.yaml)
set(ok_ends --start -0.75,-0.35 --goal 0.75,-0.35)

# ---- 0: success -------------------------------------------------------------------------------
ghpf_cli_test(version EXIT 0 ARGS --version STDOUT "^ghpf ${PROJECT_VERSION}\n$")
ghpf_cli_test(help EXIT 0 ARGS --help STDOUT "plan")
ghpf_cli_test(plan_help EXIT 0 ARGS plan --help STDOUT "--start-cell.*--scen.*--potential")
ghpf_cli_test(summary EXIT 0 ARGS plan --map ${yaml} ${ok_ends}
  STDOUT "^ghpf: path [0-9.]+ m, risk [0-9.]+ m, min P [0-9.]+, [0-9]+ iterations \\(mg\\), residual [-+.e0-9]+, [0-9]+ cells excluded, solve [0-9.]+ s, trace [0-9.]+ s, total [0-9.]+ s\n$")
ghpf_cli_test(path_json EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --path path.json --frame-id odom
  CREATES path.json
  FILE_JSON path.json schema path.json poses.0.pose.position.x path.json header.frame_id
  FILE_REGEX path.json "odom")
ghpf_cli_test(path_csv EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --path path.csv
  CREATES path.csv FILE_REGEX path.csv "^x,y$" path.csv "^-?[0-9.]+,-?[0-9.]+$")
ghpf_cli_test(fields EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --potential V.npy --policy U.npy
  CREATES V.npy V.npy.json U.npy U.npy.json
  MAGIC V.npy 934e554d5059 U.npy 934e554d5059
  FILE_REGEX V.npy "'shape': \\(12, 20\\)" U.npy "'shape': \\(12, 20, 2\\)"
             V.npy.json "potential V" U.npy.json "1/m"
  FILE_JSON V.npy.json schema U.npy.json resolution)
ghpf_cli_test(png EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --png plan.png --png-size 200 --contours 4
  CREATES plan.png MAGIC plan.png 89504e470d0a1a0a)
ghpf_cli_test(png_no_arrows EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --png plan.png --no-arrows --png-size 200
  --contours 0 CREATES plan.png MAGIC plan.png 89504e470d0a1a0a)
ghpf_cli_test(json EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --json --path p.json CREATES p.json
  STDOUT "^{[^\n]*}\n$"
  JSON_KEYS length_m risk min_fitness total_turning_rad max_curvature_per_m points reached_goal
            iterations solver relative_residual converged unknowns excluded_cells forbidden_cells
            fallback_steps times.solve_s times.trace_s times.total_s times.load_s map.nx map.ny
            map.resolution map.origin start.x start.y start.cell goal.cell outputs.path)
ghpf_cli_test(image_cells EXIT 0
  ARGS plan --map ${data}/wall_gap.pgm --resolution 0.5 --origin 10,20 --start-cell 2,2
       --goal-cell 17,2 --json
  STDOUT "\"resolution\":0.5" JSON_KEYS length_m)
ghpf_cli_test(movingai_scen EXIT 0
  ARGS plan --map ${data}/wall_gap.map --scen ${data}/wall_gap.scen --scen-index 1 --json
  STDOUT "\"start\":{[^}]*\"cell\":\\[1,10\\]" JSON_KEYS length_m scenario.optimal_length)
# The summary names the objective and how the path ended (PlanStatus), in 2D as in 3D.
ghpf_cli_test(json_objective_status EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --json
  STDOUT "^{\"schema\":\"ghpf.plan_summary/1\",\"setting\":\"neumann\",\"objective\":\"harmonic\",\"status\":\"reached\",")
# V of the risk objective is metres of risk to the goal, on maps too (it said V(start)=1).
ghpf_cli_test(objective_risk_sidecar EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --objective risk
  --quiet --potential v.npy CREATES v.npy v.npy.json FILE_REGEX v.npy.json "risk potential v")
ghpf_cli_test(map_format_any_case EXIT 0 ARGS plan --map ${data}/wall_gap.pgm --map-format Image
  --start-cell 2,2 --goal-cell 17,2 --quiet)
ghpf_cli_test(npy_map EXIT 0 ARGS plan --map ${data}/open_4x6.npy --start-cell 0,0 --goal-cell 5,3)
ghpf_cli_test(solver_cg EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --solver cg --tol 1e-8
  STDOUT "iterations \\(cg\\)")
if(GHPF_HAVE_HYPRE)
  # The hypre backend through the CLI. OpenMPI never frees its start-up allocations: leak checks
  # off under ASan for these two cases only (as for hypre_solver_tests).
  foreach(backend pfmg boomeramg)
    ghpf_cli_test(solver_hypre_${backend} EXIT 0 ARGS plan --map ${yaml} ${ok_ends}
      --solver hypre-${backend} --tol 1e-8 STDOUT "iterations \\(hypre-${backend}\\)")
    if(GHPF_SANITIZE)
      set_tests_properties(cli.solver_hypre_${backend} PROPERTIES
                           ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    endif()
  endforeach()
endif()
ghpf_cli_test(floor EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --floor 0.01)
ghpf_cli_test(quiet EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --quiet STDOUT "^$")
ghpf_cli_test(progress_json_lines EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --progress
  ALLOW_STDERR STDERR "{\"event\":\"solved\"")

# ---- 2: usage ---------------------------------------------------------------------------------
ghpf_cli_test(usage_no_subcommand EXIT 2 ARGS STDERR "subcommand")
ghpf_cli_test(usage_missing_map EXIT 2 ARGS plan --start-cell 1,1 --goal-cell 2,2 STDERR "--map")
ghpf_cli_test(usage_start_and_start_cell EXIT 2
  ARGS plan --map ${yaml} --start 0,0 --start-cell 1,1 --goal-cell 2,2 STDERR "excludes")
ghpf_cli_test(usage_no_goal EXIT 2 ARGS plan --map ${yaml} --start-cell 1,1 STDERR "--goal")
ghpf_cli_test(usage_bad_number EXIT 2 ARGS plan --map ${yaml} --start 1,x --goal 0,0
  STDERR "--start: expected X,Y in metres, got '1,x'")
ghpf_cli_test(usage_bad_cell EXIT 2 ARGS plan --map ${yaml} --start-cell 1.5,2 --goal-cell 3,3
  STDERR "--start-cell: expected I,J")
ghpf_cli_test(usage_unknown_solver EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --solver amg
  STDERR "--solver")
ghpf_cli_test(usage_bad_tolerance EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --tol -1 STDERR "--tol")
ghpf_cli_test(usage_unknown_option EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --frobnicate)
ghpf_cli_test(usage_bad_path_extension EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --path x.txt
  STDERR "--path: 'x.txt' must end in .json or .csv" ABSENT x.txt)
ghpf_cli_test(usage_bad_png_extension EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --png x.jpg
  STDERR "--png" ABSENT x.jpg)
ghpf_cli_test(usage_same_output EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --potential a.npy
  --policy a.npy STDERR "both write" ABSENT a.npy)
ghpf_cli_test(usage_needs_png EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --no-arrows STDERR "--png")
ghpf_cli_test(usage_scen_index EXIT 2
  ARGS plan --map ${data}/wall_gap.map --scen ${data}/wall_gap.scen --scen-index 7
  STDERR "--scen-index 7")
ghpf_cli_test(usage_resolution_nav2 EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --resolution 2
  STDERR "--resolution applies to image and .npy maps")
ghpf_cli_test(usage_json_error EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --path x.txt --json
  ALLOW_STDOUT STDOUT "^{\"error\":\"usage\",\"message\":[^\n]*}\n$" JSON_KEYS error message)

# ---- 3: io ------------------------------------------------------------------------------------
ghpf_cli_test(io_missing_map EXIT 3 ARGS plan --map no_such_map.yaml ${ok_ends}
  STDERR "no_such_map.yaml")
ghpf_cli_test(io_missing_image EXIT 3 ARGS plan --map ${gen}/missing_image.yaml ${ok_ends}
  STDERR "not_there.pgm")
ghpf_cli_test(io_missing_scen EXIT 3 ARGS plan --map ${data}/wall_gap.map --scen no_such.scen
  STDERR "no_such.scen")
ghpf_cli_test(io_output_folder EXIT 3 ARGS plan --map ${yaml} ${ok_ends} --path no_dir/p.json
  STDERR "folder 'no_dir' does not exist")

# ---- 4: format --------------------------------------------------------------------------------
ghpf_cli_test(format_yaml_garbage EXIT 4 ARGS plan --map ${gen}/garbage.yaml ${ok_ends}
  STDERR "garbage.yaml")
ghpf_cli_test(format_yaml_missing_key EXIT 4 ARGS plan --map ${gen}/no_resolution.yaml ${ok_ends}
  STDERR "resolution")
ghpf_cli_test(format_pgm_truncated EXIT 4 ARGS plan --map ${gen}/truncated.pgm --start-cell 1,1
  --goal-cell 2,2 STDERR "truncated.pgm")
ghpf_cli_test(format_pgm_garbage EXIT 4 ARGS plan --map ${gen}/garbage.pgm --start-cell 1,1
  --goal-cell 2,2 STDERR "garbage.pgm")
ghpf_cli_test(format_png_garbage EXIT 4 ARGS plan --map ${gen}/garbage.png --start-cell 1,1
  --goal-cell 2,2 STDERR "garbage.png")
ghpf_cli_test(format_map_garbage EXIT 4 ARGS plan --map ${gen}/garbage.map --start-cell 1,1
  --goal-cell 2,2 STDERR "garbage.map")
ghpf_cli_test(format_npy_garbage EXIT 4 ARGS plan --map ${gen}/garbage.npy --start-cell 1,1
  --goal-cell 2,2 STDERR "garbage.npy")
ghpf_cli_test(format_scen_garbage EXIT 4 ARGS plan --map ${data}/wall_gap.map
  --scen ${gen}/garbage.scen STDERR "garbage.scen")

# ---- 5: invalid map ---------------------------------------------------------------------------
foreach(bad nan inf negative above_one)
  ghpf_cli_test(invalid_map_${bad} EXIT 5 ARGS plan --map ${data}/${bad}.npy --start-cell 0,0
    --goal-cell 5,3 STDERR "${bad}.npy")
endforeach()

# ---- 6: invalid problem -----------------------------------------------------------------------
ghpf_cli_test(problem_start_outside EXIT 6 ARGS plan --map ${yaml} --start 5,5 --goal 0.75,-0.35
  STDERR "start")
ghpf_cli_test(problem_goal_cell_outside EXIT 6 ARGS plan --map ${yaml} --start-cell 2,2
  --goal-cell 20,0 STDERR "goal cell \\(20, 0\\) is outside the map \\(20 x 12 cells\\)")
ghpf_cli_test(problem_start_forbidden EXIT 6 ARGS plan --map ${yaml} --start-cell 10,0
  --goal-cell 17,2 STDERR "start")
ghpf_cli_test(problem_goal_forbidden EXIT 6 ARGS plan --map ${yaml} --start-cell 2,2
  --goal-cell 10,5 STDERR "goal")
ghpf_cli_test(problem_same_cell EXIT 6 ARGS plan --map ${yaml} --start -0.78,-0.38
  --goal -0.72,-0.32)
ghpf_cli_test(problem_scen_other_map EXIT 4 ARGS plan --map ${data}/open_4x6.npy
  --scen ${data}/wall_gap.scen STDERR "20 x 12 map")
# A failing run writes nothing, even the outputs it could have written.
ghpf_cli_test(problem_no_partial_outputs EXIT 6 ARGS plan --map ${yaml} --start-cell 2,2
  --goal-cell 10,5 --png out.png --path out.json --potential V.npy
  ABSENT out.png out.json V.npy V.npy.json)
ghpf_cli_test(problem_json_error EXIT 6 ARGS plan --map ${yaml} --start-cell 10,0 --goal-cell 17,2
  --json ALLOW_STDOUT STDOUT "\"error\":\"invalid_problem\"" JSON_KEYS message)

# ---- 7 .. 10 ----------------------------------------------------------------------------------
ghpf_cli_test(no_path EXIT 7 ARGS plan --map ${data}/two_rooms.map --start-cell 2,2
  --goal-cell 17,2 --path p.json ABSENT p.json)
ghpf_cli_test(too_large EXIT 8 ARGS plan --map ${gen}/huge.pgm --start-cell 1,1 --goal-cell 2,2
  STDERR "huge.pgm")
set_tests_properties(cli.too_large PROPERTIES TIMEOUT 5)
ghpf_cli_test(not_converged EXIT 9 ARGS plan --map ${yaml} ${ok_ends} --solver cg --max-iter 1
  --path p.json ABSENT p.json STDERR "did not converge")
find_program(GHPF_TIMEOUT_PROGRAM timeout)
if(GHPF_TIMEOUT_PROGRAM)
  # SIGINT after 1.5 s, mid-solve (this CG solve takes 4-9 s on the 2-core machines; 0.5 s
  # could land before the handler is installed when a loaded machine is slow to load the
  # shared libraries); --preserve-status passes ghpf's own exit code through.
  ghpf_cli_test(cancelled EXIT 10
    WRAP ${GHPF_TIMEOUT_PROGRAM} --signal=INT --preserve-status 1.5
    ARGS plan --map ${gen}/open_600.map --start-cell 0,0 --goal-cell 599,599 --solver cg
         --tol 1e-14 --max-iter 100000000 --png p.png ABSENT p.png)
endif()

# ---- volumes: the same command on a .3dmap, a VTK image and a 3-D .npy ------------------------
# A 12 x 10 x 8 box with a wall at x = 6 open above (z = 7) and to the north (y >= 8).
set(box_voxels "")
foreach(k RANGE 0 6)
  foreach(j RANGE 0 7)
    string(APPEND box_voxels "6 ${j} ${k}\n")
  endforeach()
endforeach()
file(WRITE ${gen}/box.3dmap "voxel 12 10 8\n${box_voxels}")
file(WRITE ${gen}/box.3dscen "version 1\nbox.3dmap\n1 1 1 10 8 6 13.0 1.0\n2 2 2 11 9 30 40.0 1.0\n")
# A pocket sealed on all six sides around voxel (3, 3, 3).
file(WRITE ${gen}/pocket.3dmap
     "voxel 8 8 8\n2 3 3\n4 3 3\n3 2 3\n3 4 3\n3 3 2\n3 3 4\n")
file(WRITE ${gen}/garbage.3dmap "voxel 12 10\n1 2 3\n")
file(WRITE ${gen}/huge.3dmap "voxel 100000 100000 100000\n")
file(WRITE ${gen}/box.vtk
     "# vtk DataFile Version 3.0\nbox\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 4 4 4\n"
     "ORIGIN 10 20 30\nSPACING 0.5 0.5 0.5\nCELL_DATA 27\nSCALARS P float 1\n"
     "LOOKUP_TABLE default\n1 1 1 1 1 1 1 1 1\n1 1 1 1 0 1 1 1 1\n1 1 1 1 1 1 1 1 1\n")
file(WRITE ${gen}/above_one.vtk
     "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 4 4 4\n"
     "ORIGIN 0 0 0\nSPACING 1 1 1\nCELL_DATA 27\nSCALARS P float 1\n"
     "LOOKUP_TABLE default\n1 1 1 1 1 1 1 1 1\n1 1 1 1 1.5 1 1 1 1\n1 1 1 1 1 1 1 1 1\n")
set(box ${gen}/box.3dmap)
set(box_ends --start 1.5,1.5,1.5 --goal 10.5,8.5,6.5)

ghpf_cli_test(volume_summary EXIT 0 ARGS plan --map ${box} ${box_ends}
  STDOUT "^ghpf: path [0-9.]+ m, risk [0-9.]+ m, min P 1.00, [0-9]+ iterations \\(mg\\), residual [-+.e0-9]+, 0 voxels excluded, solve [0-9.]+ s, trace [0-9.]+ s, total [0-9.]+ s\n$")
ghpf_cli_test(volume_outputs EXIT 0
  ARGS plan --map ${box} --start-cell 1,1,1 --goal-cell 10,8,6 --path p.json --potential V.vtk
       --policy U.npy --png pic.png --json
  CREATES p.json V.vtk U.npy U.npy.json pic.png
  JSON_KEYS length_m risk reached_goal map.nz start.z goal.cell
  FILE_JSON p.json poses.0.pose.position.z U.npy.json origin
  MAGIC V.vtk 232076746b20 U.npy 934e554d5059 pic.png 89504e470d0a1a0a
  FILE_REGEX V.vtk "^DIMENSIONS 13 11 9$" V.vtk "^CELL_DATA 960$" V.vtk "^SCALARS V double 1$")
ghpf_cli_test(volume_csv EXIT 0 ARGS plan --map ${box} ${box_ends} --path p.csv --quiet
  CREATES p.csv FILE_REGEX p.csv "^x,y,z$" p.csv "^1.5,1.5,1.5$")
ghpf_cli_test(volume_scen EXIT 0
  ARGS plan --map ${box} --scen ${gen}/box.3dscen --scen-index 0 --json
  STDOUT "\"start\":{\"x\":1.5,\"y\":1.5,\"z\":1.5,\"cell\":\\[1,1,1\\]}.*\"scenario\":{\"index\":0,\"optimal_length\":13.0}"
  JSON_KEYS scenario.optimal_length)
ghpf_cli_test(volume_vtk_map EXIT 0
  ARGS plan --map ${gen}/box.vtk --start 10.25,20.25,30.25 --goal 11.25,21.25,31.25 --json
  STDOUT "\"kind\":\"vtk\".*\"origin\":\\[10.0,20.0,30.0\\]" JSON_KEYS length_m)
# V of one plan, as an (nz, ny, nx) .npy with its sidecar, is a volume map for the next.
ghpf_cli_test(volume_npy_out EXIT 0 ARGS plan --map ${box} ${box_ends} --potential V.npy --quiet
  CREATES V.npy V.npy.json FILE_JSON V.npy.json shape)
ghpf_cli_test(volume_npy_map EXIT 0
  ARGS plan --map ${CMAKE_CURRENT_BINARY_DIR}/out/volume_npy_out/V.npy --start-cell 2,1,1
       --goal-cell 9,8,6 --json
  STDOUT "\"kind\":\"npy\".*\"nz\":8" JSON_KEYS length_m)
set_tests_properties(cli.volume_npy_out PROPERTIES FIXTURES_SETUP volume_npy)
set_tests_properties(cli.volume_npy_map PROPERTIES FIXTURES_REQUIRED volume_npy)
ghpf_cli_test(volume_start_2d EXIT 2 ARGS plan --map ${box} --start 1.5,1.5 --goal 10.5,8.5,6.5
  STDERR "--start: expected X,Y,Z")
ghpf_cli_test(volume_cell_2d EXIT 2 ARGS plan --map ${box} --start-cell 1,1 --goal-cell 10,8,6
  STDERR "--start-cell: expected I,J,K")
ghpf_cli_test(volume_bad_output EXIT 2 ARGS plan --map ${box} ${box_ends} --potential V.png
  STDERR "--potential: 'V.png' must end in .vtk or .npy" ABSENT V.png)
ghpf_cli_test(volume_start_outside EXIT 6 ARGS plan --map ${box} --start 1.5,1.5,8.5
  --goal 10.5,8.5,6.5 --path p.json STDERR "start \\(1.5, 1.5, 8.5\\) m is outside the volume"
  ABSENT p.json)
ghpf_cli_test(volume_cell_outside EXIT 6 ARGS plan --map ${box} --start-cell 1,1,8
  --goal-cell 10,8,6 STDERR "start voxel \\(1, 1, 8\\) is outside the volume")
ghpf_cli_test(volume_start_in_wall EXIT 6 ARGS plan --map ${box} --start-cell 6,3,3
  --goal-cell 10,8,6 STDERR "start voxel \\(6, 3, 3\\) is forbidden")
ghpf_cli_test(volume_goal_in_wall EXIT 6 ARGS plan --map ${box} --start-cell 1,1,1
  --goal-cell 6,7,0 --path p.json ABSENT p.json STDERR "goal voxel \\(6, 7, 0\\) is forbidden")
ghpf_cli_test(volume_same_voxel EXIT 6 ARGS plan --map ${box} --start-cell 4,4,4
  --goal-cell 4,4,4 STDERR "same voxel \\(4, 4, 4\\); nothing to plan")
# Two world points in one voxel are the same problem.
ghpf_cli_test(volume_same_voxel_points EXIT 6 ARGS plan --map ${box} --start 4.1,4.2,4.3
  --goal 4.9,4.8,4.7 --json ALLOW_STDOUT STDOUT "\"error\":\"invalid_problem\""
  STDERR "same voxel \\(4, 4, 4\\)")
ghpf_cli_test(volume_scen_index EXIT 2 ARGS plan --map ${box} --scen ${gen}/box.3dscen
  --scen-index 2 STDERR "--scen-index 2: .* has problems 0..1")
ghpf_cli_test(volume_invalid_p EXIT 5 ARGS plan --map ${gen}/above_one.vtk
  --start-cell 0,0,0 --goal-cell 2,2,2 STDERR "above_one.vtk: P at voxel")
ghpf_cli_test(volume_scen_outside EXIT 6
  ARGS plan --map ${box} --scen ${gen}/box.3dscen --scen-index 1 STDERR "goal voxel.*outside")
ghpf_cli_test(volume_no_path EXIT 7 ARGS plan --map ${gen}/pocket.3dmap --start-cell 0,0,0
  --goal-cell 3,3,3 --png p.png ABSENT p.png STDERR "not connected")
ghpf_cli_test(volume_garbage EXIT 4 ARGS plan --map ${gen}/garbage.3dmap ${box_ends}
  STDERR "garbage.3dmap:1")
ghpf_cli_test(volume_too_large EXIT 8 ARGS plan --map ${gen}/huge.3dmap ${box_ends}
  STDERR "huge.3dmap")

# ---- ghpf map: the map tools --------------------------------------------------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/map_tools.cmake)

# ---- ghpf compare -----------------------------------------------------------------------------
set(planner_rows "ghpf +[0-9.]+ .*\nastar +[0-9.]+ .*\ndstar_lite +[0-9.]+ .*\nfmm1 +[0-9.]+ .*\nfmm2 +[0-9.]+ .*\nleast_risk +[0-9.]+ ")
ghpf_cli_test(compare_table EXIT 0 ARGS compare --map ${yaml} ${ok_ends}
  STDOUT "^ghpf compare: .*wall_gap.yaml \\(20 x 12 cells, 0.1 m\\).*\nplanner +length m +risk m +risk/opt +min P +turning rad +max curv 1/m +time ms\n${planner_rows}.*optimum \\(least risk of least_risk, A\\*, D\\* Lite, FMM\\): [0-9.]+ m\n$")
ghpf_cli_test(compare_json EXIT 0 ARGS compare --map ${yaml} ${ok_ends} --json
  STDOUT "^{[^\n]*}\n$"
  JSON_KEYS schema optimum.risk planners.0.planner planners.0.length planners.0.risk
            planners.0.risk_ratio planners.0.time_s planners.0.poses.0.pose.position.x
            planners.1.poses.0.pose.orientation.w planners.4.planner planners.4.min_fitness)
ghpf_cli_test(compare_png EXIT 0 ARGS compare --map ${yaml} ${ok_ends} --png cmp.png --png-size 200
  CREATES cmp.png MAGIC cmp.png 89504e470d0a1a0a STDOUT "fmm2")
ghpf_cli_test(compare_obstruct EXIT 0 ARGS compare --map ${data}/wall_gap.map --start-cell 2,2
  --goal-cell 17,2 --obstruct --obstruct-size 3
  STDOUT "after blocking [0-9]+ cells.*ghpf \\(warm\\).*ghpf \\(cold\\).*dstar_lite \\(incremental\\).*replan: D\\* Lite [0-9.]+ ms incremental.*GHPF [0-9.]+ ms warm-started")
ghpf_cli_test(compare_obstruct_json EXIT 0 ARGS compare --map ${data}/wall_gap.map --start-cell 2,2
  --goal-cell 17,2 --obstruct --json
  JSON_KEYS obstruct.side obstruct.cells.0 obstruct.optimum.risk obstruct.planners.0.time_s
            obstruct.planners.3.mode obstruct.planners.3.expanded)
ghpf_cli_test(compare_scen EXIT 0 ARGS compare --map ${data}/wall_gap.map --scen ${data}/wall_gap.scen
  --scen-index 1 --json JSON_KEYS planners.1.length)
ghpf_cli_test(compare_usage_no_goal EXIT 2 ARGS compare --map ${yaml} --start-cell 1,1
  STDERR "compare: give --goal")
ghpf_cli_test(compare_usage_png_extension EXIT 2 ARGS compare --map ${yaml} ${ok_ends} --png x.jpg
  STDERR "--png" ABSENT x.jpg)
ghpf_cli_test(compare_usage_obstruct_size EXIT 2 ARGS compare --map ${yaml} ${ok_ends}
  --obstruct-size 3 STDERR "--obstruct")
ghpf_cli_test(compare_missing_map EXIT 3 ARGS compare --map no_such.yaml ${ok_ends}
  STDERR "no_such.yaml")
ghpf_cli_test(compare_start_forbidden EXIT 6 ARGS compare --map ${yaml} --start-cell 10,0
  --goal-cell 17,2 STDERR "start")
ghpf_cli_test(compare_no_path EXIT 7 ARGS compare --map ${data}/two_rooms.map --start-cell 2,2
  --goal-cell 17,2 --png p.png ABSENT p.png STDERR "no path")
ghpf_cli_test(compare_no_path_json EXIT 7 ARGS compare --map ${data}/two_rooms.map --start-cell 2,2
  --goal-cell 17,2 --json ALLOW_STDOUT STDOUT "\"error\":\"no_path\"")

# ---- ghpf bench -------------------------------------------------------------------------------
file(WRITE ${gen}/two_rooms.scen "version 1\n0\ttwo_rooms.map\t20\t12\t2\t9\t17\t9\t19.97056275\n"
     "0\ttwo_rooms.map\t20\t12\t1\t1\t4\t10\t10.24264069\n")
file(WRITE ${gen}/small.scen "version 1\n0\tsmall.map\t4\t4\t0\t0\t1\t1\t1.41421356\n")
ghpf_cli_test(bench_table EXIT 0 ARGS bench movingai ${data}/wall_gap.map ${data}/wall_gap.scen
  STDOUT "^planner +success +risk/opt +p95 +len/opt +p95 +turning rad +median ms +total s\nghpf +2/2 .*\nastar +2/2 .*\nfmm2 +2/2 [^\n]*\nleast_risk +2/2 [^\n]*\nrisk/opt")
ghpf_cli_test(bench_jsonl EXIT 0 ARGS bench movingai ${data}/wall_gap.map ${data}/wall_gap.scen
  --count 1 --jsonl runs.jsonl --json
  CREATES runs.jsonl FILE_REGEX runs.jsonl "^{\"suite\":\"movingai\",.*\"planner\":\"astar\",\"ok\":true,.*\"scen_optimal\":20.72792206"
  JSON_KEYS schema planners.0.success_rate planners.0.risk_ratio_median planners.4.time_s_total
            outputs.jsonl)
ghpf_cli_test(bench_blur EXIT 0 ARGS bench movingai ${data}/wall_gap.map ${data}/wall_gap.scen
  --blur 1.5 --json STDOUT "\"successes\":2" JSON_KEYS planners.1.length_ratio_p95)
ghpf_cli_test(bench_progress EXIT 0 ARGS bench movingai ${data}/wall_gap.map ${data}/wall_gap.scen
  --progress ALLOW_STDERR STDERR "{\"event\":\"problem\",\"done\":2,\"of\":2")
# Problems without a path are failures of every planner, not an error of the run.
ghpf_cli_test(bench_no_path EXIT 0 ARGS bench movingai ${data}/two_rooms.map ${gen}/two_rooms.scen
  --json STDOUT "\"planner\":\"ghpf\",\"problems\":2,\"successes\":1")
ghpf_cli_test(bench_usage_no_suite EXIT 2 ARGS bench STDERR "subcommand")
ghpf_cli_test(bench_usage_no_scen EXIT 2 ARGS bench movingai ${data}/wall_gap.map STDERR "scen")
ghpf_cli_test(bench_usage_count EXIT 2 ARGS bench movingai ${data}/wall_gap.map
  ${data}/wall_gap.scen --count 0 STDERR "--count")
ghpf_cli_test(bench_usage_jsonl_extension EXIT 2 ARGS bench movingai ${data}/wall_gap.map
  ${data}/wall_gap.scen --jsonl runs.txt STDERR "--jsonl" ABSENT runs.txt)
ghpf_cli_test(bench_missing_scen EXIT 3 ARGS bench movingai ${data}/wall_gap.map no_such.scen
  STDERR "no_such.scen")
ghpf_cli_test(bench_garbage_scen EXIT 4 ARGS bench movingai ${data}/wall_gap.map ${gen}/garbage.scen
  --jsonl runs.jsonl ABSENT runs.jsonl STDERR "garbage.scen")
ghpf_cli_test(bench_scen_other_map EXIT 4 ARGS bench movingai ${data}/wall_gap.map ${gen}/small.scen
  STDERR "4 x 4 map")

# ---- ghpf bench replan: a change sequence on the wall-gap map ------------------------------
ghpf_cli_test(bench_replan_json EXIT 0 ARGS bench replan --map ${yaml} ${ok_ends} --changes 4
  --change mixed --block 3 --json --jsonl replan.jsonl
  CREATES replan.jsonl
  FILE_REGEX replan.jsonl "^{\"step\":0,\"change\":\"obstruct\",\"cells\":[0-9]+,\"reuse\":\"warm_start\","
  JSON_KEYS schema replan_median_s fresh_median_s dstar_lite_median_s max_deviation_cells
            reuse.warm_start outputs.jsonl
  STDOUT "\"changes\":4,\"skipped\":0,")
# A goal-rooted setting: the robot advancing is a new trace on the same field.
ghpf_cli_test(bench_replan_start EXIT 0 ARGS bench replan --map ${yaml} ${ok_ends} --changes 3
  --change start --setting dirichlet --json STDOUT "\"replan_iterations_median\":0.0,.*\"reuse\":{\"field\":3}}")
ghpf_cli_test(bench_replan_table EXIT 0 ARGS bench replan --map ${yaml} ${ok_ends} --changes 2
  --change local --block 2
  STDOUT "^replan local on 20 x 12: [0-9]+ changes \\([0-9]+ skipped: no path\\)\n  session replan  median")
ghpf_cli_test(bench_replan_usage_change EXIT 2 ARGS bench replan --map ${yaml} ${ok_ends}
  --change nope STDERR "--change")
ghpf_cli_test(bench_replan_forbidden_start EXIT 6 ARGS bench replan --map ${yaml} --start 0.0,-0.35
  --goal 0.75,-0.35 STDERR "start cell \\(10, 2\\) is forbidden")
ghpf_cli_test(bench_replan_usage_jsonl_extension EXIT 2 ARGS bench replan --map ${yaml} ${ok_ends}
  --jsonl replan.txt STDERR "--jsonl" ABSENT replan.txt)

# ---- ghpf bench movingai3d: the volume suite on the 12 x 10 x 8 box ---------------------------
# 0: over the wall; 1: a short hop on one side (26-connected optimum 1 + sqrt 2); 2: a start in
# the wall (a failed problem); 3: start == goal (skipped); 4: along row j = k = 1 to the far side
# of the wall, which a window of margin 0 seals off.
file(WRITE ${gen}/box_bench.3dscen "version 1\nbox.3dmap\n1 1 1 10 8 6 13.0 1.0\n"
     "2 2 2 4 3 2 2.41421356 1.0\n6 3 3 10 8 6 10.0 1.0\n3 3 3 3 3 3 0.0 1.0\n"
     "1 1 1 10 1 1 13.5 1.0\n")
file(WRITE ${gen}/garbage.3dscen "version 1\nbox.3dmap\n1 1 1 10 8\n")
set(box_bench ${box} ${gen}/box_bench.3dscen)
ghpf_cli_test(bench3d_table EXIT 0 ARGS bench movingai3d ${box_bench}
  STDOUT "^planner +success .*\nghpf +3/4 [^\n]*\nrisk/opt, len/opt: against the scenario's 26-connected optimal length")
ghpf_cli_test(bench3d_jsonl EXIT 0 ARGS bench movingai3d ${box_bench} --jsonl runs.jsonl --json
  CREATES runs.jsonl
  FILE_REGEX runs.jsonl "^{\"suite\":\"movingai3d\",\"map\":\"[^\"]*box.3dmap\",\"problem\":0,\"planner\":\"ghpf\",\"ok\":true,.*\"reached_goal\":true,\"fallback_steps\":0,\"iterations\":[1-9][0-9]*,.*\"voxels\":960,\"scen_optimal\":13.0,.*\"window\":null}$"
             runs.jsonl "^{[^\n]*\"problem\":2,\"planner\":\"ghpf\",\"ok\":false,\"error\":\"invalid_problem\",\"length\":null,[^\n]*\"message\":\"start voxel \\(6, 3, 3\\) is forbidden"
  JSON_KEYS schema reference planners.0.length_ratio_median planners.0.risk_ratio_p95
            planners.0.time_s_total outputs.jsonl
  STDOUT "\"planner\":\"ghpf\",\"problems\":4,\"successes\":3,")
# A window of margin 0: problem 1 is solved on its 3 x 2 x 1 box, problem 4's box has no way
# round the wall; --count 2 takes the first and the last problem.
ghpf_cli_test(bench3d_window EXIT 0 ARGS bench movingai3d ${box_bench} --window 0 --jsonl w.jsonl
  --progress ALLOW_STDERR STDERR "{\"event\":\"problem\",\"done\":5,\"of\":5,\"index\":4}"
  CREATES w.jsonl
  FILE_REGEX w.jsonl "\"problem\":1,.*\"ok\":true,.*\"voxels\":6,.*\"window\":0}$"
             w.jsonl "\"problem\":2,.*\"message\":\"start voxel \\(6, 3, 3\\) is forbidden"
             w.jsonl "\"problem\":4,.*\"ok\":false,\"error\":\"no_path\",.*\"message\":\"no path inside the window \\(1, 1, 1\\) .. \\(10, 1, 1\\): goal voxel \\(10, 1, 1\\)")
ghpf_cli_test(bench3d_count EXIT 0 ARGS bench movingai3d ${box_bench} --count 2 --json
  STDOUT "\"problems\":2,\"successes\":2,")
ghpf_cli_test(bench3d_usage_window EXIT 2 ARGS bench movingai3d ${box_bench} --window -1
  STDERR "--window")
ghpf_cli_test(bench3d_usage_no_scen EXIT 2 ARGS bench movingai3d ${box} STDERR "scen")
ghpf_cli_test(bench3d_missing_map EXIT 3 ARGS bench movingai3d no_such.3dmap
  ${gen}/box_bench.3dscen STDERR "no_such.3dmap")
ghpf_cli_test(bench3d_garbage_map EXIT 4 ARGS bench movingai3d ${gen}/garbage.3dmap
  ${gen}/box_bench.3dscen STDERR "garbage.3dmap:1")
ghpf_cli_test(bench3d_garbage_scen EXIT 4 ARGS bench movingai3d ${box} ${gen}/garbage.3dscen
  --jsonl runs.jsonl ABSENT runs.jsonl STDERR "garbage.3dscen:3")
ghpf_cli_test(bench3d_scen_other_map EXIT 6 ARGS bench movingai3d ${box} ${gen}/box.3dscen
  --jsonl runs.jsonl ABSENT runs.jsonl
  STDERR "box.3dscen:4: goal voxel \\(11, 9, 30\\) is outside '[^']*box.3dmap' \\(12 x 10 x 8 voxels\\)")
ghpf_cli_test(bench3d_too_large EXIT 8 ARGS bench movingai3d ${gen}/huge.3dmap
  ${gen}/box_bench.3dscen STDERR "huge.3dmap")

# ---- --drift (docs/drift.md) --------------------------------------------------------------------
file(WRITE ${gen}/drift_east.csv "x,y,u,v\n-1,-0.6,1,0\n1,-0.6,1,0\n-1,0.6,1,0.5\n1,0.6,1,0.5\n")
file(WRITE ${gen}/drift_far.csv "x,y,u,v\n5,5,1,0\n6,5,1,0\n5,6,1,0\n6,6,1,0\n")
file(WRITE ${gen}/drift_garbage.csv "x,y,u,v\n0,0,1,zero\n")
ghpf_cli_test(drift_summary EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --drift vortex:ccw
  STDOUT "^ghpf: path .*, drift: [0-9]+ outer iterations, residual [-+.e0-9]+, harvesting [0-9.]+ \\(blind [0-9.]+\\), U/length [0-9.]+ \\(blind [0-9.]+\\), time [-+.e0-9]+ s \\(blind [-+.e0-9]+ s\\) at 2 m/s\n$")
ghpf_cli_test(drift_outputs EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --drift random:7:0.3 --json
  --drift-out d.npy --drift-profile p.csv --png d.png --png-size 200 --path p.json
  CREATES d.npy d.npy.json p.csv d.png p.json
  JSON_KEYS drift.outer_iterations drift.residual drift.change drift.converged drift.history
            drift.aware.harvesting_fraction drift.aware.cost_u_m drift.aware.time_s
            drift.blind.harvesting_fraction drift.blind.energy_j drift.vehicle.speed_mps
            outputs.drift outputs.drift_profile
  MAGIC d.npy 934e554d5059 d.png 89504e47
  FILE_JSON d.npy.json units
  FILE_REGEX p.csv "^path,s_m,x_m,y_m,heading_rad,drift_rad,difference_rad,drift_speed_mps" p.csv
             "aware,[-+.e0-9]+,[-+.e0-9]+" p.csv "blind,[-+.e0-9]+,")
ghpf_cli_test(drift_csv EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --drift ${gen}/drift_east.csv
  --vehicle-speed 3 --policy-arrows --png d.png --png-size 100 CREATES d.png)
ghpf_cli_test(drift_zero EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --drift uniform:0,0 --json
  STDOUT "\"outer_iterations\":0,")
ghpf_cli_test(drift_progress EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --drift vortex:cw --progress
  --quiet ALLOW_STDERR STDERR "\"event\":\"drift_iteration\",\"iteration\":0,")
if(EXISTS ${GHPF_SHARED_DATA_DIR}/drift/ncar_uv300_wind/uv300.nc)
  ghpf_cli_test(drift_netcdf EXIT 0 ARGS plan --map ${data}/open_4x6.npy --start-cell 0,1
    --goal-cell 5,2 --drift ${GHPF_SHARED_DATA_DIR}/drift/ncar_uv300_wind/uv300.nc
    --drift-region -80,20,10,70 --drift-time 0 --vehicle-speed 100 --json STDOUT "\"kind\":\"netcdf\"")
endif()
ghpf_cli_test(usage_drift_generator EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --drift vortex:up
  STDERR "--drift 'vortex:up': expected vortex:ccw")
ghpf_cli_test(usage_drift_needs_drift EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --drift-out d.npy
  STDERR "--drift")
ghpf_cli_test(usage_drift_out_extension EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --drift
  vortex:ccw --drift-out d.txt STDERR "--drift-out: 'd.txt' must end in .npy")
ghpf_cli_test(usage_drift_region EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --drift vortex:ccw
  --drift-region 1,2,3 STDERR "--drift-region")
ghpf_cli_test(usage_drift_region_metres EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --drift
  ${gen}/drift_east.csv --drift-region 0,0,1,1 STDERR "applies to lon/lat sources")
# Drift in a volume (it was refused): eq. (17) on the 7-point operator, the blind path beside it,
# the profile with z, the drift written on the volume's voxels.
ghpf_cli_test(volume_drift EXIT 0 ARGS plan --map ${box} ${box_ends} --drift vortex:ccw:0.5
  --drift-profile prof.csv --drift-out d.npy --path p.json --png pic.png --json
  STDOUT "\"drift\":{\"source\":\"vortex ccw[^\"]*\",\"kind\":\"vortex\",.*\"converged\":true"
  CREATES prof.csv d.npy d.npy.json p.json pic.png
  FILE_REGEX prof.csv "^path,s_m,x_m,y_m,z_m,heading_rad,drift_rad,difference_rad,drift_speed_mps$"
  FILE_REGEX d.npy.json "w_up")
ghpf_cli_test(usage_drift_volume_two_components EXIT 2 ARGS plan --map ${box} ${box_ends}
  --drift uniform:0.5,0.2 STDERR "expected uniform:U,V,W in a volume")
ghpf_cli_test(usage_drift_volume_arrows EXIT 2 ARGS plan --map ${box} ${box_ends}
  --drift uniform:0.5,0.2,0 --png p.png --policy-arrows STDERR "--policy-arrows: pictures of volumes")
ghpf_cli_test(io_drift_missing EXIT 3 ARGS plan --map ${yaml} ${ok_ends} --drift no_such.npy
  STDERR "no_such.npy")
ghpf_cli_test(format_drift_csv EXIT 4 ARGS plan --map ${yaml} ${ok_ends} --drift
  ${gen}/drift_garbage.csv STDERR "drift_garbage.csv:2: v is not a finite number: 'zero'")
ghpf_cli_test(format_drift_npy_shape EXIT 4 ARGS plan --map ${data}/open_4x6.npy --start-cell 0,0
  --goal-cell 5,3 --drift ${data}/open_4x6.npy STDERR "\\(ny, nx, 2\\)")
ghpf_cli_test(invalid_map_drift_nan EXIT 5 ARGS plan --map ${data}/open_4x6.npy --start-cell 0,0
  --goal-cell 5,3 --drift ${data}/nan.npy,${data}/open_4x6.npy STDERR "not finite")
ghpf_cli_test(problem_drift_uncovered EXIT 6 ARGS plan --map ${yaml} ${ok_ends} --drift
  ${gen}/drift_far.csv --path p.json ABSENT p.json STDERR "does not cover the map")
ghpf_cli_test(not_converged_drift EXIT 9 ARGS plan --map ${yaml} ${ok_ends} --drift vortex:ccw
  --drift-max-iter 1 --drift-out d.npy ABSENT d.npy d.npy.json
  STDERR "drift iteration did not converge: .* after 1 outer iterations")

# ---- sharper paths: --gamma ----------------------------------------------------------------------
ghpf_cli_test(gamma EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --gamma 4 --json JSON_KEYS risk)
ghpf_cli_test(usage_gamma_below_one EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --gamma 0.5
  STDERR "gamma must lie in \\[1, 16\\], got 0.5")
ghpf_cli_test(usage_gamma_nan EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --gamma nan
  STDERR "gamma must lie in \\[1, 16\\]")
ghpf_cli_test(usage_gamma_absurd EXIT 2 ARGS compare --map ${yaml} ${ok_ends} --gamma 100
  STDERR "gamma must lie in \\[1, 16\\], got 100")
ghpf_cli_test(usage_gamma_drift EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --gamma 2
  --drift uniform:0.1,0 STDERR "drift: gamma must be 1")
# Volumes take --gamma as maps do (one pipeline, issue 18); a gamma out of range is refused alike.
ghpf_cli_test(volume_gamma EXIT 0 ARGS plan --map ${box} ${box_ends} --gamma 2 --json
  STDOUT "\"reached_goal\":true")
ghpf_cli_test(usage_gamma_volume_range EXIT 2 ARGS plan --map ${box} ${box_ends} --gamma 20
  STDERR "--gamma: gamma must lie in")
ghpf_cli_test(bench3d_gamma EXIT 0 ARGS bench movingai3d ${box_bench} --gamma 2 --json
  STDOUT "\"planner\":\"ghpf\",\"problems\":4,\"successes\":3,")

# ---- ghpf simulate ---------------------------------------------------------------------------------
# ---- --objective risk: the screened field (potential/screened_potential.hpp) -----------------
ghpf_cli_test(objective_risk EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --objective risk --json
  JSON_KEYS risk STDOUT "screened-lse")
ghpf_cli_test(objective_risk_epsilon EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --objective risk
  --epsilon 2 STDOUT "risk")
# In a volume the plan solves the risk field too (docs/solver.md said it solved the harmonic one):
# the screened kernel reports itself and V is metres of risk, not the harmonic V(start) = 1.
ghpf_cli_test(volume_objective_risk EXIT 0 ARGS plan --map ${box} ${box_ends} --objective risk
  --json --potential v.npy JSON_KEYS risk STDOUT "\"solver\":\"screened-lse\""
  CREATES v.npy v.npy.json FILE_REGEX v.npy.json "risk potential v")
ghpf_cli_test(objective_risk_fitted EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --objective risk
  --risk-faces fitted --epsilon 1 --json JSON_KEYS risk STDOUT "screened-lse")
ghpf_cli_test(volume_objective_risk_fitted EXIT 0 ARGS plan --map ${box} ${box_ends}
  --objective risk --risk-faces fitted --epsilon 1 --json JSON_KEYS risk STDOUT "screened-lse")
ghpf_cli_test(objective_risk_fitted9 EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --objective risk
  --risk-faces fitted9 --epsilon 0.5 --json JSON_KEYS risk STDOUT "screened-lse")
ghpf_cli_test(usage_risk_fitted9_volume EXIT 2 ARGS plan --map ${box} ${box_ends}
  --objective risk --risk-faces fitted9 STDERR "2D only")
ghpf_cli_test(usage_risk_faces_harmonic EXIT 2 ARGS plan --map ${yaml} ${ok_ends}
  --risk-faces fitted STDERR "--risk-faces is the risk objective's")
ghpf_cli_test(usage_risk_faces_value EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --objective risk
  --risk-faces exact STDERR "--risk-faces")
# Best of the fan (--fan K): plan, compare and bench take it; drift and the session refuse it.
ghpf_cli_test(fan EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --fan 16 --json
  STDOUT "\"status\":\"reached" JSON_KEYS risk)
ghpf_cli_test(fan_volume EXIT 0 ARGS plan --map ${box} ${box_ends} --fan 8 --quiet)
ghpf_cli_test(fan_compare EXIT 0 ARGS compare --map ${yaml} ${ok_ends} --fan 8 STDOUT "ghpf")
ghpf_cli_test(usage_fan_range EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --fan 2000 STDERR "--fan")
ghpf_cli_test(usage_fan_drift EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --fan 4
  --drift uniform:0.1,0 STDERR "--fan: the drift planner traces the start's streamline")
ghpf_cli_test(usage_fan_session EXIT 2 ARGS bench replan --map ${yaml} ${ok_ends} --fan 4
  STDERR "fan must be 0")
# Commands whose planners are 2D say so for a volume (they blamed its X,Y,Z start, or the
# .3dmap extension).
ghpf_cli_test(usage_compare_volume EXIT 2 ARGS compare --map ${box} ${box_ends}
  STDERR "compare: '.*box.3dmap' is a volume; compare takes 2D maps")
ghpf_cli_test(usage_bench_replan_volume EXIT 2 ARGS bench replan --map ${box} ${box_ends}
  STDERR "bench replan: '.*box.3dmap' is a volume")
# The risk objective in a volume is the screened field, not eq. (10) (it was silently eq. 10).
ghpf_cli_test(objective_risk_volume EXIT 0 ARGS plan --map ${box} ${box_ends} --objective risk
  --json --potential v.npy STDOUT "\"objective\":\"risk\""
  CREATES v.npy v.npy.json FILE_REGEX v.npy.json "risk potential v")
ghpf_cli_test(objective_risk_compare EXIT 0 ARGS compare --map ${yaml} ${ok_ends} --objective risk
  STDOUT "least_risk +[0-9.]+ ")
ghpf_cli_test(objective_risk_simulate EXIT 0 ARGS simulate --map ${yaml} ${ok_ends} --trials 3
  --kick-size 0.1 --kick-rate 1 --objective risk STDOUT "policy +[01]\\.[0-9]+")
ghpf_cli_test(usage_objective_unknown EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --objective fast
  STDERR "--objective")
ghpf_cli_test(usage_objective_risk_gamma EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --objective risk
  --gamma 2 STDERR "gamma must stay 1")
ghpf_cli_test(usage_objective_risk_drift EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --objective risk
  --drift uniform:0.1,0 STDERR "drift: the drift planner solves eq. 16")
ghpf_cli_test(usage_objective_risk_setting EXIT 2 ARGS plan --map ${yaml} --goal 0.75,-0.35
  --objective risk --setting biharmonic STDERR "risk objective")
ghpf_cli_test(usage_epsilon_harmonic EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --epsilon 3
  STDERR "--epsilon is the risk objective's")

ghpf_cli_test(simulate_table EXIT 0 ARGS simulate --map ${yaml} ${ok_ends} --trials 5
  --kick-size 0.1 --kick-rate 1 STDOUT "policy +[01]\\.[0-9]+")
# simulate in a volume: kicks over the sphere, a 3D drift, the four-panel picture.
ghpf_cli_test(simulate_volume EXIT 0 ARGS simulate --map ${box} ${box_ends} --trials 4
  --kick-size 0.3 --kick-rate 0.5 --drift uniform:0.05,0,0.02 --json --png sim.png --png-trials 2
  STDOUT "\"start\":.1.5,1.5,1.5.,\"goal\":.10.5,8.5,6.5.,.*\"drift\":\"uniform"
  CREATES sim.png MAGIC sim.png 89504e47 JSON_KEYS success_rate.policy success_rate.ghpf-track)
ghpf_cli_test(simulate_volume_table EXIT 0 ARGS simulate --map ${box} ${box_ends} --trials 2
  STDOUT "^ghpf simulate: .*box.3dmap \\(12 x 10 x 8 voxels, 1 m\\), 2 trials")
ghpf_cli_test(usage_simulate_volume_astar EXIT 2 ARGS simulate --map ${box} ${box_ends} --astar
  STDERR "--astar: A\\* is a map baseline")
ghpf_cli_test(simulate_json EXIT 0 ARGS simulate --map ${yaml} ${ok_ends} --trials 4
  --kick-size 0.1 --kick-rate 2 --kick-per second --astar --drift uniform:0.02,0 --json
  --png sim.png --png-trials 2
  STDOUT "^{[^\n]*}\n$" CREATES sim.png MAGIC sim.png 89504e47
  JSON_KEYS schema success_rate.policy success_rate.ghpf-track success_rate.ghpf-open-loop
            success_rate.astar-track success_rate.astar-open-loop
            agents.0.mean_deviation_m agents.1.outcomes.collision agents.2.name drift outputs.png)
ghpf_cli_test(simulate_usage_trials EXIT 2 ARGS simulate --map ${yaml} ${ok_ends} --trials 0
  STDERR "--trials")
ghpf_cli_test(simulate_usage_kick_per EXIT 2 ARGS simulate --map ${yaml} ${ok_ends}
  --kick-per hour STDERR "--kick-per")
ghpf_cli_test(simulate_usage_dt EXIT 2 ARGS simulate --map ${yaml} ${ok_ends} --dt 1
  STDERR "more than a cell")
ghpf_cli_test(simulate_usage_png EXIT 2 ARGS simulate --map ${yaml} ${ok_ends} --png x.jpg
  STDERR "--png" ABSENT x.jpg)
ghpf_cli_test(simulate_start_forbidden EXIT 6 ARGS simulate --map ${data}/wall_gap.map
  --start-cell 10,2 --goal-cell 17,2 STDERR "forbidden")
ghpf_cli_test(simulate_no_path EXIT 7 ARGS simulate --map ${data}/two_rooms.map
  --start-cell 2,2 --goal-cell 17,2 --json ALLOW_STDOUT STDERR "no path")

include(${CMAKE_CURRENT_SOURCE_DIR}/settings.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/reliability.cmake)
