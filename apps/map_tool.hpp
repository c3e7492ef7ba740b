// SPDX-License-Identifier: Apache-2.0
// `ghpf map TOOL`: the map tools (docs/cli.md, docs/maptools.md). One class per tool, each in
// its own map_<tool>.cpp; they share the input and output options of map_options.hpp.
#pragma once

#include <memory>
#include <vector>

#include <CLI/CLI.hpp>

namespace ghpf::cli {

/// One `ghpf map` tool: registers its options on construction, runs once parsed.
class MapTool {
 public:
  virtual ~MapTool() = default;
  bool selected() const { return command_->parsed(); }
  /// Does the work and prints the summary; throws ghpf::Error on failure.
  virtual void run() const = 0;

 protected:
  MapTool(CLI::App& map, const char* name, const char* description);
  CLI::App* command_ = nullptr;
};

std::unique_ptr<MapTool> make_convert_tool(CLI::App& map);
std::unique_ptr<MapTool> make_blur_tool(CLI::App& map);
std::unique_ptr<MapTool> make_combine_tool(CLI::App& map);
std::unique_ptr<MapTool> make_terrain_tool(CLI::App& map);
std::unique_ptr<MapTool> make_quantise_tool(CLI::App& map);
std::unique_ptr<MapTool> make_noise_tool(CLI::App& map);
std::unique_ptr<MapTool> make_risk_tool(CLI::App& map);
std::unique_ptr<MapTool> make_show_tool(CLI::App& map);

/// Registers `map` and its tools on the top-level app.
class MapCommand {
 public:
  explicit MapCommand(CLI::App& app);
  bool selected() const { return command_->parsed(); }
  /// Runs the selected tool; returns 0 or throws ghpf::Error.
  int run() const;

 private:
  CLI::App* command_ = nullptr;
  std::vector<std::unique_ptr<MapTool>> tools_;
};

}  // namespace ghpf::cli
