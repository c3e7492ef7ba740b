// SPDX-License-Identifier: Apache-2.0
// Fuzz harness: read_starts: the `ghpf plan --starts` file of x,y lines.
#include "starts_file.hpp"

#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ghpf::fuzz::as_text(data, size);
  ghpf::fuzz::expect_ghpf_errors_only(
      [&] { ghpf::cli::read_starts(ghpf::fuzz::as_file(text, ".txt").string()); });
  return 0;
}
