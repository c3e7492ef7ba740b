// SPDX-License-Identifier: Apache-2.0
// Refusing, before any work, a command line whose outputs would overwrite one of its inputs or
// one another (docs/cli.md, "Outputs").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ghpf::cli {

/// A file a command reads or writes, with the option that names it ("--map", "--path (sidecar)";
/// "" for an input that needs no name: "the input 'x.pgm'").
struct NamedFile {
  std::string option;
  std::filesystem::path path;
};

/// The files a map reads: `map` itself, the image a nav2 YAML names, the sidecar of a `.npy`.
/// Never throws: a YAML that cannot be read yields only itself (the loader reports it later).
std::vector<NamedFile> map_input_files(const std::filesystem::path& map,
                                       const std::string& option = "--map");

/// Error(kUsage), naming both options, if an output is the same file as an input or as another
/// output. Two names are the same file if their real paths agree (symbolic links and `..`
/// resolved) or, both existing, they share device and inode (hard links).
void check_no_overwrite(const std::vector<NamedFile>& inputs,
                        const std::vector<NamedFile>& outputs);

}  // namespace ghpf::cli
