#pragma once
// Image files: decoding of workspace and depth images (PNG through libpng, JPEG through libjpeg-turbo, Netpbm PGM/PPM)
// and PNG encoding of the rendered figures. OpenCV's imgcodecs is not linked: in Debian it loads GDAL, GDCM and about
// 120 further shared libraries into every process that links it (docs/design.md, facts).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace c2g {

enum class ImageDepth { kGray8, kGray16 };

struct DecodedImage {
  int rows = 0, cols = 0;
  std::vector<uint8_t> gray8;    // kGray8: rows x cols, row-major
  std::vector<uint16_t> gray16;  // kGray16: rows x cols, row-major
};

// kGray8: any PNG (colour and palette images converted with OpenCV's weights 0.299 R + 0.587 G + 0.114 B, alpha
// dropped, 16-bit samples cut to their high byte), JPEG, or 8-bit PGM/PPM. kGray16: a 16-bit single-channel PNG or
// PGM, values kept. Throws InputError naming `name` and the problem: corrupt, truncated, unknown format, the wrong
// depth, or a side above max_side (checked from the header, before the pixels are allocated).
DecodedImage decode_image(const std::vector<uint8_t>& bytes, ImageDepth depth, int max_side, const std::string& name);

// PNG bytes of `rows` rows of 8-bit grey (channels 1), 8-bit BGR (channels 3, OpenCV's order) or 16-bit grey
// (channels 1, bits 16, native byte order); `stride` bytes from one row to the next.
std::vector<uint8_t> encode_png(const void* pixels, int rows, int cols, int channels, int bits, std::size_t stride);
// encode_png into a file; throws InputError when it cannot be written.
void write_png(const std::string& path, const void* pixels, int rows, int cols, int channels, int bits,
               std::size_t stride);

}  // namespace c2g
