#include "c2g/render/scene_render.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "c2g/common/status.hpp"
#include "c2g/costtogo/dijkstra.hpp"
#include "c2g/learning/learned_model.hpp"

namespace c2g {

namespace {

constexpr int kPanel = 420;

void label(cv::Mat& img, const std::string& text, int x, int y) {
  cv::putText(img, text, {x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

// Value map of a 2D field (or a 3D field projected by the minimum along joint 2), with blocked cells black.
cv::Mat field_image(const CMap& m, const std::vector<float>* values) {
  const int n0 = m.n[0], n1 = m.n[1], n2 = m.dims() == 3 ? m.n[2] : 1;
  double vmax = 0;
  if (values)
    for (float v : *values)
      if (std::isfinite(v)) vmax = std::max(vmax, static_cast<double>(v));
  cv::Mat gray(n1, n0, CV_8UC1), mask(n1, n0, CV_8UC1);
  for (int i = 0; i < n0; ++i) {
    for (int j = 0; j < n1; ++j) {
      float best = std::numeric_limits<float>::infinity();
      int blocked = 0;
      for (int k = 0; k < n2; ++k) {
        const std::size_t f = m.dims() == 3 ? m.flat({i, j, k}) : m.flat({i, j});
        blocked += m.blocked(f);
        if (values && !m.blocked(f)) best = std::min(best, (*values)[f]);
      }
      const int row = n1 - 1 - j;
      mask.at<uint8_t>(row, i) = blocked == n2 ? 0 : 255;
      gray.at<uint8_t>(row, i) =
          values ? (std::isfinite(best) ? static_cast<uint8_t>(255 * (1 - best / std::max(1e-9, vmax))) : 0)
                 : static_cast<uint8_t>(255 - 200 * blocked / n2);
    }
  }
  cv::Mat color;
  if (values) {
    cv::applyColorMap(gray, color, cv::COLORMAP_JET);
    color.setTo(cv::Scalar(0, 0, 0), mask == 0);
  } else {
    cv::cvtColor(gray, color, cv::COLOR_GRAY2BGR);
  }
  cv::Mat big;
  cv::resize(color, big, {kPanel, kPanel}, 0, 0, cv::INTER_NEAREST);
  return big;
}

cv::Point cmap_point(const CMap& m, const Config& q) {
  const double u = (q[0] - m.limits[0].min) / (m.limits[0].max - m.limits[0].min);
  const double v = (q[1] - m.limits[1].min) / (m.limits[1].max - m.limits[1].min);
  return {static_cast<int>(u * kPanel), static_cast<int>((1 - v) * kPanel)};
}

void draw_path_cmap(cv::Mat& img, const CMap& m, const Path& path, const Config& goal) {
  for (std::size_t i = 1; i < path.size(); ++i)
    cv::line(img, cmap_point(m, path[i - 1]), cmap_point(m, path[i]), cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  if (!path.empty()) cv::circle(img, cmap_point(m, path.front()), 6, cv::Scalar(0, 200, 0), cv::FILLED);
  if (goal.size() >= 2) cv::circle(img, cmap_point(m, goal), 6, cv::Scalar(0, 0, 255), cv::FILLED);
}

// Top view (x right, y up) or side view (x right, z up) of the workspace with capsules at poses along the path.
cv::Mat workspace_image(PlanningScene& scene, const Path& path, bool side) {
  const Workspace& ws = scene.workspace();
  Eigen::Vector3d lo, hi;
  scene.robot().reach_box(&lo, &hi);
  const Eigen::Vector3d top = ws.origin + ws.size.cast<double>().cwiseProduct(ws.voxel);
  lo = lo.cwiseMin(ws.origin);
  hi = hi.cwiseMax(top);
  const int a = 0, b = side ? 2 : 1;
  const double span = std::max(hi[a] - lo[a], hi[b] - lo[b]);
  auto px = [&](const Eigen::Vector3d& p) {
    return cv::Point(static_cast<int>((p[a] - lo[a]) / span * kPanel),
                     static_cast<int>((1 - (p[b] - lo[b]) / span) * kPanel));
  };
  cv::Mat img(kPanel, kPanel, CV_8UC3, cv::Scalar(255, 255, 255));
  ws.for_each_occupied([&](int x, int y, int z) {
    Eigen::Vector3d blo, bhi;
    ws.box(x, y, z, &blo, &bhi);
    cv::rectangle(img, px(Eigen::Vector3d(blo.x(), side ? blo.y() : bhi.y(), side ? bhi.z() : blo.z())),
                  px(Eigen::Vector3d(bhi.x(), side ? bhi.y() : blo.y(), side ? blo.z() : bhi.z())),
                  cv::Scalar(90, 90, 90), cv::FILLED);
  });
  // Eight poses at equal joint-space arc length along the path, blue (start) to red (goal).
  const double total = path_length(path);
  const int poses = path.size() < 2 ? static_cast<int>(path.size()) : 8;
  for (int k = 0; k < poses; ++k) {
    const double t = poses == 1 ? 0 : static_cast<double>(k) / (poses - 1);
    Config q = path.front();
    double walked = 0, want = t * total;
    for (std::size_t i = 1; i < path.size(); ++i) {
      const double seg = (path[i] - path[i - 1]).norm();
      if (walked + seg >= want || i + 1 == path.size()) {
        const double u = seg > 0 ? std::clamp((want - walked) / seg, 0.0, 1.0) : 0.0;
        q = path[i - 1] + u * (path[i] - path[i - 1]);
        break;
      }
      walked += seg;
    }
    const cv::Scalar color(255 * (1 - t), 60, 255 * t);
    for (const auto& c : scene.robot().bodies(q)) {
      const int r = std::max(1, static_cast<int>(c.radius / span * kPanel));
      cv::line(img, px(c.a), px(c.b), color, 2 * r, cv::LINE_AA);
    }
  }
  return img;
}

void save(const std::string& path, const cv::Mat& img) {
  if (!cv::imwrite(path, img)) throw InputError("cannot write " + path);
}

}  // namespace

void render_cmap_png(const std::string& path, const CMap& m) {
  if (m.dims() == 2) {
    cv::Mat img = field_image(m, nullptr);
    save(path, img);
    return;
  }
  // 3D: 8 slices along joint 2, in two rows.
  const int slices = 8, side = 200;
  cv::Mat out(2 * (side + 24), 4 * side, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int s = 0; s < slices; ++s) {
    const int k = s * m.n[2] / slices;
    cv::Mat gray(m.n[1], m.n[0], CV_8UC1);
    for (int i = 0; i < m.n[0]; ++i)
      for (int j = 0; j < m.n[1]; ++j) gray.at<uint8_t>(m.n[1] - 1 - j, i) = m.blocked(m.flat({i, j, k})) ? 40 : 255;
    cv::Mat big, color;
    cv::resize(gray, big, {side - 4, side - 4}, 0, 0, cv::INTER_NEAREST);
    cv::cvtColor(big, color, cv::COLOR_GRAY2BGR);
    const int x = (s % 4) * side, y = (s / 4) * (side + 24) + 24;
    color.copyTo(out(cv::Rect(x + 2, y, side - 4, side - 4)));
    char t[64];
    std::snprintf(t, sizeof t, "q2 = %.2f", m.limits[2].min + (k + 0.5) * m.step(2));
    label(out, t, x + 4, y - 6);
  }
  save(path, out);
}

void render_scene_png(const std::string& path, PlanningScene& scene, const Path& trajectory, const Config& goal) {
  const CMap& m = scene.cmap();
  std::vector<cv::Mat> panels;
  std::vector<std::string> titles;
  if (scene.robot().dof() == 3) {
    panels.push_back(workspace_image(scene, trajectory, false));
    titles.push_back("workspace, top view");
    panels.push_back(workspace_image(scene, trajectory, true));
    titles.push_back("workspace, side view");
  } else {
    panels.push_back(workspace_image(scene, trajectory, false));
    titles.push_back("workspace and robot poses");
  }
  const bool have_goal = goal.size() == m.dims() && scene.robot().within_limits(goal);
  if (have_goal) {
    const auto g = m.flat(m.cell_of(goal));
    const CostField field = dijkstra(m, g);
    cv::Mat img = field_image(m, &field.cost);
    draw_path_cmap(img, m, trajectory, goal);
    panels.push_back(img);
    titles.push_back(m.dims() == 3 ? "Dijkstra cost-to-go, min over q2 (red: near goal)"
                                   : "Dijkstra cost-to-go (red: near goal), path");
    if (auto fn = scene.model() ? scene.c2g_function(goal) : nullptr) {
      std::vector<float> learned(m.total());
      for (std::size_t c = 0; c < m.total(); ++c) learned[c] = static_cast<float>(fn->value(m.center(c)));
      cv::Mat li = field_image(m, &learned);
      draw_path_cmap(li, m, trajectory, goal);
      panels.push_back(li);
      titles.push_back("learned cost-to-go (c2g-HOF)");
    }
  } else {
    panels.push_back(field_image(m, nullptr));
    titles.push_back("C-map");
  }
  cv::Mat out(kPanel + 30, static_cast<int>(panels.size()) * (kPanel + 10), CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int x = static_cast<int>(i) * (kPanel + 10);
    panels[i].copyTo(out(cv::Rect(x, 30, kPanel, kPanel)));
    label(out, titles[i], x + 4, 20);
  }
  save(path, out);
}

}  // namespace c2g
