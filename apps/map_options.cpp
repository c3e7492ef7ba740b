// SPDX-License-Identifier: Apache-2.0
#include "map_options.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli_values.hpp"
#include "file_guard.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/image.hpp"
#include "ghpf/io/map_loader.hpp"
#include "ghpf/io/map_writer.hpp"
#include "ghpf/io/nav2_map.hpp"
#include "ghpf/io/npy.hpp"
#include "ghpf/maptools/cost.hpp"

namespace ghpf::cli {
namespace {

namespace fs = std::filesystem;

std::string extension_of(const std::string& file, const std::string& format) {
  if (format == "nav2") return ".yaml";
  if (format == "image") return ".png";
  if (format == "npy") return ".npy";
  if (format == "movingai") return ".map";
  return lower_extension(file);
}

// An image or .npy of raw values (occupancy or costs) with the placement the user gave.
Field<double> raw_values(const std::string& file, const LayerInput& input, const std::string& ext) {
  Field<double> values;
  if (ext == ".npy") {
    values = io::read_npy_fitness(file);  // the array as it is, placed by its sidecar
  } else if (ext == ".pgm" || ext == ".png") {
    const io::Image image = io::read_image(file);
    if (image.channels != 1 || image.max_value != 255) {
      throw Error(ErrorCode::kFormat,
                  file + ": a costmap image must be 8-bit grey (one channel, maximum 255)");
    }
    values = Field<double>(GridGeometry{image.width, image.height, 1.0, {}});
    for (int j = 0; j < image.height; ++j) {  // image row 0 is the north edge
      for (int i = 0; i < image.width; ++i) {
        values(i, j) = image.samples[static_cast<std::size_t>(image.height - 1 - j) *
                                         static_cast<std::size_t>(image.width) +
                                     static_cast<std::size_t>(i)];
      }
    }
  } else {
    throw Error(ErrorCode::kUsage, file + ": --as " + input.as +
                                       " reads a .npy or an 8-bit grey .pgm/.png (or a nav2 .yaml "
                                       "for occupancy)");
  }
  if (input.resolution > 0.0) values.geometry().resolution = input.resolution;
  if (!input.origin.empty()) values.geometry().origin = parse_point(input.origin, "--origin");
  return values;
}

void refuse_overrides(const std::string& file, const LayerInput& input, const char* kind) {
  if (input.resolution > 0.0 || !input.origin.empty()) {
    throw Error(ErrorCode::kUsage,
                std::string(input.resolution > 0.0 ? "--resolution" : "--origin") +
                    " applies to image and .npy maps; '" + file + "' (" + kind + ") places itself");
  }
}

std::string number(double v, int precision) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v;
  return s.str();
}

}  // namespace

const CLI::Validator kPositiveNumber(
    [](const std::string& text) {
      double value = 0.0;
      const bool ok = CLI::detail::lexical_cast(text, value) && value > 0.0 && std::isfinite(value);
      return ok ? std::string() : "must be a positive number, got '" + text + "'";
    },
    "POSITIVE");

void add_layer_options(CLI::App* command, LayerInput& input) {
  command->add_option("--map-format", input.format, "Map kind; auto = by extension")
      ->transform(CLI::IsMember({"auto", "nav2", "image", "movingai", "npy"}, CLI::ignore_case))
      ->capture_default_str()
      ->type_name("FORMAT");
  command
      ->add_option("--as", input.as,
                   "What the values are: fitness (P), occupancy (0..100, -1 unknown), costmap "
                   "(nav2 costs 0..255)")
      ->transform(CLI::IsMember({"fitness", "occupancy", "costmap"}, CLI::ignore_case))
      ->capture_default_str()
      ->type_name("KIND");
  command->add_option("--resolution", input.resolution, "Metres per cell (images and .npy)")
      ->check(kPositiveNumber)
      ->type_name("R");
  command->add_option("--origin", input.origin, "Lower-left corner of cell (0,0), metres")
      ->type_name("X,Y");
}

maptools::Layer load_layer(const std::string& file, const LayerInput& input) {
  const std::string ext = extension_of(file, input.format);
  const bool yaml = ext == ".yaml" || ext == ".yml";
  if (yaml && input.as != "costmap") {
    // A nav2 map is an occupancy grid whatever --as says; keep its unknown cells unknown.
    refuse_overrides(file, input, "nav2");
    return maptools::occupancy_to_layer(io::load_nav2_occupancy(io::read_nav2_yaml(file)));
  }
  if (input.as == "occupancy")
    return maptools::occupancy_values_to_layer(raw_values(file, input, ext));
  if (input.as == "costmap") {
    if (yaml) throw Error(ErrorCode::kUsage, file + ": --as costmap reads a .npy or an image");
    return maptools::costmap_to_layer(raw_values(file, input, ext));
  }
  io::MapLoadOptions options;
  options.format = input.format == "image"      ? io::MapFormat::kImage
                   : input.format == "npy"      ? io::MapFormat::kNpy
                   : input.format == "movingai" ? io::MapFormat::kMovingAi
                                                : io::MapFormat::kAuto;
  if (ext == ".map" && (input.resolution > 0.0 || !input.origin.empty())) {
    refuse_overrides(file, input, "movingai");
  }
  if (input.resolution > 0.0) options.resolution = input.resolution;
  if (!input.origin.empty()) options.origin = parse_point(input.origin, "--origin");
  return io::load_map(file, options).fitness;
}

void add_output_options(CLI::App* command, MapOutput& output) {
  command
      ->add_option("--out", output.out,
                   "Write the map: .npy (+ .npy.json, exact), .yaml (+ .pgm, nav2, 0.01 steps), "
                   ".pgm/.png (grey)")
      ->required()
      ->type_name("OUT");
  command->add_option("--unknown", output.unknown, "P written for cells that are unknown")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str()
      ->type_name("P");
}

void check_map_output(const std::string& out, const std::vector<std::string>& inputs,
                      const char* option) {
  check_output_file(out, option, {".npy", ".yaml", ".yml", ".pgm", ".png"});
  std::vector<NamedFile> read;
  for (const std::string& input : inputs) {
    // A path (map risk, map show) is read as it is; a map brings its image or sidecar.
    for (NamedFile& file : map_input_files(input, "")) read.push_back(std::move(file));
  }
  std::vector<NamedFile> written;
  for (const fs::path& file : io::map_output_files(out)) written.push_back({option, file});
  check_no_overwrite(read, written);
}

void write_map(const MapOutput& output, const maptools::Layer& layer, const std::string& tool,
               const std::vector<std::string>& comment) {
  const std::size_t unknown = static_cast<std::size_t>(
      std::count_if(layer.storage().begin(), layer.storage().end(), maptools::is_unknown));
  const FitnessMap p = maptools::fill_unknown(layer, output.unknown, tool);
  io::write_fitness_map(output.out, p, comment);
  double sum = 0.0, lo = 1.0, hi = 0.0;
  std::size_t forbidden = 0;
  for (const double v : p.storage()) {
    sum += v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    forbidden += v == 0.0;
  }
  const GridGeometry& g = p.geometry();
  std::cout << "ghpf map " << tool << ": wrote " << output.out << ": " << g.nx << " x " << g.ny
            << " cells of " << g.resolution << " m, P mean " << number(sum / p.size(), 3)
            << " (min " << number(lo, 3) << ", max " << number(hi, 3) << "), " << forbidden
            << " forbidden, " << unknown << " unknown set to " << output.unknown << '\n';
}

}  // namespace ghpf::cli
