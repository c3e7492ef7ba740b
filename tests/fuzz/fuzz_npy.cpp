// SPDX-License-Identifier: Apache-2.0
// Fuzz harness: read_npy: a whole .npy file (magic, version, header length, dict, data size).
#include "ghpf/io/npy.hpp"

#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ghpf::fuzz::as_text(data, size);
  ghpf::fuzz::expect_ghpf_errors_only(
      [&] { ghpf::io::read_npy(ghpf::fuzz::as_file(text, ".npy")); });
  return 0;
}
