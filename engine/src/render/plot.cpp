#include "c2g/render/plot.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "c2g/common/status.hpp"
#include "mat_png.hpp"

namespace c2g {

namespace {

const cv::Scalar kColors[] = {{200, 80, 30},  {40, 140, 240},  {60, 170, 60},  {40, 40, 210},
                              {160, 80, 160}, {120, 120, 120}, {20, 190, 200}, {0, 0, 0}};

struct Frame {
  cv::Mat img;
  cv::Rect area;
  double x0, x1, y0, y1;
  bool log_x = false, log_y = false;
  int px(double x) const {
    const double v = log_x ? std::log10(std::max(x, 1e-12)) : x;
    return area.x + static_cast<int>((v - x0) / std::max(1e-12, x1 - x0) * area.width);
  }
  int py(double y) const {
    const double v = log_y ? std::log10(std::max(y, 1e-12)) : y;
    return area.y + area.height - static_cast<int>((v - y0) / std::max(1e-12, y1 - y0) * area.height);
  }
};

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, std::abs(v) >= 100 || v == 0 ? "%.0f" : (std::abs(v) >= 1 ? "%.2g" : "%.2g"), v);
  return b;
}

Frame make_frame(const std::string& title, double x0, double x1, double y0, double y1, bool log_x, bool log_y) {
  Frame f;
  f.img = cv::Mat(480, 720, CV_8UC3, cv::Scalar(255, 255, 255));
  f.area = cv::Rect(70, 40, 620, 380);
  f.log_x = log_x;
  f.log_y = log_y;
  auto tr = [](double v, bool lg) { return lg ? std::log10(std::max(v, 1e-12)) : v; };
  f.x0 = tr(x0, log_x);
  f.x1 = tr(x1, log_x);
  f.y0 = tr(y0, log_y);
  f.y1 = tr(y1, log_y);
  if (f.x1 <= f.x0) f.x1 = f.x0 + 1;
  if (f.y1 <= f.y0) f.y1 = f.y0 + 1;
  cv::rectangle(f.img, f.area, cv::Scalar(0, 0, 0), 1);
  cv::putText(f.img, title, {70, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (int i = 0; i <= 4; ++i) {
    const double ty = f.y0 + (f.y1 - f.y0) * i / 4, tx = f.x0 + (f.x1 - f.x0) * i / 4;
    const double vy = log_y ? std::pow(10, ty) : ty, vx = log_x ? std::pow(10, tx) : tx;
    cv::putText(f.img, fmt(vy), {5, f.py(vy) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(60, 60, 60), 1,
                cv::LINE_AA);
    cv::putText(f.img, fmt(vx), {f.px(vx) - 10, f.area.y + f.area.height + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  }
  return f;
}

void legend(Frame& f, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const cv::Point p(f.area.x + f.area.width - 210, f.area.y + 18 + 18 * static_cast<int>(i));
    cv::rectangle(f.img, p + cv::Point(0, -9), p + cv::Point(12, 1), kColors[i % 8], cv::FILLED);
    cv::putText(f.img, names[i], p + cv::Point(18, 0), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  }
}

void save(const std::string& path, const cv::Mat& img) {
  save_png(path, img);
}

}  // namespace

void write_line_plot(const std::string& path, const std::string& title, const std::vector<Series>& series, bool log_y) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (log_y && s.y[i] <= 0) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0.1, y1 = 1;
  Frame f = make_frame(title, x0, x1, y0, y1 * 1.05, false, log_y);
  std::vector<std::string> names;
  for (std::size_t k = 0; k < series.size(); ++k) {
    names.push_back(series[k].name);
    for (std::size_t i = 1; i < series[k].x.size(); ++i)
      cv::line(f.img, {f.px(series[k].x[i - 1]), f.py(series[k].y[i - 1])},
               {f.px(series[k].x[i]), f.py(series[k].y[i])}, kColors[k % 8], 2, cv::LINE_AA);
  }
  legend(f, names);
  save(path, f.img);
}

void write_histogram(const std::string& path, const std::string& title, const std::vector<Series>& series, int bins,
                     bool log_x) {
  double lo = 1e300, hi = -1e300;
  for (const auto& s : series)
    for (double v : s.y) {
      if (log_x && v <= 0) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (lo > hi) lo = 0.1, hi = 1;
  if (hi <= lo) hi = lo * 1.1 + 1e-9;
  auto tr = [&](double v) { return log_x ? std::log10(std::max(v, 1e-12)) : v; };
  const double a = tr(lo), b = tr(hi);
  std::vector<std::vector<double>> counts(series.size(), std::vector<double>(static_cast<std::size_t>(bins), 0));
  double top = 0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    for (double v : series[k].y) {
      const int i = std::clamp(static_cast<int>((tr(v) - a) / (b - a) * bins), 0, bins - 1);
      counts[k][static_cast<std::size_t>(i)] += 1.0 / std::max<std::size_t>(1, series[k].y.size());
    }
    for (double c : counts[k]) top = std::max(top, c);
  }
  Frame f = make_frame(title, lo, hi, 0, top * 1.1, log_x, false);
  std::vector<std::string> names;
  for (std::size_t k = 0; k < series.size(); ++k) {
    names.push_back(series[k].name);
    for (int i = 0; i < bins; ++i) {
      const double e0 = a + (b - a) * i / bins, e1 = a + (b - a) * (i + 1) / bins;
      const double x0 = log_x ? std::pow(10, e0) : e0, x1 = log_x ? std::pow(10, e1) : e1;
      const double c = counts[k][static_cast<std::size_t>(i)];
      if (c <= 0) continue;
      cv::rectangle(f.img, {f.px(x0), f.py(c)}, {f.px(x1), f.py(0)}, kColors[k % 8], 2);
    }
  }
  legend(f, names);
  save(path, f.img);
}

void write_bar_chart(const std::string& path, const std::string& title, const std::vector<std::string>& labels,
                     const std::vector<double>& mean, const std::vector<double>& sd, bool log_y) {
  // A planner without a value (no successes, or no astar to normalise by) gets an empty slot, not a NaN bar.
  auto known = [&](std::size_t i) { return std::isfinite(mean[i]) && std::isfinite(sd[i]); };
  double top = 0, bottom = 1e300;
  for (std::size_t i = 0; i < mean.size(); ++i) {
    if (!known(i)) continue;
    top = std::max(top, mean[i] + sd[i]);
    bottom = std::min(bottom, std::max(mean[i] - sd[i], mean[i] * 0.1));
  }
  if (!(top > 0)) top = 1;
  if (bottom > top) bottom = top;
  const double n = static_cast<double>(labels.size());
  Frame f = make_frame(title, 0, n, log_y ? std::max(1e-4, bottom * 0.5) : 0, top * 1.1 + 1e-9, false, log_y);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int x0 = f.px(i + 0.15), x1 = f.px(i + 0.85), xm = f.px(i + 0.5);
    cv::putText(f.img, labels[i], {x0, f.area.y + f.area.height + 34}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    if (!known(i)) continue;
    const double base = log_y ? std::pow(10, f.y0) : 0;
    cv::rectangle(f.img, {x0, f.py(mean[i])}, {x1, f.py(base)}, kColors[i % 8], cv::FILLED);
    const double lo = log_y ? std::max(mean[i] - sd[i], base) : std::max(0.0, mean[i] - sd[i]);
    cv::line(f.img, {xm, f.py(lo)}, {xm, f.py(mean[i] + sd[i])}, cv::Scalar(0, 0, 0), 2);
  }
  save(path, f.img);
}

}  // namespace c2g
