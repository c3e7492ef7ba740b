// SPDX-License-Identifier: Apache-2.0
// Fuzz harness: read_movingai_3dmap: the MovingAI voxel map.
#include "ghpf/io/movingai3d.hpp"

#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ghpf::fuzz::as_text(data, size);
  ghpf::fuzz::expect_ghpf_errors_only(
      [&] { ghpf::io::read_movingai_3dmap(ghpf::fuzz::as_file(text, ".3dmap")); });
  return 0;
}
