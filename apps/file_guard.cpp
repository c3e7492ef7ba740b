// SPDX-License-Identifier: Apache-2.0
#include "file_guard.hpp"

#include <sys/stat.h>

#include <optional>
#include <system_error>
#include <utility>

#include "cli_values.hpp"
#include "ghpf/error.hpp"
#include "ghpf/io/nav2_map.hpp"
#include "ghpf/io/npy.hpp"

namespace ghpf::cli {
namespace {

namespace fs = std::filesystem;

/// What makes two names one file: the real path, and device + inode when it exists.
struct Identity {
  fs::path real;
  std::optional<std::pair<dev_t, ino_t>> inode;
};

Identity identity_of(const fs::path& file) {
  std::error_code ec;
  Identity id;
  // weakly_canonical resolves the links of the part that exists; a new output's name is kept.
  id.real = fs::weakly_canonical(fs::absolute(file, ec), ec);
  if (ec) id.real = fs::absolute(file, ec).lexically_normal();
  struct stat st {};
  if (::stat(file.c_str(), &st) == 0) id.inode = std::make_pair(st.st_dev, st.st_ino);
  return id;
}

bool same_file(const Identity& a, const Identity& b) {
  return a.real == b.real || (a.inode && b.inode && *a.inode == *b.inode);
}

std::string quoted(const fs::path& file) {
  // Appended piece by piece: GCC 12's -Wrestrict misfires on "'" + std::string temporaries.
  std::string text(1, '\'');
  text += file.string();
  text += '\'';
  return text;
}

}  // namespace

std::vector<NamedFile> map_input_files(const fs::path& map, const std::string& option) {
  // An unnamed input (option "") stays unnamed for its image and sidecar too.
  const auto also = [&option](const char* what) {
    return option.empty() ? option : option + " (" + what + ")";
  };
  std::vector<NamedFile> files{{option, map}};
  const std::string ext = lower_extension(map);
  if (ext == ".yaml" || ext == ".yml") {
    try {
      files.push_back({also("its image"), io::read_nav2_yaml(map).image});
    } catch (const std::exception&) {
      // Not readable as a nav2 YAML: loading the map will say why.
    }
  } else if (ext == ".npy") {
    files.push_back({also("sidecar"), io::sidecar_path(map)});
  }
  return files;
}

void check_no_overwrite(const std::vector<NamedFile>& inputs,
                        const std::vector<NamedFile>& outputs) {
  std::vector<Identity> written;
  written.reserve(outputs.size());
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const NamedFile& out = outputs[k];
    const Identity id = identity_of(out.path);
    for (std::size_t m = 0; m < k; ++m) {
      if (same_file(id, written[m])) {
        throw Error(ErrorCode::kUsage,
                    out.option + " and " + outputs[m].option + " both write " + quoted(out.path));
      }
    }
    for (const NamedFile& in : inputs) {
      if (same_file(id, identity_of(in.path))) {
        throw Error(ErrorCode::kUsage,
                    out.option + " " + quoted(out.path) + " would overwrite the input " +
                        (in.option.empty() ? "" : in.option + " ") + quoted(in.path));
      }
    }
    written.push_back(id);
  }
}

}  // namespace ghpf::cli
