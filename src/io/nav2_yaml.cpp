// SPDX-License-Identifier: Apache-2.0
// The nav2 map_server YAML, read with the keys and rules of nav2's loadMapYaml (map_io.cpp).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "ghpf/io/atomic_file.hpp"
#include "ghpf/io/nav2_map.hpp"
#include "io_error.hpp"

namespace ghpf::io {
namespace {

namespace fs = std::filesystem;

// Reads one key, turning yaml-cpp's exceptions into one-line errors naming the file, key and line.
class YamlKeys {
 public:
  YamlKeys(const YAML::Node& doc, const fs::path& file) : doc_(doc), file_(file) {}

  bool has(const char* key) const { return static_cast<bool>(doc_[key]); }

  template <class T>
  T get(const char* key, const char* expected) const {
    const YAML::Node node = doc_[key];
    if (!node) detail::fail(ErrorCode::kFormat, file_, std::string("missing key '") + key + "'");
    // yaml-cpp turns an empty value into the string "null"; an empty value is never valid here.
    if (node.IsNull()) bad_value(key, node, expected);
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      bad_value(key, node, expected);
    }
  }

  double get_finite(const char* key) const {
    const double value = get<double>(key, "a number");
    if (!std::isfinite(value)) {
      detail::fail_at(ErrorCode::kInvalidMap, file_, line_of(key),
                      std::string("key '") + key + "' must be a finite number");
    }
    return value;
  }

  [[noreturn]] void bad_value(const char* key, const YAML::Node& node, const char* expected) const {
    const std::string shown = node.IsScalar()     ? "'" + printable(node.Scalar(), kEchoBytes) + "'"
                              : node.IsNull()     ? std::string("nothing")
                              : node.IsSequence() ? std::string("a list")
                                                  : std::string("a mapping");
    detail::fail_at(ErrorCode::kFormat, file_, line_of(key),
                    std::string("key '") + key + "' must be " + expected + ", got " + shown);
  }

  // The 1-based line of `key` itself: an empty value's own mark points past the key's line.
  long line_of(const char* key) const {
    for (const auto& entry : doc_) {
      if (entry.first.IsScalar() && entry.first.Scalar() == key) return entry.first.Mark().line + 1;
    }
    return 0;
  }

 private:
  const YAML::Node& doc_;
  const fs::path& file_;
};

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

Nav2Mode parse_mode(const YamlKeys& keys, const fs::path& yaml) {
  // nav2: an absent mode is trinary; the name is compared case-insensitively.
  if (!keys.has("mode")) return Nav2Mode::kTrinary;
  const std::string given = keys.get<std::string>("mode", "one of trinary, scale, raw");
  const std::string name = lowercase(given);
  if (name == "trinary") return Nav2Mode::kTrinary;
  if (name == "scale") return Nav2Mode::kScale;
  if (name == "raw") return Nav2Mode::kRaw;
  detail::fail_at(ErrorCode::kFormat, yaml, keys.line_of("mode"),
                  "key 'mode' is '" + given + "'; expected trinary, scale or raw");
}

bool parse_negate(const YamlKeys& keys, const YAML::Node& doc, const fs::path& yaml) {
  if (!keys.has("negate")) detail::fail(ErrorCode::kFormat, yaml, "missing key 'negate'");
  // nav2 reads negate as an int (non-zero = true) and, failing that, as a bool.
  const YAML::Node node = doc["negate"];
  try {
    return node.as<int>() != 0;
  } catch (const YAML::Exception&) {
  }
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    keys.bad_value("negate", node, "0, 1, true or false");
  }
}

}  // namespace

Nav2MapInfo read_nav2_yaml(const fs::path& yaml) {
  const std::string text = read_file(yaml);
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    detail::fail_at(ErrorCode::kFormat, yaml, e.mark.line + 1, "invalid YAML: " + e.msg);
  }
  if (!doc.IsMap()) {
    detail::fail(ErrorCode::kFormat, yaml, "expected a YAML mapping of map_server keys");
  }
  const YamlKeys keys(doc, yaml);
  Nav2MapInfo info;

  const std::string image = keys.get<std::string>("image", "a file name");
  if (image.empty()) {
    detail::fail_at(ErrorCode::kFormat, yaml, keys.line_of("image"), "key 'image' is empty");
  }
  // A NUL ("a\0b.pgm" in double quotes) would cut the name when the file is opened: another file.
  if (image.find('\0') != std::string::npos) {
    detail::fail_at(ErrorCode::kFormat, yaml, keys.line_of("image"),
                    "key 'image' holds a NUL byte; a file name cannot");
  }
  // As nav2: a relative image name is relative to the YAML file's folder.
  const fs::path image_path(image);
  info.image = image_path.is_absolute() ? image_path : yaml.parent_path() / image_path;

  info.resolution = keys.get_finite("resolution");
  if (!(info.resolution > 0.0)) {
    detail::fail_at(ErrorCode::kInvalidMap, yaml, keys.line_of("resolution"),
                    "key 'resolution' must be positive (metres per cell)");
  }

  const auto origin = keys.get<std::vector<double>>("origin", "a list [x, y, yaw]");
  if (origin.size() != 3) {
    detail::fail_at(
        ErrorCode::kFormat, yaml, keys.line_of("origin"),
        "key 'origin' must have 3 elements [x, y, yaw], not " + std::to_string(origin.size()));
  }
  if (!std::all_of(origin.begin(), origin.end(), [](double v) { return std::isfinite(v); })) {
    detail::fail_at(ErrorCode::kInvalidMap, yaml, keys.line_of("origin"),
                    "key 'origin' must hold finite numbers");
  }
  info.origin = {origin[0], origin[1]};
  info.yaw = origin[2];

  // nav2 requires both thresholds and negate; it has no defaults for them when loading.
  info.free_thresh = keys.get_finite("free_thresh");
  info.occupied_thresh = keys.get_finite("occupied_thresh");
  // nav2's loader takes any thresholds; its saver (checkSaveParameters) refuses what makes the
  // trinary/scale rules meaningless: free below 0, occupied above 1, free not below occupied.
  // A map with such thresholds would be read as all free, all unknown or all occupied.
  if (info.free_thresh < 0.0 || info.free_thresh > 1.0) {
    detail::fail_at(ErrorCode::kFormat, yaml, keys.line_of("free_thresh"),
                    "key 'free_thresh' must lie in [0, 1], got " + number_text(info.free_thresh));
  }
  if (info.occupied_thresh < 0.0 || info.occupied_thresh > 1.0) {
    detail::fail_at(
        ErrorCode::kFormat, yaml, keys.line_of("occupied_thresh"),
        "key 'occupied_thresh' must lie in [0, 1], got " + number_text(info.occupied_thresh));
  }
  if (!(info.free_thresh < info.occupied_thresh)) {
    detail::fail_at(ErrorCode::kFormat, yaml, keys.line_of("free_thresh"),
                    "key 'free_thresh' (" + number_text(info.free_thresh) +
                        ") must be below 'occupied_thresh' (" + number_text(info.occupied_thresh) +
                        ")");
  }
  info.mode = parse_mode(keys, yaml);
  info.negate = parse_negate(keys, doc, yaml);
  return info;
}

}  // namespace ghpf::io
