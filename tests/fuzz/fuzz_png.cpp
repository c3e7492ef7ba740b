// SPDX-License-Identifier: Apache-2.0
// Fuzz harness: decode_png: libpng behind ghpf's checks (size limit before decoding), in memory.
#include "image_codecs.hpp"

#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ghpf::fuzz::as_text(data, size);
  ghpf::fuzz::expect_ghpf_errors_only([&] { ghpf::io::detail::decode_png(text, "fuzz.png"); });
  return 0;
}
