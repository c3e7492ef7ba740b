// SPDX-License-Identifier: Apache-2.0
// Binary quantisation of P: from a probabilistic map to a deterministic one (paper Fig. 8).
#pragma once

#include "ghpf/maptools/layer.hpp"

namespace ghpf::maptools {

/// P >= threshold -> 1 (free), P < threshold -> 0 (forbidden); unknown stays unknown.
/// `threshold` in (0, 1] (else Error(kUsage)): 0 would make every cell free.
Layer binary_quantise(const Layer& layer, double threshold);

}  // namespace ghpf::maptools
