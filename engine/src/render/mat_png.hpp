#pragma once
// A rendered OpenCV image (8-bit grey or BGR) written as a PNG by common/image_codec (not OpenCV's imgcodecs).
#include <opencv2/core.hpp>
#include <string>

#include "c2g/common/image_codec.hpp"

namespace c2g {

inline void save_png(const std::string& path, const cv::Mat& img) {
  write_png(path, img.data, img.rows, img.cols, img.channels(), img.depth() == CV_16U ? 16 : 8, img.step);
}

}  // namespace c2g
