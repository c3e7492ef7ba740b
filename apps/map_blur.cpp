// SPDX-License-Identifier: Apache-2.0
// `ghpf map blur`: spatial ambiguity and aging (paper Fig. 1) as a Gaussian blur in metres.
#include <string>

#include "ghpf/maptools/blur.hpp"
#include "map_options.hpp"
#include "map_tool.hpp"

namespace ghpf::cli {
namespace {

class BlurTool final : public MapTool {
 public:
  explicit BlurTool(CLI::App& map)
      : MapTool(map, "blur",
                "Gaussian blur of P in metres (mirrored edges, unknown cells left out)") {
    command_->add_option("--map", map_, "Input map")->required()->type_name("MAP");
    command_->add_option("--sigma", sigma_, "Standard deviation of the blur, metres")
        ->required()
        ->check(kPositiveNumber)
        ->type_name("M");
    command_
        ->add_option("--times", times_,
                     "Apply it N times (aging: N blurs of sigma = one of sigma * sqrt(N))")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str()
        ->type_name("N");
    add_layer_options(command_, input_);
    add_output_options(command_, output_);
  }

  void run() const override {
    check_map_output(output_.out, {map_});
    maptools::Layer layer = load_layer(map_, input_);
    for (int k = 0; k < times_; ++k) layer = maptools::gaussian_blur(layer, sigma_);
    write_map(output_, layer, "blur");
  }

 private:
  std::string map_;
  double sigma_ = 0.0;
  int times_ = 1;
  LayerInput input_;
  MapOutput output_;
};

}  // namespace

std::unique_ptr<MapTool> make_blur_tool(CLI::App& map) {
  return std::make_unique<BlurTool>(map);
}

}  // namespace ghpf::cli
