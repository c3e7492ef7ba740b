// SPDX-License-Identifier: Apache-2.0
// Gaussian blur of a layer: spatial ambiguity and the aging of information (paper Sec. I,
// Fig. 1). Separable, in metres, mass-conserving at the map edge, unknown cells left out.
#pragma once

#include <vector>

#include "ghpf/maptools/layer.hpp"

namespace ghpf::maptools {

/// The 1D weights w_k, k = -R..R, of a Gaussian of standard deviation `sigma_cells` (> 0)
/// integrated over each cell: w_k = Phi((k + 1/2)/s) - Phi((k - 1/2)/s), truncated at
/// R = ceil(5 s) cells and renormalised to sum to 1. So the blur of a piecewise-constant map,
/// evaluated at a cell centre, is exact up to the truncation (a mass of 6e-7 beyond 5 sigma).
std::vector<double> gaussian_weights(double sigma_cells);

/// The layer convolved with a 2D Gaussian of standard deviation `sigma_m` metres (> 0 and
/// finite, else Error(kUsage)), as two 1D passes (x then y).
///
/// Map edge: the map is mirrored about its edge (half-sample symmetric), the discrete form of
/// the zero-flux (Neumann) edge of the heat equation, whose solution after time sigma^2/2 a
/// Gaussian blur is. So the blur keeps constants constant up to the edge, conserves the sum of
/// P exactly (the operator is symmetric with unit row sums), and repeated blurs tend to the
/// uniform map at the mean: the "maximum state of ambiguity" of Fig. 1.
///
/// Unknown cells (NaN) carry no weight: each output is the Gaussian-weighted mean of the known
/// cells around it (normalised convolution, blur(P K) / blur(K) with K = 1 on known cells), so
/// an unknown cell takes the value of its known surroundings; a cell with no known cell within
/// 5 sigma stays unknown. Without unknown cells this is the plain blur above.
///
/// Cost: O(nx ny (R + 1)), R = ceil(5 sigma / resolution), capped at the map size by folding the
/// kernel over the mirror period.
Layer gaussian_blur(const Layer& layer, double sigma_m);

}  // namespace ghpf::maptools
