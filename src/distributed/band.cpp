// SPDX-License-Identifier: Apache-2.0
// The row decomposition, the halo exchange, and errors agreed across ranks.
#include <algorithm>
#include <climits>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "distributed/band_detail.hpp"
#include "ghpf/distributed.hpp"

namespace ghpf::distributed {

Band band_of(int total, int rank, int size, int halo) {
  if (size < 1 || rank < 0 || rank >= size || total < 1) {
    throw Error(ErrorCode::kInternal,
                "band_of: bad rank " + std::to_string(rank) + " of " + std::to_string(size));
  }
  // Every band must hold the halo its neighbours read from it: one rank's halo comes from one
  // neighbour only.
  if (size > 1 && total / size < std::max(halo, 1)) {
    throw Error(ErrorCode::kUsage, std::to_string(size) + " ranks are too many for a grid of " +
                                       std::to_string(total) + " rows: each needs at least " +
                                       std::to_string(std::max(halo, 1)) + " rows");
  }
  Band b;
  b.total = total;
  const int base = total / size;
  const int extra = total % size;
  b.count = base + (rank < extra ? 1 : 0);
  b.first = rank * base + std::min(rank, extra);
  b.halo_below = rank > 0 ? halo : 0;
  b.halo_above = rank + 1 < size ? halo : 0;
  return b;
}

namespace detail {

void exchange_halo_bytes(MPI_Comm comm, const Band& band, std::size_t row_bytes,
                         unsigned char* data) {
  int rank = 0;
  int size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int below = band.halo_below > 0 ? rank - 1 : MPI_PROC_NULL;
  const int above = band.halo_above > 0 ? rank + 1 : MPI_PROC_NULL;
  auto rows_at = [&](int local_row) {
    return data + static_cast<std::size_t>(local_row) * row_bytes;
  };
  auto bytes = [&](int rows) {
    const std::size_t n = static_cast<std::size_t>(rows) * row_bytes;
    if (n > static_cast<std::size_t>(INT_MAX)) {
      throw Error(ErrorCode::kTooLarge, "halo rows over 2 GiB: use more ranks or fewer columns");
    }
    return static_cast<int>(n);
  };
  // Upwards: my top owned rows become the halo below of the rank above; mine above is filled by
  // its bottom owned rows. Then the same downwards. Tags tell the two directions apart.
  const int h_up = band.halo_above;
  const int h_down = band.halo_below;
  MPI_Sendrecv(rows_at(band.halo_below + band.count - h_up), bytes(h_up), MPI_BYTE, above, 1,
               rows_at(0), bytes(h_down), MPI_BYTE, below, 1, comm, MPI_STATUS_IGNORE);
  MPI_Sendrecv(rows_at(band.halo_below), bytes(h_down), MPI_BYTE, below, 2,
               rows_at(band.halo_below + band.count), bytes(h_up), MPI_BYTE, above, 2, comm,
               MPI_STATUS_IGNORE);
}

}  // namespace detail

void agree_on_error(MPI_Comm comm, const Error* local) {
  int rank = 0;
  int size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int mine = local != nullptr ? rank : size;
  int first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  // The lowest failing rank tells everyone its code and message.
  int code = local != nullptr ? static_cast<int>(local->code()) : 0;
  std::string message = local != nullptr ? local->what() : "";
  int length = static_cast<int>(message.size());
  MPI_Bcast(&code, 1, MPI_INT, first, comm);
  MPI_Bcast(&length, 1, MPI_INT, first, comm);
  message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(message.data(), length, MPI_CHAR, first, comm);
  throw Error(static_cast<ErrorCode>(code), message);
}

std::uint64_t peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      return std::stoull(line.substr(6)) * 1024;  // "VmHWM:   1234 kB"
    }
  }
  return 0;
}

}  // namespace ghpf::distributed
