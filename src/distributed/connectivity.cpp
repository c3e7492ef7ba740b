// SPDX-License-Identifier: Apache-2.0
// The cells connected to the start across bands: the single-process breadth-first search of
// potential.cpp (reachable), run on each band + halo and continued through the halo exchange.
#include <algorithm>
#include <cstddef>
#include <deque>
#include <vector>

#include "distributed/band_detail.hpp"
#include "potential/potential_detail.hpp"

namespace ghpf::distributed::detail {

template <int D>
std::vector<std::uint8_t> reachable_across(MPI_Comm comm, const Band& band, const Geometry<D>& g,
                                           const FaceConductances& faces, long long start_local,
                                           int& rounds) {
  std::vector<std::uint8_t> seen(g.cell_count(), 0);
  std::deque<std::size_t> queue;
  if (start_local >= 0) {
    seen[static_cast<std::size_t>(start_local)] = 1;
    queue.push_back(static_cast<std::size_t>(start_local));
  }
  const std::size_t row = row_cells(g);
  const std::size_t below_end = static_cast<std::size_t>(band.halo_below) * row;
  const std::size_t above_begin = static_cast<std::size_t>(band.halo_below + band.count) * row;
  // The halo's flags before each exchange: only those rows can change in it.
  std::vector<std::uint8_t> before_below(below_end), before_above(seen.size() - above_begin);
  rounds = 0;
  // At the fixed point the halo flags are the neighbours' owned flags, which hold the whole
  // grid's reachability: the flags are closed under every face, across bands too. A path that
  // crosses band boundaries k times needs about k rounds.
  for (;;) {
    ghpf::detail::grow_reachable(g, faces, queue, seen);
    std::copy(seen.begin(), seen.begin() + static_cast<std::ptrdiff_t>(below_end),
              before_below.begin());
    std::copy(seen.begin() + static_cast<std::ptrdiff_t>(above_begin), seen.end(),
              before_above.begin());
    exchange_halo(comm, band, row, std::span<std::uint8_t>(seen));
    ++rounds;
    int changed = 0;
    // A flag found here through the band stays; a flag new from the neighbour seeds the growth.
    auto merge = [&](std::size_t begin, const std::vector<std::uint8_t>& before) {
      for (std::size_t k = 0; k < before.size(); ++k) {
        const std::size_t c = begin + k;
        seen[c] |= before[k];
        if (seen[c] && !before[k]) {
          queue.push_back(c);
          changed = 1;
        }
      }
    };
    merge(0, before_below);
    merge(above_begin, before_above);
    int any = 0;
    MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, comm);
    if (!any) break;
  }
  return seen;
}

template std::vector<std::uint8_t> reachable_across<2>(MPI_Comm, const Band&, const Geometry<2>&,
                                                       const FaceConductances&, long long, int&);
template std::vector<std::uint8_t> reachable_across<3>(MPI_Comm, const Band&, const Geometry<3>&,
                                                       const FaceConductances&, long long, int&);

}  // namespace ghpf::distributed::detail
