// Model files: model.yaml text through LearnedModel::load's parsing and validation, beside the shipped planar2
// weights.safetensors (the weights parser is fuzzed by fuzz_safetensors). A model
// it accepts must answer a goal function. Seeds: the shipped model.yaml files and variants.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "c2g/learning/learned_model.hpp"
#include "fuzz_util.hpp"

using namespace c2g;
namespace fs = std::filesystem;

namespace {

std::string model_dir() {
  const fs::path dir = fs::temp_directory_path() / ("c2g_fuzz_model_" + std::to_string(getpid()));
  fs::create_directories(dir);
  fs::remove(dir / "weights.safetensors");
  fs::create_symlink(fuzz::source_path("models/planar2/weights.safetensors"), dir / "weights.safetensors");
  return dir.string();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto planar = fuzz::shipped_robot("planar2");
  static const std::string dir = model_dir();
  {
    std::ofstream out(dir + "/model.yaml", std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  fuzz::expect_clean([&] { LearnedModel::load(dir, *planar); });
  return 0;
}
