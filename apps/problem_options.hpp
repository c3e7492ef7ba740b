// SPDX-License-Identifier: Apache-2.0
// The map, start/goal and solver options that `ghpf plan` and `ghpf compare` share, and the
// loading of the problem they describe (docs/cli.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "file_guard.hpp"
#include "ghpf/io/map_loader.hpp"
#include "ghpf/io/volume_loader.hpp"
#include "ghpf/plan/planner.hpp"

namespace ghpf::cli {

/// CLI11's PositiveNumber reports "not in range 0 to 1.79769e+308"; this says it plainly.
extern const CLI::Validator kPositive;

/// --map, --map-format, --resolution, --origin, --unknown; --start, --goal, their -cell forms,
/// --scen, --scen-index. Empty strings are options not given.
struct ProblemArgs {
  std::string map;
  std::string map_format = "auto";  ///< auto, nav2, image, movingai, npy
  double resolution = 0.0;          ///< 0 = not given (the validator refuses 0 from the user)
  std::string origin;
  double unknown_fitness = 0.5;

  std::string start, start_cell, goal, goal_cell;
  std::string scen;
  int scen_index = 0;
};

/// --gamma, --floor, --solver, --tol, --max-iter, --objective, --epsilon, --risk-faces, --fan.
struct SolverArgs {
  double gamma = 1.0;
  double floor = 0.0;
  std::string solver = "mg";
  double tolerance = 1e-10;
  int max_iterations = 0;
  std::string objective = "harmonic";  ///< harmonic (eq. 10) or risk (screened, low risk)
  double epsilon = 0.0;             ///< the risk objective's screening length, cells; 0 = default
  std::string risk_faces = "mean";  ///< the risk objective's faces: mean or fitted
  int fan = 0;  ///< --fan: streamlines a cell around the start, the least risk kept
};

/// `volumes`: also offer the 3D map kinds (movingai3d, vtk) that `ghpf plan` takes.
void add_map_options(CLI::App& command, ProblemArgs& args, bool volumes = false);
void add_problem_options(CLI::App& command, ProblemArgs& args);
void add_solver_options(CLI::App& command, SolverArgs& args);

/// The map load options of the command line; Error(kUsage) for a bad --origin.
io::MapLoadOptions map_load_options(const ProblemArgs& args);

/// Checks what can be checked before loading anything (start/goal given and well-formed);
/// `command` names the subcommand in messages; `start_optional`: a start-free setting, where
/// only the goal is required. Error(kUsage).
void check_problem_args(const ProblemArgs& args, std::string_view command,
                        bool start_optional = false);

/// The files these options read (the map with its image or sidecar, the scenario), for
/// check_no_overwrite.
std::vector<NamedFile> problem_input_files(const ProblemArgs& args);

/// A start or goal as the user will want to see it: the world point and its cell (voxel).
template <int D>
struct BasicEndpoint {
  Vec<D> point{};  ///< metres
  Index<D> cell{};
};
using Endpoint = BasicEndpoint<2>;
using VolumeEndpoint = BasicEndpoint<3>;

/// What a map file loads as: a 2D map or a volume.
template <int D>
using LoadedGrid = std::conditional_t<D == 2, io::LoadedMap, io::LoadedVolume>;

/// A MovingAI scenario's problem: its index and its published optimal length (metres).
struct ScenarioProblem {
  int index = 0;
  double optimal_length = 0.0;
};

/// The loaded map or volume with the start and goal placed on it.
template <int D>
struct BasicLoadedProblem {
  LoadedGrid<D> map;
  BasicEndpoint<D> start;
  BasicEndpoint<D> goal;
  bool has_start = true;  ///< false: start_optional and none given (`start` is then unset)
  std::optional<ScenarioProblem> scenario;  ///< with --scen
  double load_seconds = 0.0;
};
using LoadedProblem = BasicLoadedProblem<2>;
using LoadedVolumeProblem = BasicLoadedProblem<3>;

/// Loads the map and places start and goal (from the options or the scenario). Errors: those of
/// load_map, Error(kUsage) for overrides that do not apply or a bad --scen-index,
/// Error(kInvalidProblem) for ends outside the map or a scenario for another map size.
LoadedProblem load_problem(const ProblemArgs& args, bool start_optional = false);

/// check_problem_args for a volume: ends are X,Y,Z metres or I,J,K voxels, or a .3dscen.
void check_volume_problem_args(const ProblemArgs& args, bool start_optional = false);

/// load_problem for a volume (.3dmap, VTK, a 3-D .npy): the same errors, in voxels.
LoadedVolumeProblem load_volume_problem(const ProblemArgs& args, bool start_optional = false);

/// The GHPF plan options of the solver flags.
PlanOptions plan_options(const SolverArgs& args);

}  // namespace ghpf::cli
