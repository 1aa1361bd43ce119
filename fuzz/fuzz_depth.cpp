// Overhead depth images: bytes through OpenCV's decoder and our projection onto the robot's voxel grid. An input
// that ends in a 100-byte trailer ("OPTS" + 12 little-endian doubles: fx, fy, cx, cy, cam_pos xyz, cam_rpy xyz,
// resolution, max_range) sets the camera too, the way a request's fields do; otherwise a fixed camera 1 m above the
// table looking down is used. Seeds: small 16-bit depth PNGs, with and without the trailer.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "c2g/workspace/workspace_source.hpp"
#include "fuzz_util.hpp"

using namespace c2g;

namespace {

constexpr std::size_t kTrailer = 4 + 12 * sizeof(double);

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto planar = fuzz::shipped_robot("planar2");
  static const auto arm3 = fuzz::shipped_robot("arm3");
  SourceParams opt;
  opt.fx = opt.fy = 64;
  opt.cx = opt.cy = 32;
  opt.cam_pos = {0.5, 0.5, 1.0};
  opt.depth_resolution = 0.02;
  std::size_t image_size = size;
  if (size >= kTrailer && std::memcmp(data + size - kTrailer, "OPTS", 4) == 0) {
    double v[12];
    std::memcpy(v, data + size - kTrailer + 4, sizeof(v));
    opt.fx = v[0], opt.fy = v[1], opt.cx = v[2], opt.cy = v[3];
    opt.cam_pos = {v[4], v[5], v[6]};
    opt.cam_rpy = {v[7], v[8], v[9]};
    opt.depth_resolution = v[10], opt.max_range = v[11];
    image_size = size - kTrailer;
  }
  const std::vector<uint8_t> bytes(data, data + image_size);
  fuzz::expect_clean([&] { workspace_from_depth(bytes, *arm3, opt, "fuzz.depth.png"); });
  fuzz::expect_clean([&] { workspace_from_depth(bytes, *planar, opt, "fuzz.depth.png"); });
  return 0;
}
