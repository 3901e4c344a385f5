// A main for the fuzz targets without libFuzzer (g++): runs each file, or
// every file of each directory, through LLVMFuzzerTestOneInput once.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "io/text_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::size_t runs = 0;
  for (int a = 1; a < argc; ++a) {
    std::vector<fs::path> files;
    if (fs::is_directory(argv[a]))
      for (const auto& e : fs::recursive_directory_iterator(argv[a]))
        if (e.is_regular_file()) files.push_back(e.path());
    if (fs::is_regular_file(argv[a])) files.push_back(argv[a]);
    std::sort(files.begin(), files.end());
    for (const fs::path& p : files) {
      std::string bytes, err;
      if (!polyaudit::read_text_file(p.string(), &bytes, &err)) {
        std::fprintf(stderr, "replay: %s\n", err.c_str());
        return 2;
      }
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++runs;
    }
  }
  std::printf("replay: %zu inputs run\n", runs);
  return runs ? 0 : 1;
}
