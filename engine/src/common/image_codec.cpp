#include "c2g/common/image_codec.hpp"

#include <jpeglib.h>
#include <png.h>

#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "c2g/common/status.hpp"

namespace c2g {

namespace {

// libpng and libjpeg report errors by longjmp: the decoders below construct no C++ object after their setjmp, and
// the buffers they fill are sized before it.
struct CodecError {
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX > 200 ? JMSG_LENGTH_MAX : 200] = "";
  // Refusals every format words the same way (decode_image turns them into the messages below).
  enum class Kind { kCorrupt, kWrongDepth, kTooLarge } kind = Kind::kCorrupt;
  unsigned long width = 0, height = 0;  // kTooLarge
};

std::string too_large(const std::string& name, unsigned long w, unsigned long h, int max_side) {
  return name + ": image is " + std::to_string(w) + "x" + std::to_string(h) + " pixels, above the limit of " +
         std::to_string(max_side) + " per side";
}

std::string wrong_depth(const std::string& name) {
  return name + ": not a 16-bit single-channel image (a 16-bit grey PNG, or a PGM with maximum value 65535)";
}

// ---- PNG ----

struct PngSource {
  const uint8_t* data;
  std::size_t size, offset;
};

void png_fail(png_structp png, png_const_charp msg) {
  auto* e = static_cast<CodecError*>(png_get_error_ptr(png));
  std::snprintf(e->message, sizeof e->message, "%s", msg);
  std::longjmp(e->jump, 1);
}
void png_ignore_warning(png_structp, png_const_charp) {}
void png_read_bytes(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<PngSource*>(png_get_io_ptr(png));
  if (n > s->size - s->offset) png_error(png, "the file is truncated");
  std::memcpy(out, s->data + s->offset, n);
  s->offset += n;
}

// Reads the PNG into out; false with e.message set on failure. The transformations are OpenCV's for IMREAD_GRAYSCALE
// (and IMREAD_ANYDEPTH for 16-bit), so that images decode as they did when OpenCV read them.
bool decode_png(const std::vector<uint8_t>& bytes, ImageDepth depth, int max_side, DecodedImage* out, CodecError* e) {
  PngSource src{bytes.data(), bytes.size(), 0};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, e, png_fail, png_ignore_warning);
  if (!png) return std::snprintf(e->message, sizeof e->message, "out of memory"), false;
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows;
  if (setjmp(e->jump)) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (!info) png_error(png, "out of memory");
  png_set_read_fn(png, &src, png_read_bytes);
  png_set_user_limits(png, static_cast<png_uint_32>(max_side), static_cast<png_uint_32>(max_side));
  png_read_info(png, info);
  const int color = png_get_color_type(png, info), bits = png_get_bit_depth(png, info);
  const int w = static_cast<int>(png_get_image_width(png, info)), h = static_cast<int>(png_get_image_height(png, info));
  if (depth == ImageDepth::kGray16) {
    if (color != PNG_COLOR_TYPE_GRAY || bits != 16) {
      e->kind = CodecError::Kind::kWrongDepth;
      png_error(png, "not 16-bit grey");
    }
    png_set_swap(png);  // PNG stores big-endian samples
  } else {
    if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (color == PNG_COLOR_TYPE_GRAY && bits < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (bits == 16) png_set_strip_16(png);
    png_set_strip_alpha(png);
    if ((color & PNG_COLOR_MASK_COLOR) || color == PNG_COLOR_TYPE_PALETTE) png_set_rgb_to_gray(png, 1, 0.299, 0.587);
  }
  png_read_update_info(png, info);
  const std::size_t sample = depth == ImageDepth::kGray16 ? 2 : 1;
  if (png_get_rowbytes(png, info) != static_cast<std::size_t>(w) * sample) png_error(png, "unexpected row layout");
  out->rows = h;
  out->cols = w;
  if (depth == ImageDepth::kGray16)
    out->gray16.resize(static_cast<std::size_t>(w) * h);
  else
    out->gray8.resize(static_cast<std::size_t>(w) * h);
  rows.resize(static_cast<std::size_t>(h));
  for (int r = 0; r < h; ++r)
    rows[static_cast<std::size_t>(r)] =
        depth == ImageDepth::kGray16 ? reinterpret_cast<png_bytep>(out->gray16.data() + static_cast<std::size_t>(r) * w)
                                     : out->gray8.data() + static_cast<std::size_t>(r) * w;
  png_read_image(png, rows.data());
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

// ---- JPEG ----

void jpeg_fail(j_common_ptr cinfo) {
  auto* e = static_cast<CodecError*>(cinfo->client_data);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}
void jpeg_ignore_message(j_common_ptr, int) {}

bool decode_jpeg(const std::vector<uint8_t>& bytes, int max_side, DecodedImage* out, CodecError* e) {
  jpeg_decompress_struct cinfo;
  jpeg_error_mgr err;
  cinfo.err = jpeg_std_error(&err);
  err.error_exit = jpeg_fail;
  err.emit_message = jpeg_ignore_message;
  cinfo.client_data = e;
  if (setjmp(e->jump)) {
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, bytes.data(), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  if (cinfo.image_width > static_cast<JDIMENSION>(max_side) || cinfo.image_height > static_cast<JDIMENSION>(max_side)) {
    e->kind = CodecError::Kind::kTooLarge;
    e->width = cinfo.image_width;
    e->height = cinfo.image_height;
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  cinfo.out_color_space = JCS_GRAYSCALE;  // as OpenCV's IMREAD_GRAYSCALE: libjpeg's own luminance
  jpeg_start_decompress(&cinfo);
  out->rows = static_cast<int>(cinfo.output_height);
  out->cols = static_cast<int>(cinfo.output_width);
  out->gray8.resize(static_cast<std::size_t>(out->rows) * out->cols);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = out->gray8.data() + static_cast<std::size_t>(cinfo.output_scanline) * out->cols;
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

// ---- Netpbm (PGM P2/P5, PPM P3/P6) ----

class PnmReader {
 public:
  explicit PnmReader(const std::vector<uint8_t>& b) : b_(b) {}
  // The next header or ASCII number; throws InputError at the end of the file or on a non-digit.
  long number(const std::string& name, const char* what) {
    while (pos_ < b_.size() && (std::isspace(b_[pos_]) || b_[pos_] == '#')) {
      if (b_[pos_] == '#')
        while (pos_ < b_.size() && b_[pos_] != '\n') ++pos_;
      else
        ++pos_;
    }
    if (pos_ >= b_.size() || !std::isdigit(b_[pos_]))
      throw InputError(name + ": Netpbm " + what + " is missing or not a number");
    long v = 0;
    while (pos_ < b_.size() && std::isdigit(b_[pos_])) {
      v = v * 10 + (b_[pos_++] - '0');
      if (v > 1000000) throw InputError(name + ": Netpbm " + what + " is too large");
    }
    return v;
  }
  std::size_t pos() const { return pos_; }
  void skip_one_space() { ++pos_; }

 private:
  const std::vector<uint8_t>& b_;
  std::size_t pos_ = 2;
};

DecodedImage decode_pnm(const std::vector<uint8_t>& b, ImageDepth depth, int max_side, const std::string& name) {
  const char kind = static_cast<char>(b[1]);
  const bool color = kind == '3' || kind == '6', ascii = kind == '2' || kind == '3';
  PnmReader in(b);
  const long w = in.number(name, "width"), h = in.number(name, "height"), maxval = in.number(name, "maximum value");
  if (w <= 0 || h <= 0) throw InputError(name + ": image has no pixels");
  if (w > max_side || h > max_side)
    throw InputError(too_large(name, static_cast<unsigned long>(w), static_cast<unsigned long>(h), max_side));
  if (maxval != 255 && maxval != 65535)
    throw InputError(name + ": Netpbm maximum value " + std::to_string(maxval) +
                     " is not supported (255 for 8-bit, 65535 for 16-bit samples)");
  const bool wide = maxval == 65535;
  if (depth == ImageDepth::kGray16 && (!wide || color)) throw InputError(wrong_depth(name));
  if (depth == ImageDepth::kGray8 && wide) throw InputError(name + ": a 16-bit Netpbm image is not an 8-bit image");
  const int channels = color ? 3 : 1;
  const std::size_t samples = static_cast<std::size_t>(w) * h * channels;
  std::vector<uint16_t> v(samples);
  if (ascii) {
    for (auto& s : v) {
      const long x = in.number(name, "sample");
      if (x > maxval) throw InputError(name + ": Netpbm sample above the maximum value");
      s = static_cast<uint16_t>(x);
    }
  } else {
    in.skip_one_space();  // exactly one whitespace byte ends the header
    const std::size_t bytes = samples * (wide ? 2 : 1);
    if (b.size() < in.pos() || b.size() - in.pos() < bytes) throw InputError(name + ": the file is truncated");
    const uint8_t* p = b.data() + in.pos();
    for (std::size_t i = 0; i < samples; ++i) v[i] = wide ? static_cast<uint16_t>(p[2 * i] << 8 | p[2 * i + 1]) : p[i];
  }
  DecodedImage out;
  out.rows = static_cast<int>(h);
  out.cols = static_cast<int>(w);
  if (depth == ImageDepth::kGray16) {
    out.gray16 = std::move(v);
    return out;
  }
  out.gray8.resize(static_cast<std::size_t>(w) * h);
  for (std::size_t i = 0; i < out.gray8.size(); ++i) {
    if (!color) {
      out.gray8[i] = static_cast<uint8_t>(v[i]);
      continue;
    }
    // OpenCV's fixed-point BT.601 weights (cvtColor RGB2GRAY, 14 fractional bits).
    const unsigned r = v[3 * i], g = v[3 * i + 1], bl = v[3 * i + 2];
    out.gray8[i] = static_cast<uint8_t>((r * 4899 + g * 9617 + bl * 1868 + (1 << 13)) >> 14);
  }
  return out;
}

}  // namespace

DecodedImage decode_image(const std::vector<uint8_t>& bytes, ImageDepth depth, int max_side, const std::string& name) {
  if (bytes.empty()) throw InputError(name + ": empty image file");
  DecodedImage out;
  CodecError e;
  const auto refusal = [&](const char* format) {
    if (e.kind == CodecError::Kind::kWrongDepth) return InputError(wrong_depth(name));
    if (e.kind == CodecError::Kind::kTooLarge) return InputError(too_large(name, e.width, e.height, max_side));
    return InputError(name + ": cannot decode " + format + ": " + e.message);
  };
  const auto starts = [&](const char* magic, std::size_t n) {
    return bytes.size() >= n && std::memcmp(bytes.data(), magic, n) == 0;
  };
  if (starts("\x89PNG\r\n\x1a\n", 8)) {
    // The size from IHDR (always the first chunk, at bytes 16-23), to name it when it is above the limit.
    if (bytes.size() >= 24 && std::memcmp(bytes.data() + 12, "IHDR", 4) == 0) {
      const auto be32 = [&](std::size_t at) {
        return static_cast<uint32_t>(bytes[at]) << 24 | static_cast<uint32_t>(bytes[at + 1]) << 16 |
               static_cast<uint32_t>(bytes[at + 2]) << 8 | bytes[at + 3];
      };
      const uint32_t w = be32(16), h = be32(20);
      if (w > static_cast<uint32_t>(max_side) || h > static_cast<uint32_t>(max_side))
        throw InputError(too_large(name, w, h, max_side));
    }
    if (!decode_png(bytes, depth, max_side, &out, &e)) throw refusal("PNG");
  } else if (starts("\xff\xd8\xff", 3)) {
    if (depth == ImageDepth::kGray16) throw InputError(wrong_depth(name));  // JPEG is 8-bit
    if (!decode_jpeg(bytes, max_side, &out, &e)) throw refusal("JPEG");
  } else if (bytes.size() >= 3 && bytes[0] == 'P' && std::strchr("2356", bytes[1]) && bytes[1] != 0) {
    out = decode_pnm(bytes, depth, max_side, name);
  } else {
    throw InputError(name + ": not a PNG, JPEG or PGM/PPM image (corrupt or unknown format)");
  }
  return out;
}

std::vector<uint8_t> encode_png(const void* pixels, int rows, int cols, int channels, int bits, std::size_t stride) {
  if (!((channels == 1 && (bits == 8 || bits == 16)) || (channels == 3 && bits == 8)))
    throw InputError("PNG encoding supports 8-bit grey, 8-bit BGR and 16-bit grey");
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(cols);
  image.height = static_cast<png_uint_32>(rows);
  // 16-bit grey is written through the "linear" format: libpng keeps its values (a gAMA 1.0 chunk, no conversion).
  image.format = channels == 3 ? PNG_FORMAT_BGR : bits == 16 ? PNG_FORMAT_LINEAR_Y : PNG_FORMAT_GRAY;
  const auto row_stride = static_cast<png_int_32>(stride / static_cast<std::size_t>(bits / 8));  // in samples
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, pixels, row_stride, nullptr))
    throw InputError(std::string("PNG encoding failed: ") + image.message);
  std::vector<uint8_t> out(size);
  if (!png_image_write_to_memory(&image, out.data(), &size, 0, pixels, row_stride, nullptr))
    throw InputError(std::string("PNG encoding failed: ") + image.message);
  out.resize(size);
  return out;
}

void write_png(const std::string& path, const void* pixels, int rows, int cols, int channels, int bits,
               std::size_t stride) {
  const std::vector<uint8_t> png = encode_png(pixels, rows, cols, channels, bits, stride);
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  if (!f) throw InputError("cannot write " + path);
}

}  // namespace c2g
