#pragma once
// Named float32 tensors in the safetensors format (https://huggingface.co/docs/safetensors): an 8-byte little-endian
// header length, a JSON header {name: {dtype, shape, data_offsets}}, then the raw data. The trained models' weights
// are kept in it so that the query path reads them without LibTorch; NumPy reads it in a few lines too.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace c2g {

struct FloatTensor {
  std::vector<int64_t> shape;
  std::vector<float> data;  // row-major (C order)
};
using NamedTensors = std::map<std::string, FloatTensor>;

// Writes atomically (a temporary file, then a rename); throws InputError when the file cannot be written.
void write_safetensors(const std::string& path, const NamedTensors& tensors);
// Reads every tensor; throws InputError naming the file and the problem on a missing, truncated or malformed file,
// or a tensor of another dtype than F32.
NamedTensors read_safetensors(const std::string& path);

}  // namespace c2g
