// SPDX-License-Identifier: Apache-2.0
// `ghpf map show`: a picture of a P map (bright = fit), optionally with paths over it.
#include <iostream>
#include <string>
#include <vector>

#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/io/path_io.hpp"
#include "ghpf/maptools/layer.hpp"
#include "ghpf/render/plan_picture.hpp"
#include "map_options.hpp"
#include "map_tool.hpp"

namespace ghpf::cli {
namespace {

class ShowTool final : public MapTool {
 public:
  explicit ShowTool(CLI::App& map)
      : MapTool(map, "show", "Picture of a map: P as grey (white = 1), paths on top") {
    command_->add_option("--map", map_, "Input map")->required()->type_name("MAP");
    command_->add_option("--path", paths_, "Paths to draw (.json or .csv; repeat)")
        ->type_name("FILE");
    command_->add_option("--png", png_, "The picture")->required()->type_name("PIC.png");
    command_->add_option("--png-size", png_size_, "Longest side of the picture, pixels")
        ->check(CLI::Range(16, 8192))
        ->capture_default_str()
        ->type_name("PX");
    command_->add_option("--unknown", unknown_, "Grey (P) drawn for unknown cells")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str()
        ->type_name("P");
    add_layer_options(command_, input_);
  }

  void run() const override {
    check_output_file(png_, "--png", {".png"});
    std::vector<std::string> inputs = paths_;
    inputs.push_back(map_);
    check_map_output(png_, inputs, "--png");
    const FitnessMap p = maptools::fill_unknown(load_layer(map_, input_), unknown_, map_);
    render::PlanScene scene;
    scene.fitness = &p;
    for (const std::string& file : paths_) {
      scene.paths.push_back(io::read_path(file));
      scene.starts.push_back(scene.paths.back().front());
      scene.goals.push_back(scene.paths.back().back());
    }
    render::PictureOptions options;
    options.max_side_px = png_size_;
    options.arrows = false;
    io::write_png(png_, render::draw_plan(scene, options));
    std::cout << "ghpf map show: wrote " << png_ << '\n';
  }

 private:
  std::string map_;
  std::vector<std::string> paths_;
  std::string png_;
  int png_size_ = 1024;
  double unknown_ = 0.5;
  LayerInput input_;
};

}  // namespace

std::unique_ptr<MapTool> make_show_tool(CLI::App& map) {
  return std::make_unique<ShowTool>(map);
}

}  // namespace ghpf::cli
