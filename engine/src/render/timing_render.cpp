#include "c2g/render/timing_render.hpp"
#include "mat_png.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace c2g {

namespace {

const cv::Scalar kJoint[] = {{200, 80, 30}, {40, 160, 40}, {30, 60, 220}};

void label(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.42) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 1, cv::LINE_AA);
}

// One panel: series[j][i] against t[i], limits +-limit[j] dashed (none when limit is empty).
void panel(cv::Mat& img, cv::Rect box, const std::vector<double>& t, const std::vector<std::vector<double>>& series,
           const std::vector<double>& limit, const std::string& y_name) {
  double lo = 0, hi = 0;
  for (const auto& s : series)
    for (double v : s) lo = std::min(lo, v), hi = std::max(hi, v);
  for (double l : limit) lo = std::min(lo, -l), hi = std::max(hi, l);
  if (hi - lo < 1e-9) hi = lo + 1;
  const double pad = 0.05 * (hi - lo), t1 = std::max(t.back(), 1e-9);
  lo -= pad;
  hi += pad;
  auto at = [&](double tt, double v) {
    return cv::Point2d(box.x + tt / t1 * box.width, box.y + box.height - (v - lo) / (hi - lo) * box.height);
  };
  cv::rectangle(img, box, {0, 0, 0}, 1);
  for (int k = 0; k <= 4; ++k) {
    char buf[32];
    const double v = lo + (hi - lo) * k / 4, tt = t1 * k / 4;
    const cv::Point2d pv = at(0, v), pt = at(tt, lo);
    cv::line(img, pv, pv - cv::Point2d(5, 0), {0, 0, 0});
    std::snprintf(buf, sizeof buf, "%.2f", v);
    label(img, buf, cv::Point(static_cast<int>(pv.x) - 52, static_cast<int>(pv.y) + 4), 0.36);
    cv::line(img, pt, pt + cv::Point2d(0, 5), {0, 0, 0});
    std::snprintf(buf, sizeof buf, "%.2f", tt);
    label(img, buf, cv::Point(static_cast<int>(pt.x) - 14, static_cast<int>(pt.y) + 18), 0.36);
  }
  for (std::size_t j = 0; j < series.size(); ++j) {
    for (std::size_t i = 0; i + 1 < t.size(); ++i)
      cv::line(img, at(t[i], series[j][i]), at(t[i + 1], series[j][i + 1]), kJoint[j % 3], 2, cv::LINE_AA);
    if (j < limit.size())
      for (double sign : {-1.0, 1.0})
        for (double tt = 0; tt < t1; tt += t1 / 60)
          cv::line(img, at(tt, sign * limit[j]), at(std::min(t1, tt + t1 / 120), sign * limit[j]), kJoint[j % 3], 1);
  }
  label(img, y_name, cv::Point(box.x + 6, box.y + 16));
}

}  // namespace

void write_timing_png(const std::string& path, const TimedTrajectory& timed, const JointRates& rates,
                      const std::vector<std::string>& joint_names, const std::string& title) {
  const int w = 900, h = 220, left = 80, top = 50, gap = 50;
  cv::Mat img(top + 3 * h + 2 * gap + 80, w + left + 30, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto dof = static_cast<std::size_t>(timed.q.cols());
  std::vector<std::vector<double>> q(dof), qd(dof), qdd(dof);
  for (Eigen::Index i = 0; i < timed.q.rows(); ++i)
    for (std::size_t j = 0; j < dof; ++j) {
      const auto c = static_cast<Eigen::Index>(j);
      q[j].push_back(timed.q(i, c));
      qd[j].push_back(timed.qd(i, c));
      qdd[j].push_back(timed.qdd(i, c));
    }
  const std::vector<double> t = timed.t.size() > 1 ? timed.t : std::vector<double>{0.0, 1e-9};
  if (timed.t.size() <= 1)
    for (auto* s : {&q, &qd, &qdd})
      for (auto& v : *s) v.push_back(v.empty() ? 0.0 : v.back());
  label(img, title, {left, 30}, 0.55);
  panel(img, {left, top, w, h}, t, q, {}, "position q (rad)");
  panel(img, {left, top + h + gap, w, h}, t, qd, rates.velocity, "velocity qd (rad/s), limits dashed");
  panel(img, {left, top + 2 * (h + gap), w, h}, t, qdd, rates.acceleration,
        "acceleration qdd (rad/s^2), limits dashed");
  label(img, "time t (s)", {left + w / 2 - 30, top + 3 * h + 2 * gap + 36});
  for (std::size_t j = 0; j < dof; ++j) {
    const cv::Point p(left + static_cast<int>(j) * 220, top + 3 * h + 2 * gap + 62);
    cv::line(img, {p.x, p.y - 4}, {p.x + 24, p.y - 4}, kJoint[j % 3], 3);
    label(img, j < joint_names.size() ? joint_names[j] : "joint " + std::to_string(j), {p.x + 30, p.y});
  }
  save_png(path, img);
}

}  // namespace c2g
