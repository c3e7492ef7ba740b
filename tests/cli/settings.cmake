# SPDX-License-Identifier: Apache-2.0
# `ghpf plan --setting` and `--starts` (docs/settings.md, docs/cli.md): every setting through the
# command line, many starts, and the bad inputs with their exit codes. Included by
# CMakeLists.txt, whose ghpf_cli_test, ${yaml} (the wall with a gap, goal east of it) and
# ${gen} it uses.

set(goal_only --goal 0.75,-0.35)
file(WRITE ${gen}/starts.txt "# three starts west of the wall\nx,y\n-0.75,-0.35\n -0.5 , 0.4\n\n-0.95,-0.55\n")
file(WRITE ${gen}/starts_bad.txt "x,y\n-0.75,-0.35\n0.5;0.2\n")
file(WRITE ${gen}/starts_empty.txt "# nothing\n\nx,y\n")
file(WRITE ${gen}/starts_outside.txt "-0.75,-0.35\n5,5\n")
file(WRITE ${gen}/starts_wall.txt "-0.75,-0.35\n0.05,-0.35\n")

# ---- 0: each setting, with and without a start -------------------------------------------------
ghpf_cli_test(setting_neumann_default EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --json
  STDOUT "\"setting\":\"neumann\"" JSON_KEYS length_m start.cell)
foreach(setting neumann-inflow dirichlet biharmonic)
  ghpf_cli_test(setting_${setting} EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --setting ${setting}
    --json --path p.json CREATES p.json FILE_JSON p.json schema p.json poses.0.pose.position.x
    STDOUT "\"setting\":\"${setting}\"[^\n]*\"reached_goal\":true"
    JSON_KEYS length_m risk min_fitness iterations relative_residual start.cell goal.cell
              starts.0.length_m starts.0.reached_goal outputs.path)
  ghpf_cli_test(setting_${setting}_no_start EXIT 0
    ARGS plan --map ${yaml} ${goal_only} --setting ${setting} --potential V.npy --policy U.npy
    CREATES V.npy V.npy.json U.npy U.npy.json FILE_REGEX V.npy.json "${setting} setting"
    STDOUT "^ghpf: ${setting}, no start: the field and the policy only, [0-9]+ iterations")
endforeach()
ghpf_cli_test(setting_summary_line EXIT 0 ARGS plan --map ${yaml} ${ok_ends} --setting dirichlet
  STDOUT "^ghpf: dirichlet, path [0-9.]+ m, risk [0-9.]+ m, min P [0-9.]+, [0-9]+ iterations \\(mg\\), residual [-+.e0-9]+, [0-9]+ cells excluded, solve [0-9.]+ s, trace [0-9.]+ s, total [0-9.]+ s\n$")
ghpf_cli_test(setting_png EXIT 0 ARGS plan --map ${yaml} ${goal_only} --setting biharmonic
  --png s.png --png-size 160 CREATES s.png MAGIC s.png 89504e470d0a1a0a)

# ---- 0: many starts, one solve --------------------------------------------------------------------
ghpf_cli_test(starts_json EXIT 0
  ARGS plan --map ${yaml} ${goal_only} --setting dirichlet --starts ${gen}/starts.txt --json
       --path paths.json --png all.png --png-size 160
  CREATES paths.json all.png
  STDOUT "\"starts\":.{\"index\":0,[^\n]*\"line\":3,[^\n]*{\"index\":2,[^\n]*\"line\":6"
  JSON_KEYS starts.0.length_m starts.0.risk starts.1.reached_goal starts.2.min_fitness
            starts.2.line solver outputs.paths
  FILE_JSON paths.json schema paths.json header.frame_id paths.json paths.2.path.poses.0.pose.position.x
            paths.json paths.1.line paths.json paths.0.reached_goal
  FILE_REGEX paths.json "ghpf.paths/1")
ghpf_cli_test(starts_risk EXIT 0
  ARGS plan --map ${yaml} ${goal_only} --objective risk --starts ${gen}/starts.txt --json
  JSON_KEYS starts.0.risk starts.1.reached_goal solver STDOUT "screened-lse")
ghpf_cli_test(starts_csv EXIT 0
  ARGS plan --map ${yaml} ${goal_only} --setting neumann-inflow --starts ${gen}/starts.txt
       --path paths.csv
  CREATES paths.csv FILE_REGEX paths.csv "^path,x,y$" paths.csv "^0,-0.75,-0.35" paths.csv "^2,-0.95"
  STDOUT "^ghpf: neumann-inflow, 3 paths, 3 reached the goal, mean length [0-9.]+ m, mean risk")
ghpf_cli_test(starts_biharmonic EXIT 0
  ARGS plan --map ${yaml} ${goal_only} --setting biharmonic --starts ${gen}/starts.txt --quiet
  STDOUT "^$")

# ---- bad inputs -------------------------------------------------------------------------------------
ghpf_cli_test(usage_setting_unknown EXIT 2 ARGS plan --map ${yaml} ${ok_ends} --setting laplace
  STDERR "--setting")
ghpf_cli_test(usage_setting_neumann_needs_start EXIT 2 ARGS plan --map ${yaml} ${goal_only}
  STDERR "give --start X,Y")
ghpf_cli_test(usage_starts_neumann EXIT 2
  ARGS plan --map ${yaml} ${goal_only} --starts ${gen}/starts.txt
  STDERR "--starts: the neumann setting's source is the start")
ghpf_cli_test(usage_starts_and_start EXIT 2
  ARGS plan --map ${yaml} ${ok_ends} --setting dirichlet --starts ${gen}/starts.txt STDERR "excludes")
ghpf_cli_test(usage_setting_path_without_start EXIT 2
  ARGS plan --map ${yaml} ${goal_only} --setting dirichlet --path p.json
  STDERR "--path: the dirichlet setting traces a path only from a start" ABSENT p.json)
ghpf_cli_test(usage_setting_drift EXIT 2
  ARGS plan --map ${yaml} ${ok_ends} --setting dirichlet --drift uniform:1,0 STDERR "--drift")
ghpf_cli_test(usage_biharmonic_solver EXIT 2
  ARGS plan --map ${yaml} ${ok_ends} --setting biharmonic --solver cg STDERR "biharmonic.*'cg'")
# Volumes take the second-order settings (issue 18); the biharmonic one is 2D (kUsage from the
# library), --starts reads 2D lines.
ghpf_cli_test(volume_setting_dirichlet EXIT 0
  ARGS plan --map ${gen}/box.3dmap --start-cell 1,1,1 --goal-cell 10,8,6 --setting dirichlet
  --json --potential v.npy STDOUT "\"setting\":\"dirichlet\",.*\"reached_goal\":true"
  CREATES v.npy v.npy.json FILE_REGEX v.npy.json "dirichlet setting")
ghpf_cli_test(volume_setting_inflow EXIT 0
  ARGS plan --map ${gen}/box.3dmap --start-cell 1,1,1 --goal-cell 10,8,6 --setting neumann-inflow
  --json STDOUT "\"setting\":\"neumann-inflow\"")
ghpf_cli_test(usage_setting_volume_biharmonic EXIT 2
  ARGS plan --map ${gen}/box.3dmap --start-cell 1,1,1 --goal-cell 10,8,6 --setting biharmonic
  STDERR "biharmonic setting plans on 2D maps only")
# Many starts in a volume: x,y,z lines, one solve, a path from each (paths.json, the starts in
# the summary with their z and voxel, the picture with every path).
file(WRITE ${gen}/starts3d.txt "x,y,z\n1.5,1.5,1.5\n# a second start\n2.5,7.5,5.5\n")
file(WRITE ${gen}/starts3d_flat.txt "1.5,1.5,1.5\n2.5,7.5\n")
ghpf_cli_test(volume_starts_dirichlet EXIT 0
  ARGS plan --map ${gen}/box.3dmap --starts ${gen}/starts3d.txt --goal-cell 10,8,6
  --setting dirichlet --json --path p.json --png pic.png
  STDOUT "\"starts\":.{\"index\":0,\"x\":1.5,\"y\":1.5,\"z\":1.5,\"cell\":.1,1,1.,\"line\":2,\"status\":\"reached\".*\"index\":1,.*\"line\":4,.*\"reached_goal\":true"
  CREATES p.json pic.png FILE_REGEX p.json "\"schema\":\"ghpf.paths/1\"" p.json "\"index\":1,\"start\":{\"x\":2.5,\"y\":7.5,\"z\":5.5},\"line\":4")
ghpf_cli_test(volume_starts_csv EXIT 0
  ARGS plan --map ${gen}/box.3dmap --starts ${gen}/starts3d.txt --goal-cell 10,8,6
  --setting neumann-inflow --quiet --path p.csv
  CREATES p.csv FILE_REGEX p.csv "^path,x,y,z$" p.csv "^0,1.5,1.5,1.5$" p.csv "^1,2.5,7.5,5.5$")
ghpf_cli_test(format_starts_volume_2d_line EXIT 4
  ARGS plan --map ${gen}/box.3dmap --starts ${gen}/starts3d_flat.txt --goal-cell 10,8,6
  --setting dirichlet STDERR "line 2: expected 'x,y,z' in metres, got '2.5,7.5'")
ghpf_cli_test(usage_starts_volume_neumann EXIT 2
  ARGS plan --map ${gen}/box.3dmap --starts ${gen}/starts3d.txt --goal-cell 10,8,6
  STDERR "--starts: the neumann setting's source is the start")
ghpf_cli_test(format_starts_bad_line EXIT 4
  ARGS plan --map ${yaml} ${goal_only} --setting dirichlet --starts ${gen}/starts_bad.txt --path p.json
  STDERR "starts_bad.txt line 3: expected 'x,y' in metres, got '0.5;0.2'$" ABSENT p.json)
ghpf_cli_test(format_starts_empty EXIT 4
  ARGS plan --map ${yaml} ${goal_only} --setting dirichlet --starts ${gen}/starts_empty.txt
  STDERR "no start in the file")
ghpf_cli_test(io_starts_missing EXIT 3
  ARGS plan --map ${yaml} ${goal_only} --setting dirichlet --starts ${gen}/not_there.txt)
ghpf_cli_test(invalid_problem_starts_outside EXIT 6
  ARGS plan --map ${yaml} ${goal_only} --setting dirichlet --starts ${gen}/starts_outside.txt
       --path p.json
  STDERR "starts_outside.txt line 2: start \\(5, 5\\) m is outside the map" ABSENT p.json)
ghpf_cli_test(invalid_problem_starts_forbidden EXIT 6
  ARGS plan --map ${yaml} ${goal_only} --setting neumann-inflow --starts ${gen}/starts_wall.txt
  STDERR "starts_wall.txt line 2: start \\(0.05, -0.35\\) m, cell \\(10, 2\\), is forbidden")
ghpf_cli_test(no_path_setting_start_sealed EXIT 7
  ARGS plan --map ${data}/two_rooms.map --start-cell 2,2 --goal-cell 17,2 --setting dirichlet
  STDERR "not connected to the goal")
