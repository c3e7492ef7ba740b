// SPDX-License-Identifier: Apache-2.0
// `ghpf map noise`: a white-noise P map from a seed (paper Fig. 17).
#include <cstdint>
#include <string>

#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/limits.hpp"
#include "ghpf/maptools/noise.hpp"
#include "map_options.hpp"
#include "map_tool.hpp"

namespace ghpf::cli {
namespace {

class NoiseTool final : public MapTool {
 public:
  explicit NoiseTool(CLI::App& map)
      : MapTool(map, "noise", "White noise: independent P per cell, uniform on (low, high)") {
    command_->add_option("--size", size_, "Columns and rows")->required()->type_name("NX,NY");
    command_->add_option("--resolution", resolution_, "Metres per cell")
        ->check(kPositiveNumber)
        ->capture_default_str()
        ->type_name("R");
    command_->add_option("--origin", origin_, "Lower-left corner of cell (0,0), metres")
        ->type_name("X,Y");
    command_->add_option("--seed", seed_, "Seed of the generator (std::mt19937_64)")
        ->capture_default_str();
    command_->add_option("--low", low_, "Smallest P")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    command_->add_option("--high", high_, "Largest P")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    add_output_options(command_, output_);
  }

  void run() const override {
    const CellIndex size = parse_cell(size_, "--size");
    if (size.i < 1 || size.j < 1) {
      throw Error(ErrorCode::kUsage,
                  "--size: need at least one column and one row, got '" + size_ + "'");
    }
    check_grid_size(size.i, size.j, "--size");
    check_map_output(output_.out, {});
    GridGeometry g{size.i, size.j, resolution_, {}};
    if (!origin_.empty()) g.origin = parse_point(origin_, "--origin");
    write_map(output_, maptools::white_noise(g, seed_, low_, high_), "noise");
  }

 private:
  std::string size_;
  double resolution_ = 1.0;
  std::string origin_;
  std::uint64_t seed_ = 1;
  double low_ = 0.0;
  double high_ = 1.0;
  MapOutput output_;
};

}  // namespace

std::unique_ptr<MapTool> make_noise_tool(CLI::App& map) {
  return std::make_unique<NoiseTool>(map);
}

}  // namespace ghpf::cli
