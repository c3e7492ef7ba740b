// SPDX-License-Identifier: Apache-2.0
// The options the map tools share: reading a layer, writing a map, printing what was written.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "ghpf/grid/grid.hpp"
#include "ghpf/maptools/layer.hpp"

namespace ghpf::cli {

/// CLI11's PositiveNumber says "not in range 0 to 1.79769e+308"; this says it plainly.
extern const CLI::Validator kPositiveNumber;

/// How to read input maps: `--map-format`, `--as`, `--resolution`, `--origin`.
struct LayerInput {
  std::string format = "auto";  ///< auto, nav2, image, npy, movingai
  std::string as = "fitness";   ///< fitness (P), occupancy (0..100, -1), costmap (nav2 0..255)
  double resolution = 0.0;      ///< 0 = not given
  std::string origin;
};

/// Adds --map-format, --as, --resolution and --origin to `command`.
void add_layer_options(CLI::App* command, LayerInput& input);

/// Reads one map as a layer (unknown cells NaN) as `input` says (docs/maptools.md, "Inputs").
maptools::Layer load_layer(const std::string& file, const LayerInput& input);

/// Where a tool writes its map: `--out` and `--unknown`.
struct MapOutput {
  std::string out;
  double unknown = 0.5;
};

/// Adds --out (required) and --unknown to `command`.
void add_output_options(CLI::App* command, MapOutput& output);

/// Before any work: --out has a map extension and a folder, and none of the files it writes is
/// one of `inputs` (Error(kUsage) / Error(kIo)).
void check_map_output(const std::string& out, const std::vector<std::string>& inputs,
                      const char* option = "--out");

/// Fills unknown cells, writes the map (atomically) and prints the summary line on stdout.
void write_map(const MapOutput& output, const maptools::Layer& layer, const std::string& tool,
               const std::vector<std::string>& comment = {});

}  // namespace ghpf::cli
