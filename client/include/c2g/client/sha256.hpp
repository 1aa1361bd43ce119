#pragma once
// SHA-256, for content-derived workspace ids (no crypto library dependency for one hash).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace c2g {

class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t n);
  void update(const std::string& s) { update(s.data(), s.size()); }
  std::array<uint8_t, 32> digest();
  std::string hex_digest();

 private:
  void block(const uint8_t* p);
  uint32_t h_[8];
  uint8_t buf_[64];
  std::size_t buf_len_ = 0;
  uint64_t total_ = 0;
};

}  // namespace c2g
