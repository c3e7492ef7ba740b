// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ghpf/error.hpp"
#include "ghpf/limits.hpp"
#include "ghpf/validate.hpp"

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

}  // namespace
}  // namespace ghpf
