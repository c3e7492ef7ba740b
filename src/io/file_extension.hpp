// SPDX-License-Identifier: Apache-2.0
// A path's extension in lower case (".PNG" -> ".png"): how every reader picks a format.
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

namespace ghpf::io::detail {

inline std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace ghpf::io::detail
