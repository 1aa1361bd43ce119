// Model weights: weights.safetensors bytes through read_safetensors (header length, JSON header, offsets and shapes
// against the file's size). A file it accepts must hold exactly the values its shapes promise. Seeds: small valid
// files of the shipped tensors' kinds (corpus/safetensors/).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "c2g/common/safetensors.hpp"
#include "fuzz_util.hpp"

using namespace c2g;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("c2g_fuzz_st_" + std::to_string(getpid()))).string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  fuzz::expect_clean([&] {
    for (const auto& [name, t] : read_safetensors(path)) {
      int64_t n = 1;
      for (int64_t s : t.shape) n *= s;
      if (n != static_cast<int64_t>(t.data.size())) std::abort();
    }
  });
  return 0;
}
