// SPDX-License-Identifier: Apache-2.0
// Option values that CLI11 cannot check alone: "X,Y" pairs and output file names.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include "ghpf/grid/grid.hpp"

namespace ghpf::cli {

/// A whole number from 0 to 2147483647 (what an `int` option holds). CLI11's own checks print
/// "not in range 0 to 1.79769e+308" and, past the int range, "Could not convert"; this says
/// "must be a whole number from 0 to 2147483647, got '-3'".
extern const CLI::Validator kCount;

/// A finite number >= 0, said as plainly ("must be a number >= 0, got '-1'").
extern const CLI::Validator kNonNegative;

/// Refuses an empty value (`--drift ""` would otherwise read as the option not given).
extern const CLI::Validator kNotEmpty;

/// `s` without leading and trailing white space.
std::string_view trim(std::string_view s);

/// "X,Y" in metres (finite numbers, spaces allowed around them). Error(kUsage) naming `option`.
Vec2 parse_point(std::string_view text, std::string_view option);

/// "I,J" as integers (column, row from the south). Error(kUsage) naming `option`.
CellIndex parse_cell(std::string_view text, std::string_view option);

/// "X,Y,Z" in metres, for volumes. Error(kUsage) naming `option`.
Vec3 parse_point3(std::string_view text, std::string_view option);

/// "I,J,K" as integers (column, row from the south, layer from the bottom). Error(kUsage).
VoxelIndex parse_voxel(std::string_view text, std::string_view option);

/// Checks, before any work is done, that `file` can be written as the output of `option`: its
/// extension is one of `extensions` (lower case, with the dot; compared case-insensitively) or
/// Error(kUsage); its folder exists and `file` is not a folder, or Error(kIo).
void check_output_file(const std::filesystem::path& file, std::string_view option,
                       std::initializer_list<std::string_view> extensions);

/// Lower-case extension with the dot (".json"), "" if none.
std::string lower_extension(const std::filesystem::path& file);

}  // namespace ghpf::cli
