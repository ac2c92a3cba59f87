// SPDX-License-Identifier: MIT
// The normal build's stand-in for libFuzzer's driver: runs LLVMFuzzerTestOneInput on every
// file of the directories (or files) given, in name order, so ctest replays each committed
// corpus input and crasher as a regression test.  A target reports a violated contract by
// aborting (fuzz_support.hpp), which fails the test; a directory that does not exist (no
// crasher committed yet) is skipped.  Prints the inputs run and the slowest one.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const fs::path p = argv[i];
    if (fs::is_directory(p)) {
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file()) inputs.push_back(e.path());
    } else if (fs::is_regular_file(p)) {
      inputs.push_back(p);
    } else {
      std::printf("replay: %s does not exist, skipped\n", argv[i]);
    }
  }
  std::sort(inputs.begin(), inputs.end());
  double slowest = 0, total = 0;
  std::string slowest_name;
  for (const auto& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto t0 = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    total += s;
    if (s > slowest) slowest = s, slowest_name = p.string();
  }
  std::printf("replay: %zu inputs in %.3f s (slowest %.3f s: %s)\n", inputs.size(), total, slowest,
              slowest_name.c_str());
  return 0;
}
