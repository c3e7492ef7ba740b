// SPDX-License-Identifier: Apache-2.0
// Fuzz harness: read_vtk_fitness: legacy VTK structured points, ASCII or binary.
#include "ghpf/io/vtk.hpp"

#include "fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = ghpf::fuzz::as_text(data, size);
  ghpf::fuzz::expect_ghpf_errors_only(
      [&] { ghpf::io::read_vtk_fitness(ghpf::fuzz::as_file(text, ".vtk")); });
  return 0;
}
