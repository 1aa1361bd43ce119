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

// A safetensors file mapped into memory (read-only), its tensors validated and indexed: the model loader builds its
// layers straight from the mapping (no intermediate copy of a 37 MB file).
class MappedTensors {
 public:
  struct View {
    std::vector<int64_t> shape;
    const float* data = nullptr;
    std::size_t count = 0;
  };
  // Throws InputError naming the file and the problem (as read_safetensors).
  explicit MappedTensors(const std::string& path);
  ~MappedTensors();
  MappedTensors(const MappedTensors&) = delete;
  MappedTensors& operator=(const MappedTensors&) = delete;
  const View* find(const std::string& name) const;
  const std::map<std::string, View>& all() const { return views_; }

 private:
  void* base_ = nullptr;
  std::size_t size_ = 0;
  std::map<std::string, View> views_;
};

// Writes atomically (a temporary file, then a rename); throws InputError when the file cannot be written.
void write_safetensors(const std::string& path, const NamedTensors& tensors);
// Reads every tensor; throws InputError naming the file and the problem on a missing, truncated or malformed file,
// or a tensor of another dtype than F32.
NamedTensors read_safetensors(const std::string& path);

}  // namespace c2g
