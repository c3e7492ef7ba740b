// SPDX-License-Identifier: Apache-2.0
// What `ghpf plan` prints for a volume: the 2D summary with z, and the scenario's optimum.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ghpf/io/volume_loader.hpp"
#include "ghpf/plan/planner.hpp"

namespace ghpf::cli {

struct VolumeEndpoint {
  Vec3 point{};  ///< metres
  VoxelIndex voxel{};
};

struct VolumePlanReport {
  std::string map_file;
  const io::LoadedVolume* map = nullptr;
  const VolumePlanResult* result = nullptr;
  VolumeEndpoint start;
  VolumeEndpoint goal;
  std::optional<std::pair<int, double>> scenario;  ///< (index, optimal length) with --scen
  std::string setting = "neumann";                 ///< the HPF setting (Fig. 7)
  std::string objective = "harmonic";              ///< harmonic or risk
  double tolerance = 0.0;
  double load_seconds = 0.0;
  double total_seconds = 0.0;
  std::vector<std::pair<std::string, std::string>> outputs;  ///< (kind, file) written
};

/// `ghpf: path 123.4 m, risk 140.2 m, min P 1.00, 17 iterations (mg), ..., N voxels excluded, ...`
std::string summary_line(const VolumePlanReport& report);

/// One JSON object on one line: the keys of the 2D summary (docs/cli.md), with `z` and `nz`,
/// voxel indices as [i, j, k], and `scenario` with --scen.
std::string summary_json(const VolumePlanReport& report);

}  // namespace ghpf::cli
