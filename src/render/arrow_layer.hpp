// SPDX-License-Identifier: Apache-2.0
// Policy arrows on a regular grid.
#pragma once

#include "canvas.hpp"
#include "ghpf/grid/grid.hpp"
#include "ghpf/potential/potential.hpp"
#include "map_samples.hpp"
#include "picture_frame.hpp"

namespace ghpf::render::detail {

/// Draws the direction of u at the centres of every k-th cell in both directions, with k the
/// smallest stride that puts arrows at least spacing_px apart, all of one length. Cells with
/// u = 0 or non-finite, forbidden or excluded cells (P = 0 cells without a potential) get none,
/// and arrows near a wall are clipped at it, so forbidden ground stays untouched.
/// With `scale_by_magnitude` (drift arrows) each arrow's length is proportional to |v| over the
/// largest |v|, and they are drawn in the drift colour.
void draw_arrows(Canvas& canvas, const PictureFrame& frame, const FitnessMap& fitness,
                 const Potential* potential, const MapSamples& samples, const Field<Vec2>& policy,
                 int spacing_px, bool scale_by_magnitude = false);

}  // namespace ghpf::render::detail
