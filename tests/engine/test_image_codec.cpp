// Image files (common/image_codec): the decoder against OpenCV's imgcodecs (the decoder c2g used before, linked by
// the tests alone) on random images of every kind a user may send, our PNG encoder read back by OpenCV, and refusal
// of corrupt, truncated, oversized and wrong-depth files with messages that name the file.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>

#include "c2g/common/image_codec.hpp"
#include "c2g/common/status.hpp"

namespace c2g {
namespace {

cv::Mat random_image(int rows, int cols, int type, unsigned seed) {
  cv::Mat m(rows, cols, type);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, CV_MAT_DEPTH(type) == CV_16U ? 65536 : 256);
  return m;
}

std::vector<uint8_t> encoded(const cv::Mat& m, const std::string& ext, const std::vector<int>& params = {}) {
  std::vector<uint8_t> bytes;
  EXPECT_TRUE(cv::imencode(ext, m, bytes, params)) << ext;
  return bytes;
}

void expect_gray8_like_opencv(const std::vector<uint8_t>& bytes, const std::string& what) {
  const cv::Mat expected = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(expected.empty()) << what;
  const DecodedImage ours = decode_image(bytes, ImageDepth::kGray8, 8192, what);
  ASSERT_EQ(ours.rows, expected.rows) << what;
  ASSERT_EQ(ours.cols, expected.cols) << what;
  int differ = 0;
  for (int r = 0; r < expected.rows; ++r)
    for (int c = 0; c < expected.cols; ++c)
      differ += ours.gray8[static_cast<std::size_t>(r) * ours.cols + c] != expected.at<uint8_t>(r, c);
  EXPECT_EQ(differ, 0) << what << ": pixels that differ from OpenCV's decoding";
}

TEST(ImageCodec, EightBitDecodingEqualsOpenCV) {
  expect_gray8_like_opencv(encoded(random_image(37, 53, CV_8UC1, 1), ".png"), "grey PNG");
  expect_gray8_like_opencv(encoded(random_image(37, 53, CV_8UC3, 2), ".png"), "colour PNG");
  expect_gray8_like_opencv(encoded(random_image(37, 53, CV_8UC4, 3), ".png"), "colour PNG with alpha");
  expect_gray8_like_opencv(encoded(random_image(37, 53, CV_16UC1, 4), ".png"), "16-bit PNG read as 8-bit");
  expect_gray8_like_opencv(encoded(random_image(37, 53, CV_8UC1, 5) > 128, ".png", {cv::IMWRITE_PNG_BILEVEL, 1}),
                           "1-bit PNG");
  expect_gray8_like_opencv(encoded(random_image(40, 64, CV_8UC1, 6), ".jpg"), "grey JPEG");
  expect_gray8_like_opencv(encoded(random_image(40, 64, CV_8UC3, 7), ".jpg", {cv::IMWRITE_JPEG_QUALITY, 80}),
                           "colour JPEG");
  expect_gray8_like_opencv(encoded(random_image(37, 53, CV_8UC1, 8), ".pgm"), "binary PGM");
  expect_gray8_like_opencv(encoded(random_image(37, 53, CV_8UC3, 9), ".ppm"), "binary PPM");
  expect_gray8_like_opencv(encoded(random_image(5, 7, CV_8UC1, 10), ".pgm", {cv::IMWRITE_PXM_BINARY, 0}), "ASCII PGM");
  expect_gray8_like_opencv(encoded(random_image(5, 7, CV_8UC3, 11), ".ppm", {cv::IMWRITE_PXM_BINARY, 0}), "ASCII PPM");
}

TEST(ImageCodec, SixteenBitDecodingKeepsTheValues) {
  const cv::Mat depth = random_image(29, 31, CV_16UC1, 12);
  for (const std::string ext : {".png", ".pgm"}) {
    const DecodedImage ours = decode_image(encoded(depth, ext), ImageDepth::kGray16, 8192, "depth" + ext);
    ASSERT_EQ(ours.rows, depth.rows);
    ASSERT_EQ(ours.cols, depth.cols);
    for (int r = 0; r < depth.rows; ++r)
      for (int c = 0; c < depth.cols; ++c)
        ASSERT_EQ(ours.gray16[static_cast<std::size_t>(r) * ours.cols + c], depth.at<uint16_t>(r, c)) << ext;
  }
}

TEST(ImageCodec, EncodedPngsReadBackInOpenCV) {
  for (const int type : {CV_8UC1, CV_8UC3, CV_16UC1}) {
    const cv::Mat m = random_image(23, 41, type, 13 + static_cast<unsigned>(type));
    const auto png = encode_png(m.data, m.rows, m.cols, m.channels(), CV_MAT_DEPTH(type) == CV_16U ? 16 : 8, m.step);
    const cv::Mat back = cv::imdecode(png, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(back.type(), m.type());
    EXPECT_EQ(cv::norm(back, m, cv::NORM_INF), 0.0) << "type " << type;
  }
}

void expect_refused(const std::vector<uint8_t>& bytes, ImageDepth depth, const std::string& words) {
  try {
    decode_image(bytes, depth, 8192, "ws.img");
    FAIL() << "accepted; expected a refusal with '" << words << "'";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("ws.img: ", 0), 0u) << m;
    EXPECT_NE(m.find(words), std::string::npos) << m;
  }
}

TEST(ImageCodec, RefusesBadFilesByName) {
  expect_refused({}, ImageDepth::kGray8, "empty");
  expect_refused(std::vector<uint8_t>(100, 0x42), ImageDepth::kGray8, "not a PNG, JPEG or PGM/PPM");
  auto png = encoded(random_image(16, 16, CV_8UC1, 20), ".png");
  png.resize(png.size() / 2);
  expect_refused(png, ImageDepth::kGray8, "PNG");
  auto jpg = encoded(random_image(16, 16, CV_8UC1, 21), ".jpg");
  jpg.resize(jpg.size() / 2);
  expect_refused(jpg, ImageDepth::kGray8, "JPEG");
  expect_refused(encoded(cv::Mat(2, 8193, CV_8UC1, cv::Scalar(255)), ".png"), ImageDepth::kGray8, "limit");
  expect_refused(encoded(cv::Mat(2, 8193, CV_8UC1, cv::Scalar(255)), ".pgm"), ImageDepth::kGray8, "limit");
  expect_refused(encoded(cv::Mat(2, 8193, CV_8UC1, cv::Scalar(255)), ".jpg"), ImageDepth::kGray8, "limit");
  auto pgm = encoded(random_image(16, 16, CV_8UC1, 22), ".pgm");
  pgm.resize(pgm.size() - 10);
  expect_refused(pgm, ImageDepth::kGray8, "truncated");
  const std::string odd = "P5 2 2 100\n\x01\x02\x03\x04";
  expect_refused({odd.begin(), odd.end()}, ImageDepth::kGray8, "maximum value 100");
  expect_refused(encoded(random_image(4, 4, CV_8UC1, 23), ".png"), ImageDepth::kGray16, "16-bit single-channel");
  expect_refused(encoded(random_image(4, 4, CV_8UC1, 24), ".jpg"), ImageDepth::kGray16, "16-bit single-channel");
  expect_refused(encoded(random_image(4, 4, CV_16UC1, 25), ".pgm"), ImageDepth::kGray8, "16-bit");
}

}  // namespace
}  // namespace c2g
