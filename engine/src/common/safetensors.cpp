#include "c2g/common/safetensors.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "c2g/common/status.hpp"

namespace c2g {

namespace {

static_assert(sizeof(float) == 4 && std::numeric_limits<float>::is_iec559, "safetensors F32 is IEEE-754 binary32");

int64_t element_count(const std::vector<int64_t>& shape) {
  int64_t n = 1;
  for (int64_t s : shape) n *= s;
  return n;
}

}  // namespace

void write_safetensors(const std::string& path, const NamedTensors& tensors) {
  nlohmann::json header = nlohmann::json::object();
  std::size_t offset = 0;
  for (const auto& [name, t] : tensors) {
    if (static_cast<int64_t>(t.data.size()) != element_count(t.shape))
      throw InputError("tensor '" + name + "' has " + std::to_string(t.data.size()) + " values for its shape");
    const std::size_t bytes = t.data.size() * sizeof(float);
    header[name] = {{"dtype", "F32"}, {"shape", t.shape}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  std::string text = header.dump();
  text.append((8 - text.size() % 8) % 8, ' ');  // the format allows trailing spaces; keeps the data 8-aligned
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError("cannot write " + tmp);
    const uint64_t n = text.size();
    unsigned char len[8];
    for (int i = 0; i < 8; ++i) len[i] = static_cast<unsigned char>(n >> (8 * i));
    out.write(reinterpret_cast<const char*>(len), 8);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    for (const auto& [name, t] : tensors)  // std::map: the same (sorted) order as the offsets above
      out.write(reinterpret_cast<const char*>(t.data.data()), static_cast<std::streamsize>(t.data.size() * 4));
    if (!out) throw InputError("failed writing " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

MappedTensors::MappedTensors(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError("cannot read " + path);
  struct stat st {};
  if (::fstat(fd, &st) != 0 || st.st_size < 8) {
    ::close(fd);
    throw InputError(path + ": too short for safetensors");
  }
  size_ = static_cast<std::size_t>(st.st_size);
  base_ = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (base_ == MAP_FAILED) {
    base_ = nullptr;
    throw InputError("cannot map " + path);
  }
  try {
    const auto* bytes = static_cast<const unsigned char*>(base_);
    uint64_t n = 0;
    for (int i = 0; i < 8; ++i) n |= static_cast<uint64_t>(bytes[i]) << (8 * i);
    if (n > size_ - 8 || n > (100u << 20))
      throw InputError(path + ": header length " + std::to_string(n) + " is invalid");
    const uint64_t data_bytes = size_ - 8 - n;
    const unsigned char* data = bytes + 8 + n;
    nlohmann::json header;
    try {
      header = nlohmann::json::parse(bytes + 8, bytes + 8 + n);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path + ": the header is not JSON: " + e.what());
    }
    if (!header.is_object()) throw InputError(path + ": the header is not a JSON object");
    for (const auto& [name, v] : header.items()) {
      if (name == "__metadata__") continue;
      View t;
      uint64_t begin = 0, end = 0;
      try {
        if (v.at("dtype").get<std::string>() != "F32")
          throw InputError(path + ": tensor '" + name + "' is " + v.at("dtype").get<std::string>() + ", not F32");
        t.shape = v.at("shape").get<std::vector<int64_t>>();
        const auto offsets = v.at("data_offsets").get<std::vector<uint64_t>>();
        if (offsets.size() != 2) throw InputError(path + ": tensor '" + name + "': data_offsets needs two numbers");
        begin = offsets[0];
        end = offsets[1];
      } catch (const nlohmann::json::exception& e) {
        throw InputError(path + ": tensor '" + name + "': " + e.what());
      }
      int64_t count = 1;
      for (int64_t s : t.shape) {
        if (s < 0 || (s > 0 && count > (int64_t{1} << 40) / s))
          throw InputError(path + ": tensor '" + name + "' has an invalid shape");
        count *= s;
      }
      if (begin > end || end > data_bytes || end - begin != static_cast<uint64_t>(count) * 4)
        throw InputError(path + ": tensor '" + name + "' lies outside the file or does not match its shape");
      if (reinterpret_cast<std::uintptr_t>(data + begin) % alignof(float) != 0)
        throw InputError(path + ": tensor '" + name + "' is not 4-byte aligned in the file");
      t.data = reinterpret_cast<const float*>(data + begin);
      t.count = static_cast<std::size_t>(count);
      views_.emplace(name, std::move(t));
    }
  } catch (...) {
    ::munmap(base_, size_);
    throw;
  }
}

MappedTensors::~MappedTensors() {
  if (base_) ::munmap(base_, size_);
}

const MappedTensors::View* MappedTensors::find(const std::string& name) const {
  const auto it = views_.find(name);
  return it == views_.end() ? nullptr : &it->second;
}

NamedTensors read_safetensors(const std::string& path) {
  const MappedTensors mapped(path);
  NamedTensors out;
  for (const auto& [name, v] : mapped.all()) out.emplace(name, FloatTensor{v.shape, {v.data, v.data + v.count}});
  return out;
}

}  // namespace c2g
