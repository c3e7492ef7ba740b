// SPDX-License-Identifier: Apache-2.0
// V written as one .npy by all ranks (MPI-IO, each rank its rows at its offset).
#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "distributed/band_detail.hpp"
#include "ghpf/distributed.hpp"
#include "io/npy_header.hpp"

namespace ghpf::distributed {

namespace {

// MPI counts are int: large blocks go in pieces of at most 1 GiB.
constexpr std::size_t kChunkBytes = std::size_t{1} << 30;

template <int D>
std::vector<std::size_t> npy_shape_of(const Geometry<D>& g) {
  if constexpr (D == 2) {
    return {static_cast<std::size_t>(g.ny), static_cast<std::size_t>(g.nx)};
  } else {
    return {static_cast<std::size_t>(g.nz), static_cast<std::size_t>(g.ny),
            static_cast<std::size_t>(g.nx)};
  }
}

std::string mpi_error_text(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  return std::string(text, static_cast<std::size_t>(length));
}

}  // namespace

template <int D>
void write_potential_npy(const std::filesystem::path& path, const BandPotential<D>& potential,
                         MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const Band& band = potential.band;
  const Geometry<D>& g = potential.v.geometry();
  const std::size_t row = detail::row_cells(g);
  const std::string header = io::detail::format_npy_header_f8(npy_shape_of(potential.whole));
  // Little-endian bytes on every host, as write_npy writes them.
  std::vector<unsigned char> bytes(static_cast<std::size_t>(band.count) * row * 8);
  {
    const double* v =
        potential.v.storage().data() + static_cast<std::size_t>(band.halo_below) * row;
    for (std::size_t k = 0; k < bytes.size() / 8; ++k) {
      const auto bits = std::bit_cast<std::uint64_t>(v[k]);
      for (int b = 0; b < 8; ++b) bytes[8 * k + b] = static_cast<unsigned char>(bits >> (8 * b));
    }
  }
  // Written beside the target and renamed by rank 0 once every rank has closed it: a failure
  // leaves the old file, as write_file_atomically does.
  const std::filesystem::path part = path.string() + ".part";
  MPI_File file = MPI_FILE_NULL;
  std::string failure;
  // Every outcome is agreed below, so a rank that failed alone never leaves the others waiting.
  int status =
      MPI_File_open(comm, part.c_str(), MPI_MODE_CREATE | MPI_MODE_WRONLY, MPI_INFO_NULL, &file);
  collectively(comm, [&] {
    if (status != MPI_SUCCESS) {
      throw Error(ErrorCode::kIo, path.string() + ": cannot write: " + mpi_error_text(status));
    }
  });
  status = MPI_File_set_size(file, 0);  // collective: no bytes of an older, longer file remain
  if (status != MPI_SUCCESS) failure = mpi_error_text(status);
  if (failure.empty() && rank == 0) {
    status = MPI_File_write_at(file, 0, header.data(), static_cast<int>(header.size()), MPI_BYTE,
                               MPI_STATUS_IGNORE);
    if (status != MPI_SUCCESS) failure = mpi_error_text(status);
  }
  const MPI_Offset at = static_cast<MPI_Offset>(header.size()) +
                        static_cast<MPI_Offset>(static_cast<std::size_t>(band.first) * row * 8);
  for (std::size_t done = 0; failure.empty() && done < bytes.size(); done += kChunkBytes) {
    const std::size_t n = std::min(kChunkBytes, bytes.size() - done);
    status = MPI_File_write_at(file, at + static_cast<MPI_Offset>(done), bytes.data() + done,
                               static_cast<int>(n), MPI_BYTE, MPI_STATUS_IGNORE);
    if (status != MPI_SUCCESS) failure = mpi_error_text(status);
  }
  MPI_File_close(&file);
  try {
    collectively(comm, [&] {
      if (!failure.empty()) {
        throw Error(ErrorCode::kIo, path.string() + ": write failed: " + failure);
      }
    });
  } catch (const Error&) {
    std::error_code ignored;
    if (rank == 0) std::filesystem::remove(part, ignored);
    throw;
  }
  collectively(comm, [&] {
    if (rank != 0) return;
    std::error_code ec;
    std::filesystem::rename(part, path, ec);
    if (ec) throw Error(ErrorCode::kIo, path.string() + ": cannot write: " + ec.message());
  });
}

template void write_potential_npy<2>(const std::filesystem::path&, const BandPotential<2>&,
                                     MPI_Comm);
template void write_potential_npy<3>(const std::filesystem::path&, const BandPotential<3>&,
                                     MPI_Comm);

}  // namespace ghpf::distributed
