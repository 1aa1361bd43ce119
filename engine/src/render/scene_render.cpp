#include "c2g/render/scene_render.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "c2g/common/status.hpp"
#include "c2g/costtogo/dijkstra.hpp"
#include "c2g/learning/learned_context.hpp"
#include "c2g/learning/learned_model.hpp"
#include "mat_png.hpp"

namespace c2g {

namespace {

constexpr int kPanel = 420;                         // data area of a panel, pixels
constexpr int kLeft = 64, kTop = 34, kBottom = 50;  // margins for ticks, axis names and the title
constexpr int kRight = 18, kBarRight = 96;          // right margin without / with a colour bar
const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255), kGrey(90, 90, 90);
const cv::Scalar kUnreached(200, 200, 200);  // free cells with no path to the goal
const cv::Scalar kStartColor(40, 170, 0);    // BGR: green
const cv::Scalar kGoalColor(200, 0, 200);    // BGR: magenta (stands out on the red end of the colour map)
constexpr auto kFont = cv::FONT_HERSHEY_SIMPLEX;

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45, cv::Scalar color = kBlack) {
  cv::putText(img, s, at, kFont, scale, color, 1, cv::LINE_AA);
}

// Readable on any background: a dark outline under light text.
void outlined_text(cv::Mat& img, const std::string& s, cv::Point at) {
  cv::putText(img, s, at, kFont, 0.5, kBlack, 3, cv::LINE_AA);
  cv::putText(img, s, at, kFont, 0.5, kWhite, 1, cv::LINE_AA);
}

int text_width(const std::string& s, double scale = 0.45) {
  int base = 0;
  return cv::getTextSize(s, kFont, scale, 1, &base).width;
}

// Text turned 90 degrees counter-clockwise, centred vertically on y.
void vertical_text(cv::Mat& img, const std::string& s, int x, int y) {
  int base = 0;
  const cv::Size sz = cv::getTextSize(s, kFont, 0.45, 1, &base);
  cv::Mat t(sz.height + base + 4, sz.width + 4, CV_8UC3, kWhite);
  text(t, s, {2, sz.height + 2});
  cv::Mat r;
  cv::rotate(t, r, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int y0 = std::clamp(y - r.rows / 2, 0, std::max(0, img.rows - r.rows));
  if (x >= 0 && x + r.cols <= img.cols && r.rows <= img.rows) r.copyTo(img(cv::Rect(x, y0, r.cols, r.rows)));
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", std::abs(v) < 1e-12 ? 0.0 : v);
  return b;
}

// Round tick positions in [lo, hi]: multiples of 1, 2 or 5 x 10^k, 3 to 7 of them.
std::vector<double> ticks(double lo, double hi) {
  std::vector<double> out;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / 5, mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw * 0.7) {
      step = m * mag;
      break;
    }
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) out.push_back(t);
  return out;
}

struct Axis {
  std::string name;
  double lo, hi;
};

// A panel's data image inside a white cell with a title, ticked and named axes, and room for a colour bar.
struct Cell {
  cv::Mat img;
  int x0 = kLeft, y0 = kTop;  // top-left of the data area
  int px(double v, const Axis& a) const { return x0 + static_cast<int>((v - a.lo) / (a.hi - a.lo) * kPanel); }
  int py(double v, const Axis& a) const { return y0 + kPanel - static_cast<int>((v - a.lo) / (a.hi - a.lo) * kPanel); }
};

Cell make_cell(const cv::Mat& data, const std::string& title, const Axis& x, const Axis& y, bool colour_bar) {
  Cell c;
  c.img = cv::Mat(kTop + kPanel + kBottom, kLeft + kPanel + (colour_bar ? kBarRight : kRight), CV_8UC3, kWhite);
  data.copyTo(c.img(cv::Rect(c.x0, c.y0, kPanel, kPanel)));
  cv::rectangle(c.img, {c.x0 - 1, c.y0 - 1}, {c.x0 + kPanel, c.y0 + kPanel}, kBlack, 1);
  text(c.img, title, {c.x0, 22}, 0.5);
  for (double t : ticks(x.lo, x.hi)) {
    const int px = c.px(t, x);
    cv::line(c.img, {px, c.y0 + kPanel}, {px, c.y0 + kPanel + 5}, kBlack, 1);
    const std::string s = fmt(t);
    text(c.img, s, {px - text_width(s, 0.4) / 2, c.y0 + kPanel + 19}, 0.4);
  }
  text(c.img, x.name, {c.x0 + kPanel / 2 - text_width(x.name) / 2, c.y0 + kPanel + 40});
  for (double t : ticks(y.lo, y.hi)) {
    const int py = c.py(t, y);
    cv::line(c.img, {c.x0 - 5, py}, {c.x0 - 1, py}, kBlack, 1);
    const std::string s = fmt(t);
    text(c.img, s, {c.x0 - 8 - text_width(s, 0.4), py + 4}, 0.4);
  }
  vertical_text(c.img, y.name, 2, c.y0 + kPanel / 2);
  return c;
}

// Vertical colour bar of the cost-to-go scale beside the data area, with ticks and a name.
void colour_bar(Cell& c, double vmin, double vmax, const std::string& name) {
  const int x = c.x0 + kPanel + 12, w = 16;
  cv::Mat gray(kPanel, 1, CV_8UC1), color;
  for (int r = 0; r < kPanel; ++r) gray.at<uint8_t>(r, 0) = static_cast<uint8_t>(255 * r / (kPanel - 1));
  cv::applyColorMap(gray, color, cv::COLORMAP_JET);  // top row: gray 0 (far, blue); bottom: 255 (goal, red)
  cv::Mat bar;
  cv::resize(color, bar, {w, kPanel}, 0, 0, cv::INTER_NEAREST);
  bar.copyTo(c.img(cv::Rect(x, c.y0, w, kPanel)));
  cv::rectangle(c.img, {x - 1, c.y0 - 1}, {x + w, c.y0 + kPanel}, kBlack, 1);
  const Axis a{name, vmin, vmax};
  for (double t : ticks(vmin, vmax)) {
    const int py = c.py(t, a);
    cv::line(c.img, {x + w, py}, {x + w + 4, py}, kBlack, 1);
    text(c.img, fmt(t), {x + w + 6, py + 4}, 0.4);
  }
  vertical_text(c.img, name, x + w + 40, c.y0 + kPanel / 2);
}

cv::Mat hstack(const std::vector<cv::Mat>& cells) {
  int w = 0, h = 0;
  for (const auto& c : cells) w += c.cols, h = std::max(h, c.rows);
  cv::Mat out(h, w, CV_8UC3, kWhite);
  int x = 0;
  for (const auto& c : cells) {
    c.copyTo(out(cv::Rect(x, 0, c.cols, c.rows)));
    x += c.cols;
  }
  return out;
}

// Value map of a 2D field (or a 3D field projected by the minimum along joint 2): C-obstacles black, free cells
// without a finite value light grey. *vmin / *vmax receive the colour scale.
cv::Mat field_image(const CMap& m, const std::vector<float>* values, double* vmin = nullptr, double* vmax = nullptr) {
  const int n0 = m.n[0], n1 = m.n[1], n2 = m.dims() == 3 ? m.n[2] : 1;
  double lo = 0, hi = 0;
  if (values)
    for (float v : *values)
      if (std::isfinite(v)) lo = std::min(lo, static_cast<double>(v)), hi = std::max(hi, static_cast<double>(v));
  if (hi <= lo) hi = lo + 1e-9;
  if (vmin) *vmin = lo;
  if (vmax) *vmax = hi;
  cv::Mat gray(n1, n0, CV_8UC1), mask(n1, n0, CV_8UC1), unreached(n1, n0, CV_8UC1, cv::Scalar(0));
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
      if (values) {
        const bool finite = std::isfinite(best);
        unreached.at<uint8_t>(row, i) = finite || blocked == n2 ? 0 : 255;
        const double u = finite ? std::clamp((best - lo) / (hi - lo), 0.0, 1.0) : 1.0;
        gray.at<uint8_t>(row, i) = static_cast<uint8_t>(std::lround(255 * (1 - u)));
      } else {
        gray.at<uint8_t>(row, i) = static_cast<uint8_t>(255 - 200 * blocked / n2);
      }
    }
  }
  cv::Mat color;
  if (values) {
    cv::applyColorMap(gray, color, cv::COLORMAP_JET);
    color.setTo(kUnreached, unreached != 0);
    color.setTo(kBlack, mask == 0);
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

// A start (circle) or goal (square) marker with a white ring and its name beside it.
void marker(cv::Mat& img, cv::Point p, bool is_start) {
  if (is_start) {
    cv::circle(img, p, 8, kWhite, cv::FILLED, cv::LINE_AA);
    cv::circle(img, p, 6, kStartColor, cv::FILLED, cv::LINE_AA);
  } else {
    cv::rectangle(img, p - cv::Point(8, 8), p + cv::Point(8, 8), kWhite, cv::FILLED);
    cv::rectangle(img, p - cv::Point(6, 6), p + cv::Point(6, 6), kGoalColor, cv::FILLED);
  }
  const std::string name = is_start ? "start" : "goal";
  const int w = text_width(name, 0.5);
  int x = p.x + 11, y = p.y + 5;
  if (x + w > img.cols - 2) x = p.x - 11 - w;
  y = std::clamp(y, 14, img.rows - 4);
  outlined_text(img, name, {x, y});
}

void draw_path_cmap(cv::Mat& img, const CMap& m, const Path& path, const Config& start, const Config& goal) {
  for (std::size_t i = 1; i < path.size(); ++i)
    cv::line(img, cmap_point(m, path[i - 1]), cmap_point(m, path[i]), kWhite, 2, cv::LINE_AA);
  if (start.size() >= 2) marker(img, cmap_point(m, start), true);
  if (goal.size() >= 2) marker(img, cmap_point(m, goal), false);
}

// Top view (x right, y up) or side view (x right, z up) of the workspace with capsules at poses along the path
// (blue at the start to red at the goal), start and goal poses labelled at the tip of the last link.
Cell workspace_cell(const PlanningScene& scene, const Path& path, const Config& start, const Config& goal, bool side,
                    const std::string& title) {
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
  cv::Mat img(kPanel, kPanel, CV_8UC3, kWhite);
  ws.for_each_occupied([&](int x, int y, int z) {
    Eigen::Vector3d blo, bhi;
    ws.box(x, y, z, &blo, &bhi);
    cv::rectangle(img, px(Eigen::Vector3d(blo.x(), side ? blo.y() : bhi.y(), side ? bhi.z() : blo.z())),
                  px(Eigen::Vector3d(bhi.x(), side ? bhi.y() : blo.y(), side ? blo.z() : bhi.z())), kGrey, cv::FILLED);
  });
  auto draw_pose = [&](const Config& q, double t) {
    const cv::Scalar color(255 * (1 - t), 60, 255 * t);
    for (const auto& c : scene.robot().bodies(q)) {
      const int r = std::max(1, static_cast<int>(c.radius / span * kPanel));
      cv::line(img, px(c.a), px(c.b), color, 2 * r, cv::LINE_AA);
    }
  };
  // Eight poses at equal joint-space arc length along the path.
  const double total = path_length(path);
  const int poses = path.size() < 2 ? 0 : 8;
  for (int k = 0; k < poses; ++k) {
    const double t = static_cast<double>(k) / (poses - 1);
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
    draw_pose(q, t);
  }
  const bool start_ok = scene.robot().within_limits(start), goal_ok = scene.robot().within_limits(goal);
  if (poses == 0 && start_ok) draw_pose(start, 0);
  if (poses == 0 && goal_ok) draw_pose(goal, 1);
  auto tip = [&](const Config& q) { return px(scene.robot().bodies(q).back().b); };
  if (start_ok) marker(img, tip(start), true);
  if (goal_ok) marker(img, tip(goal), false);
  const char* names = "xyz";
  return make_cell(img, title, {std::string(1, names[a]) + " (m)", lo[a], lo[a] + span},
                   {std::string(1, names[b]) + " (m)", lo[b], lo[b] + span}, false);
}

void save(const std::string& path, const cv::Mat& img) {
  save_png(path, img);
}

}  // namespace

std::vector<std::string> joint_axis_names(const std::string& kind, int dof) {
  std::vector<std::string> names;
  if (kind == "planar") names = {"q0 shoulder", "q1 elbow"};
  if (kind == "arm3") names = {"q0 yaw", "q1 shoulder pitch", "q2 elbow pitch"};
  names.resize(static_cast<std::size_t>(std::max(dof, 0)));
  for (int j = 0; j < dof; ++j) {
    std::string& n = names[static_cast<std::size_t>(j)];
    if (n.empty()) n = "q" + std::to_string(j);
    n += " (rad)";
  }
  return names;
}

void render_cmap_png(const std::string& path, const CMap& m, const std::string& robot_kind) {
  const auto names = joint_axis_names(robot_kind, m.dims());
  if (m.dims() == 2) {
    const Cell c =
        make_cell(field_image(m, nullptr), "C-map (dark: in collision)", {names[0], m.limits[0].min, m.limits[0].max},
                  {names[1], m.limits[1].min, m.limits[1].max}, false);
    save(path, c.img);
    return;
  }
  // 3D: 8 slices along joint 2, in two rows, with the axes named below.
  const int slices = 8, side = 200;
  cv::Mat out(2 * (side + 24) + 44, 4 * side, CV_8UC3, kWhite);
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
    cv::rectangle(out, {x + 1, y - 1}, {x + side - 2, y + side - 4}, kBlack, 1);
    char t[64];
    std::snprintf(t, sizeof t, "q2 = %.2f rad", m.limits[2].min + (k + 0.5) * m.step(2));
    text(out, t, {x + 4, y - 6}, 0.45);
  }
  char caption[256];
  std::snprintf(caption, sizeof caption, "each slice: %s across [%.2f, %.2f], %s up [%.2f, %.2f]; dark: in collision",
                names[0].c_str(), m.limits[0].min, m.limits[0].max, names[1].c_str(), m.limits[1].min, m.limits[1].max);
  text(out, caption, {6, out.rows - 16});
  save(path, out);
}

void render_scene_png(const std::string& path, const PlanningScene& scene, const Path& trajectory,
                      const Config& goal_in, const Config& start_in, const LearnedContext* learned) {
  const CMap& m = scene.cmap();
  const RobotModel& robot = scene.robot();
  const Config start = start_in.size() > 0 ? start_in : (trajectory.empty() ? Config() : trajectory.front());
  const Config goal = goal_in.size() > 0 ? goal_in : Config();
  const bool have_goal = goal.size() == m.dims() && robot.within_limits(goal);
  const Config start_mark = start.size() == m.dims() && robot.within_limits(start) ? start : Config();
  const Config goal_mark = have_goal ? goal : Config();
  std::vector<cv::Mat> cells;
  if (robot.dof() == 3) {
    cells.push_back(workspace_cell(scene, trajectory, start_mark, goal_mark, false, "workspace, top view").img);
    cells.push_back(workspace_cell(scene, trajectory, start_mark, goal_mark, true, "workspace, side view").img);
  } else {
    cells.push_back(workspace_cell(scene, trajectory, start_mark, goal_mark, false, "workspace and robot poses").img);
  }
  const auto names = joint_axis_names(robot.kind(), m.dims());
  const Axis ax{names[0], m.limits[0].min, m.limits[0].max}, ay{names[1], m.limits[1].min, m.limits[1].max};
  const std::string over = m.dims() == 3 ? ", min over q2" : "";
  if (have_goal) {
    const CostField field = dijkstra(m, m.flat(m.cell_of(goal)));
    double lo = 0, hi = 1;
    cv::Mat img = field_image(m, &field.cost, &lo, &hi);
    draw_path_cmap(img, m, trajectory, start_mark, goal_mark);
    Cell c = make_cell(img, "Dijkstra cost-to-go" + over + ", path", ax, ay, true);
    colour_bar(c, lo, hi, "cost-to-go (rad)");
    cells.push_back(c.img);
    if (auto fn = learned ? learned->function(goal) : nullptr) {
      std::vector<float> learned(m.total());
      for (std::size_t i = 0; i < m.total(); ++i) learned[i] = static_cast<float>(fn->value(m.center(i)));
      cv::Mat li = field_image(m, &learned, &lo, &hi);
      draw_path_cmap(li, m, trajectory, start_mark, goal_mark);
      Cell lc = make_cell(li, "learned cost-to-go (c2g-HOF)" + over, ax, ay, true);
      colour_bar(lc, lo, hi, "learned cost-to-go (rad)");
      cells.push_back(lc.img);
    }
  } else {
    cv::Mat img = field_image(m, nullptr);
    draw_path_cmap(img, m, trajectory, start_mark, Config());
    cells.push_back(make_cell(img, "C-map (dark: in collision)" + over, ax, ay, false).img);
  }
  cv::Mat out = hstack(cells);
  // One line of legend under the panels.
  cv::Mat legend(26, out.cols, CV_8UC3, kWhite);
  text(legend,
       "black: C-obstacle; light grey: free, no path to the goal; white line: path; robot poses blue (start) "
       "to red (goal)",
       {kLeft, 17}, 0.42);
  cv::vconcat(out, legend, out);
  save(path, out);
}

}  // namespace c2g
