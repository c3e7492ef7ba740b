// SPDX-License-Identifier: Apache-2.0
// NumPy .npy arrays (format 1.0/2.0/3.0, little-endian float32/float64, C order) and the JSON
// sidecar that places a grid in the world.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::io {

struct NpyArray {
  std::vector<std::size_t> shape;
  std::vector<double> data;  ///< C order, converted to double
};

/// Reads float32/float64 (also uint8/uint16/int16 as their values). Error(kFormat) for a bad magic,
/// header, dtype, Fortran order or a size that does not match the shape; sizes are checked before
/// allocating.
NpyArray read_npy(const std::filesystem::path& path);

/// Writes float64 C-order data of the given shape atomically.
void write_npy(const std::filesystem::path& path, const std::vector<double>& data,
               const std::vector<std::size_t>& shape);

/// Writes a vector field (the policy u) as float64 (ny, nx, 2), [u_x, u_y] per cell.
void write_npy(const std::filesystem::path& path, const Field<Vec2>& field);

/// Sidecar path of an .npy file: "<file>.json" (V.npy -> V.npy.json).
std::filesystem::path sidecar_path(const std::filesystem::path& npy);

/// Writes the sidecar: schema "ghpf.grid/1", resolution, origin, shape, layout, quantity, units.
void write_grid_sidecar(const std::filesystem::path& npy, const GridGeometry& geometry,
                        const std::vector<std::size_t>& shape, const std::string& quantity,
                        const std::string& units);

/// A (ny, nx) array as P; resolution/origin from the sidecar if present, else 1 m and (0, 0).
/// Row j = 0 is the south edge (no flip).
FitnessMap read_npy_fitness(const std::filesystem::path& path);

/// An (nz, ny, nx) array as a volume's P: a[k][j][i] is voxel (i, j, k), k = 0 the bottom layer,
/// j = 0 the south row (no flip); placed by its sidecar (origin [x, y, z]) if present, else 1 m
/// voxels at (0, 0, 0).
FitnessVolume read_npy_fitness_volume(const std::filesystem::path& path);

/// The number of dimensions of an .npy array, from its header alone.
std::size_t npy_dimensions(const std::filesystem::path& path);

/// The shape of a .npy file from its header (the data's size checked against it).
std::vector<std::size_t> npy_shape(const std::filesystem::path& path);

/// A band of a fitness map (rows, y) or volume (slabs, z) read from a 2-D (ny, nx) or 3-D
/// (nz, ny, nx) .npy: the whole grid's geometry (with the sidecar's placement) and the block of
/// `count` rows from row `first`, a grid of its own whose origin is shifted to its first row.
template <int D>
struct FitnessBlock {
  Geometry<D> whole;
  int first = 0;
  Fitness<D> block;
};

/// Reads rows [first, first + count) only (a seek past the header, then count rows' bytes), so
/// no process need hold the whole map (ghpf/distributed.hpp). The same errors as
/// read_npy_fitness / read_npy_fitness_volume, the size limit applied to the block.
template <int D>
FitnessBlock<D> read_npy_fitness_block(const std::filesystem::path& path, int first, int count);

/// Width and height of a binary (P5) PGM from its header, the raster's length checked.
std::array<int, 2> pgm_size(const std::filesystem::path& path);

/// Field rows [first, first + count) of a binary (P5) PGM, read alone (image rows flipped: the
/// last image row is field row 0), P = sample / maxval as load_map reads an image, resolution 1,
/// origin 0. A text (P2) PGM is Error(kUsage): it cannot be read by rows.
FitnessBlock<2> read_pgm_fitness_block(const std::filesystem::path& path, int first, int count);

/// Writes the sidecar of a volume field: origin [x, y, z], layout a[k][j][i].
void write_volume_sidecar(const std::filesystem::path& npy, const VolumeGeometry& geometry,
                          const std::vector<std::size_t>& shape, const std::string& quantity,
                          const std::string& units);

}  // namespace ghpf::io
