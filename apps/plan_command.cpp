// SPDX-License-Identifier: Apache-2.0
#include "plan_command.hpp"

#include <utility>

#include "ghpf/io/volume_loader.hpp"
#include "ghpf/potential/hpf_setting.hpp"
#include "plan_distributed.hpp"
#include "plan_pipeline.hpp"

namespace ghpf::cli {

// ---- the command line ---------------------------------------------------------------------

PlanCommand::PlanCommand(CLI::App& app) {
  command_ = app.add_subcommand("plan", "Plan a path on a map with the gamma-harmonic potential");
  command_->footer("Exit codes and output formats: docs/cli.md");
  add_map_options(*command_, args_, /*volumes=*/true);
  add_problem_options(*command_, args_);
  add_solver_options(*command_, args_);
  add_output_options();
  add_drift_options(*command_, args_.drift);
  add_setting_options();
}

void PlanCommand::add_setting_options() {
  command_
      ->add_option("--setting", args_.setting,
                   "HPF setting (Fig. 7): neumann (eq. 10, needs a start), neumann-inflow, "
                   "dirichlet, biharmonic (start-free: --start optional)")
      ->check(CLI::IsMember(hpf_setting_names()))
      ->capture_default_str()
      ->type_name("NAME");
  auto* starts =
      command_
          ->add_option("--starts", args_.starts_file,
                       "Many starts, one solve: a file of x,y lines in metres (x,y,z in a "
                       "volume; start-free settings)")
          ->type_name("FILE");
  for (const char* name : {"--start", "--start-cell", "--scen"}) starts->excludes(name);
}

void PlanCommand::add_output_options() {
  auto* path = command_->add_option("--path", args_.path_file, "Write the path (.json or .csv)")
                   ->type_name("OUT");
  command_->add_option("--frame-id", args_.frame_id, "header.frame_id of the path JSON")
      ->capture_default_str()
      ->needs(path);
  command_->add_option("--potential", args_.potential_file, "Write V as .npy + .npy.json")
      ->type_name("V.npy");
  command_->add_option("--policy", args_.policy_file, "Write u = -grad V as .npy + .npy.json")
      ->type_name("U.npy");
  auto* png = command_->add_option("--png", args_.png_file, "Write a picture of the plan")
                  ->type_name("PIC.png");
  command_->add_option("--png-size", args_.png_size, "Longest side of the picture, pixels")
      ->check(CLI::Range(16, 16384))
      ->capture_default_str()
      ->type_name("PX")
      ->needs(png);
  command_->add_flag("--no-arrows", args_.no_arrows, "No policy arrows in the picture")->needs(png);
  command_->add_option("--contours", args_.contours, "Iso-V lines in the picture; 0 = none")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str()
      ->type_name("N")
      ->needs(png);
  command_->add_flag("--json", args_.json, "Print the summary as one JSON object");
  command_->add_flag("--quiet", args_.quiet, "Print no summary line (errors still go to stderr)");
  command_->add_flag("--progress", args_.progress,
                     "Solver progress on stderr (a line on a terminal, else JSON lines)");
}

// ---- the run --------------------------------------------------------------------------------

int PlanCommand::run(std::stop_token stop) const {
  // Under mpirun with several ranks: the distributed pipeline; one process is unchanged.
  if (launched_as_ranks()) return run_plan_distributed(args_);
  // Volumes (.3dmap, .vtk, a 3-D .npy) take the same options in three dimensions.
  if (io::is_volume_map(args_.map, args_.map_format)) return run_plan<3>(args_, std::move(stop));
  return run_plan<2>(args_, std::move(stop));
}

}  // namespace ghpf::cli
