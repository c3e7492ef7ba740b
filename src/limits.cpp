// SPDX-License-Identifier: Apache-2.0
#include "ghpf/limits.hpp"

#include <unistd.h>

#include <algorithm>
#include <string>

#include "ghpf/error.hpp"

namespace ghpf {

std::uint64_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page_size <= 0) return 0;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
}

std::uint64_t max_plan_cells() {
  // Grid indices are int per axis and the cell count must fit comfortably; memory decides the rest.
  constexpr std::uint64_t kIndexLimit = std::uint64_t{1} << 31;
  const std::uint64_t memory = physical_memory_bytes();
  if (memory == 0) return kIndexLimit;
  return std::min(kIndexLimit, memory / kPlanBytesPerCell);
}

void check_grid_size(std::int64_t nx, std::int64_t ny, std::string_view what) {
  if (nx <= 0 || ny <= 0) {
    throw Error(ErrorCode::kFormat, std::string(what) + ": grid size " + std::to_string(nx) +
                                        " x " + std::to_string(ny) + " is empty or negative");
  }
  constexpr std::int64_t kMaxSide = std::int64_t{1} << 30;
  const std::uint64_t limit = max_plan_cells();
  if (nx > kMaxSide || ny > kMaxSide ||
      static_cast<std::uint64_t>(nx) * static_cast<std::uint64_t>(ny) > limit) {
    throw Error(ErrorCode::kTooLarge, std::string(what) + ": grid " + std::to_string(nx) + " x " +
                                          std::to_string(ny) + " exceeds the " +
                                          std::to_string(limit) + " cells that fit in memory (" +
                                          std::to_string(kPlanBytesPerCell) + " bytes per cell)");
  }
}

std::uint64_t max_plan_voxels() {
  // Voxel indices are int per axis and linear indices size_t; memory decides the rest.
  constexpr std::uint64_t kIndexLimit = std::uint64_t{1} << 32;
  const std::uint64_t memory = physical_memory_bytes();
  if (memory == 0) return kIndexLimit;
  return std::min(kIndexLimit, memory / kVolumePlanBytesPerVoxel);
}

void check_volume_size(std::int64_t nx, std::int64_t ny, std::int64_t nz, std::string_view what) {
  const std::string size =
      std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(nz);
  if (nx <= 0 || ny <= 0 || nz <= 0) {
    throw Error(ErrorCode::kFormat,
                std::string(what) + ": volume size " + size + " is empty or negative");
  }
  constexpr std::int64_t kMaxSide = std::int64_t{1} << 30;
  const std::uint64_t limit = max_plan_voxels();
  const bool too_long = nx > kMaxSide || ny > kMaxSide || nz > kMaxSide;
  if (too_long || static_cast<std::uint64_t>(nx) * static_cast<std::uint64_t>(ny) >
                      limit / static_cast<std::uint64_t>(nz)) {
    throw Error(ErrorCode::kTooLarge, std::string(what) + ": volume " + size + " exceeds the " +
                                          std::to_string(limit) + " voxels that fit in memory (" +
                                          std::to_string(kVolumePlanBytesPerVoxel) +
                                          " bytes per voxel)");
  }
}

}  // namespace ghpf
