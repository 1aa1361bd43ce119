// Overhead images: any bytes through OpenCV's decoder and our conversion to a workspace, for the planar arm and for
// arm3 (extruded boxes on its table). Seeds: small PNG, PGM and BMP files.
#include <cstddef>
#include <cstdint>

#include "c2g/workspace/workspace_source.hpp"
#include "fuzz_util.hpp"

using namespace c2g;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const auto planar = fuzz::shipped_robot("planar2");
  static const auto arm3 = fuzz::shipped_robot("arm3");
  const std::vector<uint8_t> bytes(data, data + size);
  SourceParams opt;
  fuzz::expect_clean([&] {
    const Workspace ws = workspace_from_image(bytes, *planar, opt, "fuzz.png");
    if (ws.occupied.size() != static_cast<std::size_t>(ws.size.prod())) std::abort();
  });
  opt.extrude = 0.1;
  fuzz::expect_clean([&] { workspace_from_image(bytes, *arm3, opt, "fuzz.png"); });
  return 0;
}
