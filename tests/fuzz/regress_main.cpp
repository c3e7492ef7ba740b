// SPDX-License-Identifier: Apache-2.0
// Without libFuzzer (the GCC trees): runs a harness once on each file or on each file of each
// folder given, so the seeds and every regression input (tests/fuzz/regressions) run in ctest.
#include <sys/resource.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int k = 1; k < argc; ++k) {
    const fs::path arg = argv[k];
    if (!fs::exists(arg)) {
      std::fprintf(stderr, "%s: no such file or folder\n", argv[k]);
      return 2;
    }
    if (fs::is_directory(arg)) {
      for (const auto& entry : fs::recursive_directory_iterator(arg)) {
        if (entry.is_regular_file()) files.push_back(entry.path());
      }
    } else {
      files.push_back(arg);
    }
  }
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  // libFuzzer fails a run above -rss_limit_mb (scripts/fuzz.sh: 2048); without it the
  // out-of-memory findings would pass here, so the peak is checked too (1 GiB: the inputs are
  // small; ASan's own overhead stays far below).
  struct rusage usage {};
  ::getrusage(RUSAGE_SELF, &usage);
  const long peak_mib = usage.ru_maxrss / 1024;
  std::printf("ran %zu inputs, peak %ld MiB\n", files.size(), peak_mib);
  if (peak_mib > 1024) {
    std::fprintf(stderr, "peak resident memory %ld MiB exceeds 1024 MiB\n", peak_mib);
    return 1;
  }
  return 0;
}
