#include "c2g/learning/dataset.hpp"

#include <cmath>
#include <queue>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/common/status.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g {

namespace {

void fill_rect(std::vector<uint8_t>& img, int side, double cx, double cy, double w, double h, double angle,
               uint8_t value) {
  // Rotated rectangle in metres on a 1 m picture; y up, row 0 at the top.
  const double ca = std::cos(angle), sa = std::sin(angle);
  const double reach = std::hypot(w, h) / 2;
  const int c0 = std::max(0, static_cast<int>((cx - reach) * side)),
            c1 = std::min(side - 1, static_cast<int>((cx + reach) * side));
  const int y0 = std::max(0, static_cast<int>((cy - reach) * side)),
            y1 = std::min(side - 1, static_cast<int>((cy + reach) * side));
  for (int yi = y0; yi <= y1; ++yi) {
    for (int c = c0; c <= c1; ++c) {
      const double x = (c + 0.5) / side - cx, y = (yi + 0.5) / side - cy;
      const double u = ca * x + sa * y, v = -sa * x + ca * y;
      if (std::abs(u) <= w / 2 && std::abs(v) <= h / 2) {
        auto& px = img[static_cast<std::size_t>(side - 1 - yi) * side + c];
        px = std::max(px, value);
      }
    }
  }
}

void fill_disc(std::vector<uint8_t>& img, int side, double cx, double cy, double radius, uint8_t value) {
  const int c0 = std::max(0, static_cast<int>((cx - radius) * side)),
            c1 = std::min(side - 1, static_cast<int>((cx + radius) * side));
  const int y0 = std::max(0, static_cast<int>((cy - radius) * side)),
            y1 = std::min(side - 1, static_cast<int>((cy + radius) * side));
  for (int yi = y0; yi <= y1; ++yi)
    for (int c = c0; c <= c1; ++c)
      if (std::hypot((c + 0.5) / side - cx, (yi + 0.5) / side - cy) <= radius) {
        auto& px = img[static_cast<std::size_t>(side - 1 - yi) * side + c];
        px = std::max(px, value);
      }
}

}  // namespace

void check_shapes(const std::string& shapes) {
  if (shapes != "rects" && shapes != "mixed" && shapes != "shapes")
    throw InputError("unknown obstacle family '" + shapes + "' (known: rects, mixed, shapes)");
}

std::vector<uint8_t> random_height_levels(const RobotModel& robot, int side, double narrow_share, int levels,
                                          std::mt19937_64& rng, const std::string& family) {
  check_shapes(family);
  std::vector<uint8_t> img(static_cast<std::size_t>(side) * side, 0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  auto level = [&] { return static_cast<uint8_t>(1 + std::min(levels - 1, static_cast<int>(uni(rng) * levels))); };
  const Eigen::Vector3d base = robot.base();
  // Obstacles stay clear of the base (one there would block every configuration) and within reach.
  auto place = [&](double rmin, double rmax, double* x, double* y, double* ang) {
    const double r = rmin + (rmax - rmin) * uni(rng), a = 2 * M_PI * uni(rng);
    *x = base.x() + r * std::cos(a);
    *y = base.y() + r * std::sin(a);
    *ang = a;
  };
  // "mixed" draws its family per workspace; the draw comes after the family-independent ones above.
  const bool shapes = family == "shapes" || (family == "mixed" && uni(rng) < 0.5);
  if (!shapes) {
    const int blobs = 1 + static_cast<int>(uni(rng) * 4);
    for (int i = 0; i < blobs; ++i) {
      double x, y, a;
      place(0.12, 0.5, &x, &y, &a);
      fill_rect(img, side, x, y, 0.02 + 0.12 * uni(rng), 0.02 + 0.12 * uni(rng), M_PI * uni(rng), level());
    }
  } else {
    // Other shapes, sizes and densities: discs, L-shapes, thin bars and small clutter, 1-8 of them.
    const int blobs = 1 + static_cast<int>(uni(rng) * 8);
    for (int i = 0; i < blobs; ++i) {
      double x, y, a;
      place(0.12, 0.5, &x, &y, &a);
      const double kind = uni(rng);
      const uint8_t h = level();
      if (kind < 0.3) {
        fill_disc(img, side, x, y, 0.01 + 0.08 * uni(rng), h);
      } else if (kind < 0.5) {
        const double len = 0.06 + 0.12 * uni(rng), th = 0.015 + 0.03 * uni(rng), ang = M_PI * uni(rng);
        fill_rect(img, side, x, y, len, th, ang, h);
        fill_rect(img, side, x + (len - th) / 2 * std::cos(ang) - (len - th) / 2 * std::sin(ang),
                  y + (len - th) / 2 * std::sin(ang) + (len - th) / 2 * std::cos(ang), th, len, ang, h);
      } else if (kind < 0.7) {
        fill_rect(img, side, x, y, 0.1 + 0.2 * uni(rng), 0.01 + 0.015 * uni(rng), M_PI * uni(rng), h);
      } else if (kind < 0.85) {
        for (int k = 0; k < 3 + static_cast<int>(uni(rng) * 5); ++k)
          fill_rect(img, side, x + 0.08 * (uni(rng) - 0.5), y + 0.08 * (uni(rng) - 0.5), 0.015 + 0.02 * uni(rng),
                    0.015 + 0.02 * uni(rng), M_PI * uni(rng), h);
      } else {
        fill_rect(img, side, x, y, 0.02 + 0.2 * uni(rng), 0.02 + 0.2 * uni(rng), M_PI * uni(rng), h);
      }
    }
  }
  if (uni(rng) < narrow_share) {
    // A wall across the reach with a gap a little wider than a link: the arm must thread through it.
    double x, y, a;
    place(0.15, 0.32, &x, &y, &a);
    const double gap = 0.045 + 0.04 * uni(rng), len = 0.12 + 0.2 * uni(rng), thick = 0.015 + 0.03 * uni(rng);
    const double tx = -std::sin(a), ty = std::cos(a);  // wall direction, tangent to the circle around the base
    const double off = (gap + len) / 2;
    const uint8_t h = level();
    fill_rect(img, side, x + off * tx, y + off * ty, len, thick, a + M_PI / 2, h);
    fill_rect(img, side, x - off * tx, y - off * ty, len, thick, a + M_PI / 2, h);
  }
  return img;
}

std::vector<uint8_t> random_workspace_image(const RobotModel& robot, int side, double narrow_share,
                                            std::mt19937_64& rng, const std::string& shapes) {
  auto img = random_height_levels(robot, side, narrow_share, 1, rng, shapes);
  for (auto& px : img) px = px ? 0 : 255;
  return img;
}

Workspace random_workspace(const RobotModel& robot, const DatasetOptions& opt, std::mt19937_64& rng) {
  SourceParams io;
  io.mpp = 1.0 / opt.image_side;
  if (!robot.has_table()) {
    const auto img = random_workspace_image(robot, opt.image_side, opt.narrow_share, rng, opt.shapes);
    return workspace_from_gray(img, opt.image_side, opt.image_side, robot, io, "random");
  }
  // Boxes of several heights on the table: layers of kLayer metres, so all workspaces share one grid geometry
  // (and one C-map table).
  constexpr double kLayer = 0.05;
  const int levels = std::max(1, static_cast<int>(std::lround(opt.extrude_max / kLayer)));
  const auto heights = random_height_levels(robot, opt.image_side, opt.narrow_share, levels, rng, opt.shapes);
  Workspace ws;
  ws.description = "random boxes";
  ws.origin = Eigen::Vector3d(0, 0, robot.table_z());
  ws.voxel = Eigen::Vector3d(io.mpp, io.mpp, kLayer);
  ws.size = Eigen::Vector3i(opt.image_side, opt.image_side, levels);
  ws.occupied.assign(static_cast<std::size_t>(opt.image_side) * opt.image_side * levels, 0);
  for (int r = 0; r < opt.image_side; ++r)
    for (int c = 0; c < opt.image_side; ++c)
      for (int z = 0; z < heights[static_cast<std::size_t>(r) * opt.image_side + c]; ++z)
        ws.occupied[ws.index(c, opt.image_side - 1 - r, z)] = 1;
  return ws;
}

CostField clearance_dijkstra(const CMap& m, std::size_t goal, double penalty) {
  if (penalty <= 0) return dijkstra(m, goal);
  const GridNeighbours neighbours(m);
  // Cells next to a C-obstacle cost more to enter: learned paths then keep off the boundaries they would clip.
  std::vector<float> weight(m.total(), 1.0f);
  for (std::size_t c = 0; c < m.total(); ++c) {
    if (m.blocked(c)) continue;
    neighbours.for_each(c, [&](std::size_t v, float) {
      if (m.blocked(v)) weight[c] = static_cast<float>(1 + penalty);
    });
  }
  return dijkstra_weighted(m, goal, &weight);
}

Config random_free_config(const PlanningScene& scene, std::mt19937_64& rng, long component) {
  const auto& lim = scene.robot().limits();
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int attempt = 0; attempt < 200000; ++attempt) {
    Config q(scene.robot().dof());
    for (int j = 0; j < q.size(); ++j) q[j] = lim[j].min + uni(rng) * (lim[j].max - lim[j].min);
    if (scene.checker().in_collision(q)) continue;
    const long cell = scene.snap_to_free_cell(q);
    if (cell < 0) continue;
    if (component >= 0 && scene.components()[static_cast<std::size_t>(cell)] != component) continue;
    return q;
  }
  throw InputError("no free configuration found in this workspace");
}

Sample make_sample(const RobotModel& robot, const DatasetOptions& opt, std::uint64_t seed, std::uint64_t index,
                   Workspace* workspace, CMapTables* tables) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(index >> 32)};
  std::mt19937_64 rng(seq);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  Sample s;
  std::vector<std::size_t> free;
  for (int attempt = 0;; ++attempt) {
    Workspace ws = random_workspace(robot, opt, rng);
    s.cmap = build_cmap_fast(robot, ws, tables);
    if (workspace) *workspace = std::move(ws);
    free.clear();
    for (std::size_t c = 0; c < s.cmap.total(); ++c)
      if (!s.cmap.blocked(c)) free.push_back(c);
    if (free.size() >= s.cmap.total() / 10 || attempt > 20) break;  // skip nearly solid worlds
  }
  if (free.empty()) {
    s.goal = s.cmap.center(0);
    return s;
  }
  const std::size_t goal = free[static_cast<std::size_t>(uni(rng) * free.size()) % free.size()];
  s.goal = s.cmap.center(goal);
  const CostField field = clearance_dijkstra(s.cmap, goal, opt.clearance_penalty);
  const int d = s.cmap.dims();
  // Boundary cells: free cells with a blocked neighbour (along an axis).
  std::vector<std::size_t> boundary;
  for (std::size_t c : free) {
    const auto idx = s.cmap.unflat(c);
    bool edge = false;
    for (int j = 0; j < d && !edge; ++j)
      for (int o : {-1, 1}) {
        auto nb = idx;
        nb[j] += o;
        if (nb[j] >= 0 && nb[j] < s.cmap.n[j] && s.cmap.blocked(s.cmap.flat(nb))) edge = true;
      }
    if (edge && std::isfinite(field.cost[c])) boundary.push_back(c);
  }
  std::normal_distribution<double> gauss(0.0, 1.0);
  int guard = 0;
  while (static_cast<int>(s.label.size()) < opt.points && guard++ < opt.points * 20) {
    const double kind = uni(rng);
    Config q(d);
    if (kind < 0.4 || boundary.empty()) {
      for (int j = 0; j < d; ++j)
        q[j] = s.cmap.limits[j].min + uni(rng) * (s.cmap.limits[j].max - s.cmap.limits[j].min);
    } else if (kind < 0.85) {
      const Config c = s.cmap.center(boundary[static_cast<std::size_t>(uni(rng) * boundary.size()) % boundary.size()]);
      for (int j = 0; j < d; ++j) q[j] = c[j] + (uni(rng) - 0.5) * s.cmap.step(j);
    } else {
      for (int j = 0; j < d; ++j) q[j] = s.goal[j] + 2 * s.cmap.step(j) * gauss(rng);
    }
    bool inside = true;
    for (int j = 0; j < d; ++j) inside = inside && q[j] >= s.cmap.limits[j].min && q[j] <= s.cmap.limits[j].max;
    if (!inside) continue;
    const std::size_t cell = s.cmap.flat(s.cmap.cell_of(q));
    if (s.cmap.blocked(cell) || !std::isfinite(field.cost[cell])) continue;
    const float label = interpolate_cost(s.cmap, field, q);
    if (!std::isfinite(label)) continue;
    for (int j = 0; j < d; ++j) s.q.push_back(static_cast<float>(q[j]));
    s.label.push_back(label);
  }
  return s;
}

}  // namespace c2g
