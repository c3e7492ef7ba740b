// SPDX-License-Identifier: Apache-2.0
#include "ghpf/error.hpp"
#include "map_tool.hpp"

namespace ghpf::cli {

MapTool::MapTool(CLI::App& map, const char* name, const char* description)
    : command_(map.add_subcommand(name, description)) {
  command_->footer("Conventions and the exact mappings: docs/maptools.md; exit codes: docs/cli.md");
}

MapCommand::MapCommand(CLI::App& app) {
  command_ = app.add_subcommand("map", "Make and transform P maps (ghpf map TOOL --help)");
  command_->require_subcommand(1);
  tools_.push_back(make_convert_tool(*command_));
  tools_.push_back(make_blur_tool(*command_));
  tools_.push_back(make_combine_tool(*command_));
  tools_.push_back(make_terrain_tool(*command_));
  tools_.push_back(make_quantise_tool(*command_));
  tools_.push_back(make_noise_tool(*command_));
  tools_.push_back(make_risk_tool(*command_));
  tools_.push_back(make_show_tool(*command_));
}

int MapCommand::run() const {
  for (const auto& tool : tools_) {
    if (tool->selected()) {
      tool->run();
      return 0;
    }
  }
  throw Error(ErrorCode::kInternal, "map: no tool ran");
}

}  // namespace ghpf::cli
