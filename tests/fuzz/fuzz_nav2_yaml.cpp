// SPDX-License-Identifier: Apache-2.0
// Fuzz harness: read_nav2_yaml: the nav2 map_server YAML keys and their rules.
#include "ghpf/io/nav2_map.hpp"

#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ghpf::fuzz::as_text(data, size);
  ghpf::fuzz::expect_ghpf_errors_only(
      [&] { ghpf::io::read_nav2_yaml(ghpf::fuzz::as_file(text, ".yaml")); });
  return 0;
}
