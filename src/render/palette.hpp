// SPDX-License-Identifier: Apache-2.0
// The picture's fixed colours and opacities, in one place so the layers agree.
#pragma once

#include <array>

#include "colour.hpp"

namespace ghpf::render::detail {

/// Opacity of the V tint over fully admissible pixels; the rest shows P as grey.
inline constexpr float kTintOpacity = 0.55f;
/// Brightness the tint keeps at P = 0: low-fitness admissible cells stay visibly coloured
/// (the field exists there) yet darker than good cells.
inline constexpr float kTintFloor = 0.3f;

inline constexpr Rgb kContour = rgb8(255, 255, 255);
inline constexpr float kContourOpacity = 0.8f;
inline constexpr double kContourWidth = 1.3;  // pixels

inline constexpr Rgb kArrow = rgb8(20, 20, 20);
/// A faint light halo keeps dark arrows legible over dark ground (low P) without switching
/// ink from arrow to arrow, which reads as noise.
inline constexpr Rgb kArrowHalo = rgb8(255, 255, 255);
inline constexpr float kArrowHaloOpacity = 0.45f;
inline constexpr float kArrowOpacity = 0.8f;
/// Drift arrows: a deep blue, apart from the dark policy arrows and from every path colour.
inline constexpr Rgb kDriftArrow = rgb8(20, 40, 160);

inline constexpr Rgb kOutline = rgb8(15, 15, 15);
/// The first path is red: it reads against grey, viridis and white alike.
inline constexpr Rgb kMainPath = rgb8(230, 30, 35);
/// Further paths cycle through these, none of which is close to red, green or magenta.
inline constexpr std::array<Rgb, 4> kOtherPaths = {rgb8(255, 150, 0), rgb8(0, 190, 255),
                                                   rgb8(255, 255, 255), rgb8(160, 90, 255)};
inline constexpr Rgb kStart = rgb8(40, 210, 70);
inline constexpr Rgb kGoal = rgb8(235, 40, 235);
inline constexpr Rgb kGoalGap = rgb8(255, 255, 255);

}  // namespace ghpf::render::detail
