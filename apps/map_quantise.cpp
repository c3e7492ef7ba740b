// SPDX-License-Identifier: Apache-2.0
// `ghpf map quantise`: P to a binary free/forbidden map (paper Fig. 8).
#include <string>

#include "ghpf/maptools/quantise.hpp"
#include "map_options.hpp"
#include "map_tool.hpp"

namespace ghpf::cli {
namespace {

class QuantiseTool final : public MapTool {
 public:
  explicit QuantiseTool(CLI::App& map)
      : MapTool(map, "quantise", "Binary quantisation: P >= threshold -> 1, else 0") {
    command_->add_option("--map", map_, "Input map")->required()->type_name("MAP");
    command_->add_option("--threshold", threshold_, "Cells with P >= T become free (1)")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str()
        ->type_name("T");
    add_layer_options(command_, input_);
    add_output_options(command_, output_);
  }

  void run() const override {
    check_map_output(output_.out, {map_});
    write_map(output_, maptools::binary_quantise(load_layer(map_, input_), threshold_), "quantise");
  }

 private:
  std::string map_;
  double threshold_ = 0.5;
  LayerInput input_;
  MapOutput output_;
};

}  // namespace

std::unique_ptr<MapTool> make_quantise_tool(CLI::App& map) {
  return std::make_unique<QuantiseTool>(map);
}

}  // namespace ghpf::cli
