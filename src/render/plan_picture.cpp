// SPDX-License-Identifier: Apache-2.0
#include "ghpf/render/plan_picture.hpp"

#include <string>

#include "arrow_layer.hpp"
#include "canvas.hpp"
#include "contour_layer.hpp"
#include "ghpf/error.hpp"
#include "map_samples.hpp"
#include "overlay_layer.hpp"
#include "picture_frame.hpp"
#include "shading_layer.hpp"

namespace ghpf::render {

namespace {

// A side beyond this is a mistake, not a picture: the float canvas and samples of an 8192^2
// picture already take about 1.6 GB.
constexpr int kMaxPictureSide = 8192;
constexpr int kMaxContours = 1000;
constexpr int kMinArrowSpacing = 4;

[[noreturn]] void usage(const std::string& what) {
  throw Error(ErrorCode::kUsage, "draw_plan: " + what);
}

std::string dims(const GridGeometry& g) {
  return std::to_string(g.nx) + " x " + std::to_string(g.ny);
}

template <class T>
void check_matches(const Field<T>& field, const GridGeometry& map, const char* name) {
  const GridGeometry& g = field.geometry();
  if (g.nx != map.nx || g.ny != map.ny || field.size() != map.cell_count()) {
    usage(std::string(name) + " grid " + dims(g) + " does not match the map grid " + dims(map));
  }
}

void validate(const PlanScene& scene, const PictureOptions& options) {
  if (scene.fitness == nullptr) usage("scene.fitness is required");
  const GridGeometry& map = scene.fitness->geometry();
  if (map.nx <= 0 || map.ny <= 0 || scene.fitness->size() != map.cell_count()) {
    usage("the map grid " + dims(map) + " is empty or inconsistent with its data");
  }
  if (options.max_side_px < 1 || options.max_side_px > kMaxPictureSide) {
    usage("max_side_px must be in [1, " + std::to_string(kMaxPictureSide) + "], got " +
          std::to_string(options.max_side_px));
  }
  if (options.contour_count < 0 || options.contour_count > kMaxContours) {
    usage("contour_count must be in [0, " + std::to_string(kMaxContours) + "], got " +
          std::to_string(options.contour_count));
  }
  if (options.arrows && options.arrow_spacing_px < kMinArrowSpacing) {
    usage("arrow_spacing_px must be at least " + std::to_string(kMinArrowSpacing) + ", got " +
          std::to_string(options.arrow_spacing_px));
  }
  if (scene.potential != nullptr) {
    check_matches(scene.potential->v, map, "potential");
    check_matches(scene.potential->state, map, "potential state");
  }
  if (scene.policy != nullptr) check_matches(*scene.policy, map, "policy");
  if (scene.drift != nullptr) check_matches(*scene.drift, map, "drift");
}

}  // namespace

RgbImage draw_plan(const PlanScene& scene, const PictureOptions& options) {
  validate(scene, options);
  const FitnessMap& fitness = *scene.fitness;
  const detail::PictureFrame frame(fitness.geometry(), options.max_side_px);
  detail::Canvas canvas(frame.width(), frame.height());

  // Back to front: map, field, policy, then the plan itself on top.
  const detail::MapSamples samples = detail::sample_map(frame, fitness, scene.potential);
  detail::draw_shading(canvas, samples, options.potential_colour && scene.potential != nullptr);
  if (scene.potential != nullptr) detail::draw_contours(canvas, samples, options.contour_count);
  if (options.arrows && scene.drift != nullptr) {
    detail::draw_arrows(canvas, frame, fitness, scene.potential, samples, *scene.drift,
                        options.arrow_spacing_px, true);
  } else if (options.arrows && scene.policy != nullptr) {
    detail::draw_arrows(canvas, frame, fitness, scene.potential, samples, *scene.policy,
                        options.arrow_spacing_px);
  }
  detail::draw_paths(canvas, frame, scene.paths);
  detail::draw_markers(canvas, frame, scene.starts, scene.goals);
  return canvas.to_image();
}

}  // namespace ghpf::render
