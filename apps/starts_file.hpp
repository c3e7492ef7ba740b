// SPDX-License-Identifier: Apache-2.0
// `ghpf plan --starts FILE`: many starts, one per line (docs/formats.md, "Starts").
#pragma once

#include <string>
#include <vector>

#include "ghpf/grid/grid.hpp"

namespace ghpf::cli {

/// A start and the line of the file it came from (from 1).
struct StartLine {
  Vec2 point{};  ///< world metres
  int line = 0;
};

/// Reads `x,y` lines in world metres; blank lines and lines starting with '#' are skipped, and
/// an `x,y` header may come first. Error(kIo) if the file cannot be read, Error(kFormat)
/// naming the file and the line for anything else, or for a file with no start at all.
std::vector<StartLine> read_starts(const std::string& file);

}  // namespace ghpf::cli
