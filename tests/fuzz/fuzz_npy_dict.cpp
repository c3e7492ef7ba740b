// SPDX-License-Identifier: Apache-2.0
// Fuzz harness: parse_npy_dict: the Python-literal dict of a .npy header, in memory.
#include "npy_header.hpp"

#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ghpf::fuzz::as_text(data, size);
  ghpf::fuzz::expect_ghpf_errors_only([&] { ghpf::io::detail::parse_npy_dict(text, "fuzz.npy"); });
  return 0;
}
