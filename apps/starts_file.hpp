// SPDX-License-Identifier: Apache-2.0
// `ghpf plan --starts FILE`: many starts, one per line (docs/formats.md, "Starts").
#pragma once

#include <string>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::cli {

/// A start and the line of the file it came from (from 1).
template <int D>
struct BasicStartLine {
  Vec<D> point{};  ///< world metres
  int line = 0;
};
using StartLine = BasicStartLine<2>;

/// Reads `x,y` lines in world metres (`x,y,z` for D = 3, a volume); blank lines and lines
/// starting with '#' are skipped, and an `x,y` (`x,y,z`) header may come first. Error(kIo) if
/// the file cannot be read, Error(kFormat) naming the file and the line for anything else, or
/// for a file with no start at all.
template <int D = 2>
std::vector<BasicStartLine<D>> read_starts(const std::string& file);

}  // namespace ghpf::cli
