// SPDX-License-Identifier: Apache-2.0
// `ghpf map risk`: the cells above fractions of the largest risk, and the share of a path's
// length inside them (paper Sec. V.4, Fig. 19).
#include <nlohmann/json.hpp>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/io/path_io.hpp"
#include "ghpf/maptools/layer.hpp"
#include "ghpf/maptools/risk.hpp"
#include "ghpf/render/plan_picture.hpp"
#include "map_options.hpp"
#include "map_tool.hpp"

namespace ghpf::cli {
namespace {

class RiskTool final : public MapTool {
 public:
  explicit RiskTool(CLI::App& map)
      : MapTool(map, "risk",
                "Cells above fractions of the largest risk (1/P, eq. 5) and a path over them") {
    command_->add_option("--map", map_, "The P map")->required()->type_name("MAP");
    command_->add_option("--path", path_, "A path (.json or .csv, e.g. from ghpf plan --path)")
        ->type_name("FILE");
    command_->add_option("--levels", levels_, "Fractions of the largest risk, in (0, 1]")
        ->delimiter(',')
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str()
        ->type_name("F,...");
    command_
        ->add_option("--measure", measure_,
                     "Risk per cell: inverse (1/P, eq. 5) or complement (1 - P)")
        ->transform(CLI::IsMember({"inverse", "complement"}, CLI::ignore_case))
        ->capture_default_str();
    auto* png = command_->add_option("--png", png_, "Picture: levels in grey, the path on top")
                    ->type_name("PIC.png");
    command_->add_option("--png-size", png_size_, "Longest side of the picture, pixels")
        ->check(CLI::Range(16, 8192))
        ->capture_default_str()
        ->needs(png)
        ->type_name("PX");
    command_->add_flag("--json", json_, "Print the figures as one JSON object");
    command_->add_option("--unknown", unknown_, "P of unknown cells (as ghpf plan --unknown)")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str()
        ->type_name("P");
    add_layer_options(command_, input_);
  }

  void run() const override {
    if (!png_.empty()) {
      check_output_file(png_, "--png", {".png"});
      check_map_output(png_, {map_, path_}, "--png");
    }
    const FitnessMap p = maptools::fill_unknown(load_layer(map_, input_), unknown_, map_);
    std::vector<Vec2> path;
    if (!path_.empty()) path = io::read_path(path_);
    const auto measure = measure_ == "complement" ? maptools::RiskMeasure::kComplement
                                                  : maptools::RiskMeasure::kInverse;
    const maptools::RiskLevels levels = maptools::risk_levels(p, levels_, measure);
    std::vector<double> shares;
    if (!path.empty()) shares = maptools::path_share(levels, path);
    if (!png_.empty()) {
      const FitnessMap shade = maptools::risk_shade(levels);
      render::PlanScene scene;
      scene.fitness = &shade;
      if (!path.empty()) {
        scene.paths.push_back(path);
        scene.starts.push_back(path.front());
        scene.goals.push_back(path.back());
      }
      render::PictureOptions options;
      options.max_side_px = png_size_;
      options.arrows = false;
      io::write_png(png_, render::draw_plan(scene, options));
    }
    report(levels, shares);
  }

 private:
  void report(const maptools::RiskLevels& levels, const std::vector<double>& shares) const {
    if (json_) {
      nlohmann::ordered_json doc = {
          {"schema", "ghpf.risk_levels/1"}, {"measure", measure_}, {"max_risk", levels.max_risk}};
      nlohmann::ordered_json rows = nlohmann::ordered_json::array();
      for (std::size_t k = 0; k < levels.fractions.size(); ++k) {
        nlohmann::ordered_json row = {{"fraction", levels.fractions[k]},
                                      {"threshold", levels.thresholds[k]},
                                      {"area_share", levels.area_share[k]}};
        if (!shares.empty()) row["path_share"] = shares[k];
        rows.push_back(row);
      }
      doc["levels"] = rows;
      if (!png_.empty()) doc["png"] = png_;
      std::cout << doc.dump() << '\n';
      return;
    }
    std::ostringstream line;
    line.setf(std::ios::fixed);
    line.precision(2);
    line << "ghpf map risk: risk " << (measure_ == "complement" ? "1 - P" : "1/P") << ", max "
         << levels.max_risk;
    for (std::size_t k = 0; k < levels.fractions.size(); ++k) {
      line << "; >= " << 100 * levels.fractions[k] << "%: " << 100 * levels.area_share[k]
           << "% of the admissible cells";
      if (!shares.empty()) line << ", " << 100 * shares[k] << "% of the path";
    }
    std::cout << line.str() << '\n';
  }

  std::string map_;
  std::string path_;
  std::vector<double> levels_{0.85, 0.95};
  std::string measure_ = "inverse";
  std::string png_;
  int png_size_ = 1024;
  bool json_ = false;
  double unknown_ = 0.5;
  LayerInput input_;
};

}  // namespace

std::unique_ptr<MapTool> make_risk_tool(CLI::App& map) {
  return std::make_unique<RiskTool>(map);
}

}  // namespace ghpf::cli
