// OctoMap files: .bt (binary) and .ot (full) bytes through OctoMap's reader and our crop to the robot's reach.
// Seeds: small .bt and .ot files written by OctoMap.
#include <cstddef>
#include <cstdint>

#include "c2g/workspace/workspace_source.hpp"
#include "fuzz_util.hpp"

using namespace c2g;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto planar = fuzz::shipped_robot("planar2");
  static const auto arm3 = fuzz::shipped_robot("arm3");
  const std::vector<uint8_t> bytes(data, data + size);
  fuzz::expect_clean([&] { workspace_from_octomap(bytes, *arm3, "fuzz.bt"); });
  fuzz::expect_clean([&] { workspace_from_octomap(bytes, *planar, "fuzz.bt"); });
  return 0;
}
