#include "c2g/render/robot_render.hpp"
#include "mat_png.hpp"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace c2g {

namespace {

const cv::Scalar kColours[] = {{200, 80, 30}, {40, 160, 40}, {30, 60, 220}, {160, 40, 160}, {20, 150, 200}};

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 1, cv::LINE_AA);
}

// One view: world axes (u, v) = (x, y) or (x, z) over [lo, hi] metres in a square panel at `origin`.
void draw_view(cv::Mat& img, cv::Point origin, int side, int u, int v, double lo_u, double lo_v, double span,
               const RobotModel& robot, const std::vector<Config>& poses, const std::string& title,
               const std::string& v_name) {
  const double px = side / span;
  auto at = [&](const Eigen::Vector3d& p) {
    return cv::Point2d(origin.x + (p[u] - lo_u) * px, origin.y + side - (p[v] - lo_v) * px);
  };
  cv::rectangle(img, cv::Rect(origin.x, origin.y, side, side), {0, 0, 0}, 1);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    for (const Capsule& c : robot.bodies(poses[k])) {
      const int thick = std::max(1, static_cast<int>(std::lround(2 * c.radius * px)));
      cv::line(img, at(c.a), at(c.b), kColours[k % 5], thick, cv::LINE_AA);
    }
  }
  // Ticks every tenth of the span, labelled in metres.
  for (int t = 0; t <= 4; ++t) {
    const double f = t / 4.0;
    char buf[32];
    const int x = origin.x + static_cast<int>(f * side), y = origin.y + side - static_cast<int>(f * side);
    cv::line(img, {x, origin.y + side}, {x, origin.y + side + 5}, {0, 0, 0});
    std::snprintf(buf, sizeof buf, "%.2f", lo_u + f * span);
    text(img, buf, {x - 16, origin.y + side + 20}, 0.38);
    cv::line(img, {origin.x - 5, y}, {origin.x, y}, {0, 0, 0});
    std::snprintf(buf, sizeof buf, "%.2f", lo_v + f * span);
    text(img, buf, {origin.x - 48, y + 4}, 0.38);
  }
  text(img, title, {origin.x, origin.y - 10}, 0.5);
  text(img, "x (m)", {origin.x + side / 2 - 15, origin.y + side + 40});
  text(img, v_name, {origin.x - 48, origin.y - 10 + side / 2 - 10});
}

}  // namespace

void write_robot_png(const std::string& path, const RobotModel& robot, const std::vector<Config>& poses,
                     const std::string& title) {
  Eigen::Vector3d lo, hi;
  robot.reach_box(&lo, &hi);
  const double span = (hi - lo).maxCoeff();
  const int side = 420, margin = 70;
  cv::Mat img(side + 2 * margin + 80, 2 * side + 3 * margin, CV_8UC3, cv::Scalar(255, 255, 255));
  draw_view(img, {margin, margin + 20}, side, 0, 1, lo.x(), lo.y(), span, robot, poses, "top view", "y (m)");
  draw_view(img, {2 * margin + side, margin + 20}, side, 0, 2, lo.x(), lo.z(), span, robot, poses, "side view",
            "z (m)");
  text(img, title, {margin, 30}, 0.6);
  // Legend: one colour per pose.
  for (std::size_t k = 0; k < poses.size(); ++k) {
    std::string q = "pose " + std::to_string(k + 1) + ": q =";
    for (int j = 0; j < poses[k].size(); ++j) {
      char buf[24];
      std::snprintf(buf, sizeof buf, " %.2f", poses[k][j]);
      q += buf;
    }
    q += " rad";
    const cv::Point p(margin + static_cast<int>(k % 3) * 300, img.rows - 20 - static_cast<int>(k / 3) * 18);
    cv::line(img, {p.x, p.y - 4}, {p.x + 20, p.y - 4}, kColours[k % 5], 3);
    text(img, q, {p.x + 26, p.y}, 0.4);
  }
  save_png(path, img);
}

}  // namespace c2g
