// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "ghpf/error.hpp"
#include "ghpf/grid/validate.hpp"
#include "ghpf/limits.hpp"

namespace ghpf {
namespace {

ErrorCode code_of(const FitnessMap& p) {
  try {
    validate_fitness(p, "m");
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::kInternal;
}

TEST(Validate, RejectsBadValuesNamingTheCell) {
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -0.1, 1.5}) {
    FitnessMap p(GridGeometry{4, 3, 1.0, {}}, 0.5);
    p(2, 1) = bad;
    EXPECT_EQ(code_of(p), ErrorCode::kInvalidMap) << bad;
    try {
      validate_fitness(p, "m");
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("(2, 1)"), std::string::npos) << e.what();
    }
  }
}

TEST(Validate, AcceptsTheClosedUnitInterval) {
  FitnessMap p(GridGeometry{2, 1, 1.0, {}}, 0.0);
  p(1, 0) = 1.0;
  EXPECT_NO_THROW(validate_fitness(p));
}

TEST(Validate, RejectsBadResolution) {
  FitnessMap p(GridGeometry{2, 1, 0.0, {}}, 1.0);
  EXPECT_EQ(code_of(p), ErrorCode::kInvalidMap);
}

TEST(Limits, RefusesAbsurdSizesBeforeAllocating) {
  try {
    check_grid_size(2000000, 2000000, "huge.pgm");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kTooLarge);
    EXPECT_NE(std::string(e.what()).find("huge.pgm"), std::string::npos);
  }
  EXPECT_NO_THROW(check_grid_size(1024, 1024, "ok"));
  EXPECT_THROW(check_grid_size(0, 5, "empty"), Error);
}

TEST(Limits, RefusesAbsurdVolumesBeforeAllocating) {
  try {
    check_volume_size(100000, 100000, 100000, "huge.3dmap");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kTooLarge);
    const std::string message = e.what();
    EXPECT_NE(message.find("huge.3dmap"), std::string::npos);
    EXPECT_NE(message.find(std::to_string(kVolumePlanBytesPerVoxel) + " bytes per voxel"),
              std::string::npos);
  }
  // Sides whose product overflows 64 bits must be refused too, not wrap round to a small count.
  EXPECT_THROW(check_volume_size(std::int64_t{1} << 30, std::int64_t{1} << 30,
                                 std::int64_t{1} << 30, "wrap"),
               Error);
  EXPECT_THROW(check_volume_size(0, 5, 5, "empty"), Error);
  EXPECT_THROW(check_volume_size(5, 5, -1, "negative"), Error);
}

// The limit is exactly max_plan_voxels(): one voxel more is refused, and the limit times the
// per-voxel figure fits in the machine's memory.
TEST(Limits, VolumeLimitIsMemoryOverBytesPerVoxel) {
  const std::uint64_t limit = max_plan_voxels();
  const std::uint64_t memory = physical_memory_bytes();
  if (memory > 0) {
    EXPECT_LE(limit * kVolumePlanBytesPerVoxel, memory);
  }
  // Split the limit over three sides so no side exceeds 2^30.
  const auto side = static_cast<std::int64_t>(std::cbrt(static_cast<double>(limit))) - 1;
  const std::int64_t layers = static_cast<std::int64_t>(limit) / (side * side);
  EXPECT_NO_THROW(check_volume_size(side, side, layers, "at the limit"));
  EXPECT_THROW(check_volume_size(side, side, layers + 1, "over the limit"), Error);
  EXPECT_NO_THROW(check_volume_size(128, 128, 128, "small"));
}

}  // namespace
}  // namespace ghpf
