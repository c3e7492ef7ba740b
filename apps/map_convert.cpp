// SPDX-License-Identifier: Apache-2.0
// `ghpf map convert`: an occupancy grid, a nav2 costmap or any map to P in another format.
#include "map_options.hpp"
#include "map_tool.hpp"

namespace ghpf::cli {
namespace {

class ConvertTool final : public MapTool {
 public:
  explicit ConvertTool(CLI::App& map)
      : MapTool(map, "convert",
                "Occupancy grid, nav2 costmap or P map -> P (.npy, nav2 .yaml, .pgm/.png)") {
    command_->add_option("--map", map_, "Input: nav2 .yaml, .npy, .pgm/.png, MovingAI .map")
        ->required()
        ->type_name("MAP");
    add_layer_options(command_, input_);
    add_output_options(command_, output_);
  }

  void run() const override {
    check_map_output(output_.out, {map_});
    write_map(output_, load_layer(map_, input_), "convert");
  }

 private:
  std::string map_;
  LayerInput input_;
  MapOutput output_;
};

}  // namespace

std::unique_ptr<MapTool> make_convert_tool(CLI::App& map) {
  return std::make_unique<ConvertTool>(map);
}

}  // namespace ghpf::cli
