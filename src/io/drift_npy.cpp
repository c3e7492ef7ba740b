// SPDX-License-Identifier: Apache-2.0
// Drift from .npy: one (ny, nx, 2) array or two (ny, nx) arrays, row 0 south; a volume's one
// (nz, ny, nx, 3) array on its own voxels (docs/drift.md).
#include <cmath>
#include <sstream>
#include <string>

#include "drift_sources.hpp"
#include "ghpf/io/npy.hpp"
#include "grid_sidecar.hpp"
#include "io_error.hpp"

namespace ghpf::io::detail {
namespace {

namespace fs = std::filesystem;

std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string s = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

// Sample positions of an nx x ny source: its sidecar's cells, the map's own cells when the shape
// matches, else spread evenly over the map's extent (a coarse field covering the map).
void place(DriftSource& out, const fs::path& file, const std::vector<std::size_t>& shape,
           std::size_t nx, std::size_t ny, const GridGeometry& map) {
  const std::optional<GridPlacement> sidecar = read_grid_sidecar(file, shape);
  const Vec2 lo = sidecar ? sidecar->origin : map.origin;
  const double hx = sidecar                     ? sidecar->resolution
                    : nx == std::size_t(map.nx) ? map.resolution
                                                : (map.upper_corner().x - lo.x) / double(nx);
  const double hy = sidecar                     ? sidecar->resolution
                    : ny == std::size_t(map.ny) ? map.resolution
                                                : (map.upper_corner().y - lo.y) / double(ny);
  out.grid.xs.resize(nx);
  out.grid.ys.resize(ny);
  for (std::size_t i = 0; i < nx; ++i) out.grid.xs[i] = lo.x + (double(i) + 0.5) * hx;
  for (std::size_t j = 0; j < ny; ++j) out.grid.ys[j] = lo.y + (double(j) + 0.5) * hy;
  out.frame = SourceFrame::kWorld;
}

}  // namespace

DriftSource read_drift_npy(const fs::path& first, const fs::path* v_file, const GridGeometry& map) {
  DriftSource out;
  const NpyArray a = read_npy(first);
  if (v_file == nullptr) {
    if (a.shape.size() != 3 || a.shape[2] != 2 || a.shape[0] == 0 || a.shape[1] == 0) {
      fail(ErrorCode::kFormat, first,
           "a drift .npy must have shape (ny, nx, 2) ([u_east, v_north] per cell), got " +
               shape_text(a.shape));
    }
    const std::size_t ny = a.shape[0];
    const std::size_t nx = a.shape[1];
    out.grid.values.resize(nx * ny);
    for (std::size_t k = 0; k < nx * ny; ++k)
      out.grid.values[k] = {a.data[2 * k], a.data[2 * k + 1]};
    place(out, first, a.shape, nx, ny, map);
    return out;
  }
  const NpyArray b = read_npy(*v_file);
  for (const auto& [array, file] : {std::pair{&a, &first}, std::pair{&b, v_file}}) {
    if (array->shape.size() != 2 || array->shape[0] == 0 || array->shape[1] == 0) {
      fail(ErrorCode::kFormat, *file,
           "a drift component .npy must have shape (ny, nx), got " + shape_text(array->shape));
    }
  }
  if (a.shape != b.shape) {
    fail(ErrorCode::kFormat, *v_file,
         "shape " + shape_text(b.shape) + " differs from " + first.string() + "'s " +
             shape_text(a.shape));
  }
  const std::size_t ny = a.shape[0];
  const std::size_t nx = a.shape[1];
  out.grid.values.resize(nx * ny);
  for (std::size_t k = 0; k < nx * ny; ++k) out.grid.values[k] = {a.data[k], b.data[k]};
  place(out, first, a.shape, nx, ny, map);
  return out;
}

VolumeDriftField read_volume_drift_npy(const fs::path& file, const VolumeGeometry& volume) {
  const NpyArray a = read_npy(file);
  if (a.shape.size() != 4 || a.shape[3] != 3) {
    fail(ErrorCode::kFormat, file,
         "a volume's drift .npy must have shape (nz, ny, nx, 3) ([u_east, v_north, w_up] per "
         "voxel), got " +
             shape_text(a.shape));
  }
  // No resampling in 3D: the drift lives on the volume's voxels (the gridded sources of a map
  // are horizontal fields, resample_drift).
  const std::vector<std::size_t> want = {std::size_t(volume.nz), std::size_t(volume.ny),
                                         std::size_t(volume.nx), 3};
  if (a.shape != want) {
    fail(ErrorCode::kInvalidProblem, file,
         "drift of shape " + shape_text(a.shape) + " on a volume of " + shape_text(want) +
             " (nz, ny, nx, 3): a volume's drift must be on its own voxels");
  }
  if (const std::optional<VolumePlacement> placed = read_volume_sidecar(file, a.shape)) {
    const double tol = 1e-9 * volume.resolution;
    bool same = std::fabs(placed->resolution - volume.resolution) <= tol;
    for (int axis = 0; axis < 3; ++axis) {
      same = same && std::fabs(placed->origin[axis] - volume.origin[axis]) <= tol;
    }
    if (!same) {
      std::ostringstream msg;
      msg << "its sidecar places the drift at origin (" << placed->origin.x << ", "
          << placed->origin.y << ", " << placed->origin.z << ") m, " << placed->resolution
          << " m voxels; the volume lies at (" << volume.origin.x << ", " << volume.origin.y << ", "
          << volume.origin.z << ") m, " << volume.resolution << " m voxels";
      fail(ErrorCode::kInvalidProblem, file, msg.str());
    }
  }
  VolumeDriftField out(volume);
  for (std::size_t k = 0; k < out.size(); ++k) {
    out.storage()[k] = {a.data[3 * k], a.data[3 * k + 1], a.data[3 * k + 2]};
  }
  return out;
}

}  // namespace ghpf::io::detail
