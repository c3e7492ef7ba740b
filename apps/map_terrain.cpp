// SPDX-License-Identifier: Apache-2.0
// `ghpf map terrain`: elevation model -> slope -> P for a ground vehicle (docs/maptools.md).
// This is the one implementation; maps/jacksboro is made with it (maps/README.md).
#include <optional>
#include <sstream>
#include <string>

#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/dem.hpp"
#include "ghpf/maptools/terrain.hpp"
#include "map_options.hpp"
#include "map_tool.hpp"

namespace ghpf::cli {
namespace {

class TerrainTool final : public MapTool {
 public:
  explicit TerrainTool(CLI::App& map)
      : MapTool(map, "terrain",
                "Elevation .npy -> P = exp(-(slope/s0)^2), P = 0 where slope > s-max") {
    command_->add_option("--dem", dem_, "Elevations in metres, a 2-D .npy")
        ->required()
        ->type_name("Z.npy");
    auto* georef =
        command_
            ->add_option("--georef", georef_, "Geographic georeference JSON (row 0 north, degrees)")
            ->type_name("FILE.json");
    command_
        ->add_option("--dem-resolution", dem_resolution_,
                     "Cell side of a plain .npy DEM, metres (else its sidecar)")
        ->check(kPositiveNumber)
        ->excludes(georef)
        ->type_name("M");
    command_->add_option("--resolution", resolution_, "Cell side of the output map, metres")
        ->check(kPositiveNumber)
        ->capture_default_str()
        ->type_name("R");
    command_->add_option("--s0", params_.s0, "Slope scale: P(s0) = 1/e")
        ->check(kPositiveNumber)
        ->capture_default_str();
    command_->add_option("--s-max", params_.s_max, "Steeper cells are forbidden (P = 0)")
        ->check(kNonNegative)
        ->capture_default_str();
    command_->add_option("--levels", params_.levels, "Round P to 1/N (0 = exact)")
        ->check(CLI::Range(0, 65535))
        ->capture_default_str()
        ->type_name("N");
    add_output_options(command_, output_);
  }

  void run() const override {
    std::vector<std::string> inputs{dem_};
    if (!georef_.empty()) inputs.push_back(georef_);
    check_map_output(output_.out, inputs);
    const io::Dem dem = io::read_dem(
        dem_, georef_.empty() ? std::nullopt : std::optional<std::filesystem::path>(georef_),
        dem_resolution_ > 0.0 ? std::optional<double>(dem_resolution_) : std::nullopt);
    Field<double> h = maptools::resample_bilinear({dem.z, dem.dx, dem.dy}, resolution_);
    h.geometry().origin = dem.origin;
    FitnessMap p = maptools::slope_to_fitness(maptools::slope(h), params_);
    std::ostringstream line;
    line << "Made by `ghpf map terrain`: P = exp(-(slope/" << params_.s0 << ")^2), P = 0 where "
         << "slope > " << params_.s_max;
    if (params_.levels > 0) line << ", in steps of 1/" << params_.levels;
    std::vector<std::string> comment{line.str(),
                                     "from " + std::filesystem::path(dem_).filename().string() +
                                         "; x east, y north, origin the DEM's south-west corner"};
    write_map(output_, p, "terrain", comment);
  }

 private:
  std::string dem_;
  std::string georef_;
  double dem_resolution_ = 0.0;
  double resolution_ = 90.0;
  maptools::SlopeFitness params_;
  MapOutput output_;
};

}  // namespace

std::unique_ptr<MapTool> make_terrain_tool(CLI::App& map) {
  return std::make_unique<TerrainTool>(map);
}

}  // namespace ghpf::cli
