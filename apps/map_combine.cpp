// SPDX-License-Identifier: Apache-2.0
// `ghpf map combine`: the product of independent layers of P.
#include <string>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/maptools/combine.hpp"
#include "map_options.hpp"
#include "map_tool.hpp"

namespace ghpf::cli {
namespace {

class CombineTool final : public MapTool {
 public:
  explicit CombineTool(CLI::App& map)
      : MapTool(map, "combine", "Product of P layers on the same grid (independent causes)") {
    command_->add_option("--map", maps_, "Input layers (two or more, repeat --map)")
        ->required()
        ->expected(1, -1)
        ->type_name("MAP");
    add_layer_options(command_, input_);
    add_output_options(command_, output_);
  }

  void run() const override {
    if (maps_.size() < 2) {
      throw Error(ErrorCode::kUsage, "combine: give two or more layers (--map A --map B ...)");
    }
    check_map_output(output_.out, maps_);
    std::vector<maptools::Layer> layers;
    for (const std::string& file : maps_) layers.push_back(load_layer(file, input_));
    write_map(output_, maptools::product(layers, maps_), "combine");
  }

 private:
  std::vector<std::string> maps_;
  LayerInput input_;
  MapOutput output_;
};

}  // namespace

std::unique_ptr<MapTool> make_combine_tool(CLI::App& map) {
  return std::make_unique<CombineTool>(map);
}

}  // namespace ghpf::cli
