// SPDX-License-Identifier: Apache-2.0
// Fuzz harness: read_path: a path as JSON (ghpf.path/1) or CSV; the first byte picks which.
#include "ghpf/io/path_io.hpp"

#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ghpf::fuzz::as_text(data, size);
  if (size == 0) return 0;
  const bool json = (data[0] & 1) != 0;
  const std::string_view rest = text.substr(1);
  ghpf::fuzz::expect_ghpf_errors_only(
      [&] { ghpf::io::read_path(ghpf::fuzz::as_file(rest, json ? ".json" : ".csv")); });
  return 0;
}
