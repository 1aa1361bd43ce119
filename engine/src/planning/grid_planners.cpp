// Grid searches over the C-map: dijkstra (full cost-to-go from the goal), astar, and astar-lazy (cells checked
// with FCL during the search, no C-map, as the paper's A* baseline). Edges are validated lazily: the path's
// segments are verified, failing edges are removed, and the search runs again.
#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include "c2g/common/timer.hpp"
#include "c2g/costtogo/dijkstra.hpp"
#include "c2g/planning/planners.hpp"
#include "c2g/planning/planning_scene.hpp"

namespace c2g {

namespace {

std::uint64_t edge_key(std::size_t a, std::size_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
}

// One search from `goal` backwards (edges are symmetric) until `start` is settled (A*) or everything is (Dijkstra).
// Returns the cells from start to goal, or empty when none.
// Sets *stopped and returns empty when `stop` fires (checked every 8 expansions: astar-lazy's cost FCL checks).
std::vector<std::size_t> search(const CMap& m, std::size_t start, std::size_t goal, bool heuristic,
                                const std::function<bool(std::size_t)>& cell_free,
                                const std::unordered_set<std::uint64_t>& bad_edges, bool settle_all,
                                const Termination& stop, bool* stopped) {
  const GridNeighbours neighbours(m);
  std::vector<float> g(m.total(), kUnreachableCost);
  std::vector<long> parent(m.total(), -1);
  std::vector<uint8_t> closed(m.total(), 0);
  const Config target = m.center(start);
  auto h = [&](std::size_t c) { return heuristic ? static_cast<float>((m.center(c) - target).norm()) : 0.0f; };
  using Item = std::pair<float, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  g[goal] = 0;
  open.push({h(goal), goal});
  std::size_t expanded = 0;
  while (!open.empty()) {
    if ((++expanded & 7) == 0 && stop()) {
      *stopped = true;
      return {};
    }
    const std::size_t u = open.top().second;
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    if (u == start && !settle_all) break;
    neighbours.for_each(u, [&](std::size_t v, float length) {
      if (closed[v] || bad_edges.count(edge_key(u, v)) || !cell_free(v)) return;
      const float nc = g[u] + length;
      if (nc < g[v]) {
        g[v] = nc;
        parent[v] = static_cast<long>(u);
        open.push({nc + h(v), v});
      }
    });
  }
  std::vector<std::size_t> cells;
  if (!std::isfinite(g[start])) return cells;
  for (long c = static_cast<long>(start); c >= 0; c = parent[static_cast<std::size_t>(c)])
    cells.push_back(static_cast<std::size_t>(c));
  return cells;
}

PlanResult lazy_search(const PlanningScene& scene, const Config& from, const Config& to, GridSearch kind, bool smooth,
                       const Termination& stop, const GridSettings& settings) {
  PlanResult out;
  out.status = Status::kNoSolution;
  const CMap& m = scene.cmap();
  const CollisionChecker& checker = scene.checker();
  const long s = scene.snap_to_free_cell(from), g = scene.snap_to_free_cell(to);
  if (s < 0 || g < 0) {
    out.status = Status::kNoSolution;
    out.message = "no free C-map cell next to the start or goal";
    return out;
  }
  // astar-lazy ignores the C-map and asks FCL about each cell it reaches (memoised).
  std::vector<int8_t> memo;
  std::function<bool(std::size_t)> cell_free;
  if (kind == GridSearch::kAStarLazy) {
    memo.assign(m.total(), -1);
    cell_free = [&](std::size_t c) {
      if (memo[c] < 0) memo[c] = checker.in_collision(m.center(c)) ? 0 : 1;
      return memo[c] == 1;
    };
  } else {
    cell_free = [&](std::size_t c) { return !m.blocked(c); };
  }
  std::unordered_set<std::uint64_t> bad;
  Timer search_time;
  double check_ms = 0;
  for (int round = 0; round < settings.max_lazy_rounds; ++round) {
    bool stopped = false;
    const auto cells =
        search(m, static_cast<std::size_t>(s), static_cast<std::size_t>(g), kind != GridSearch::kDijkstra, cell_free,
               bad, kind == GridSearch::kDijkstra, stop, &stopped);
    if (stopped || (round > 0 && stop())) {
      out.status = Status::kTimeout;
      out.message = std::string(stop.reason()) + " during grid search round " + std::to_string(round + 1) + " (" +
                    std::to_string(bad.size()) + " blocked edges removed)";
      return out;
    }
    if (cells.empty()) {
      out.status = Status::kNoSolution;
      out.message = "no collision-free grid path (after removing " + std::to_string(bad.size()) + " blocked edges)";
      return out;
    }
    Timer t;
    // Check the grid edges only; the snap segments were checked by snap_to_free_cell.
    std::size_t failed = cells.size();
    for (std::size_t i = 0; i + 1 < cells.size(); ++i) {
      if (!checker.segment_free(m.center(cells[i]), m.center(cells[i + 1]))) {
        failed = i;
        break;
      }
    }
    check_ms += t.ms();
    if (failed == cells.size()) {
      Path path{from};
      for (std::size_t c : cells) path.push_back(m.center(c));
      path.push_back(to);
      out.time_ms["edge_checks"] = check_ms;
      out.time_ms["search"] = search_time.ms() - check_ms;
      if (smooth) {
        Timer st;
        path = shortcut_path(checker, path);
        out.time_ms["smooth"] = st.ms();
      }
      out.trajectory = std::move(path);
      out.status = Status::kOk;
      out.verified = true;  // snap segments, grid edges and shortcuts were all checked
      return out;
    }
    bad.insert(edge_key(cells[failed], cells[failed + 1]));
  }
  out.status = Status::kNoSolution;
  out.message = "gave up after " + std::to_string(settings.max_lazy_rounds) + " rounds of edge repair";
  return out;
}

class GridPlanner : public Planner {
 public:
  GridPlanner(const std::string& name, GridSearch kind, GridSettings settings)
      : Planner(name), kind_(kind), settings_(settings) {}

  PlanResult plan(const PlanningScene& scene, const PlanQuery& q) override {
    return lazy_search(scene, q.start, q.goal, kind_, q.options.smooth, q.stop, settings_);
  }

 private:
  GridSearch kind_;
  GridSettings settings_;
};

}  // namespace

PlanResult lazy_grid_astar(const PlanningScene& scene, const Config& from, const Config& to, bool smooth,
                           const Termination& stop, const GridSettings& settings) {
  return lazy_search(scene, from, to, GridSearch::kAStar, smooth, stop, settings);
}

Path shortcut_path(const CollisionChecker& checker, const Path& path) {
  if (path.size() <= 2) return path;
  Path out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    // Longest jump first, halving on failure; a neighbour jump is an edge of the verified input.
    while (j > i + 1 && (checker.collides_along(path[i], path[j]) || !checker.segment_free(path[i], path[j])))
      j = i + (j - i) / 2;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

std::unique_ptr<Planner> make_grid_planner(const std::string& name, GridSearch kind, GridSettings settings) {
  return std::make_unique<GridPlanner>(name, kind, settings);
}

}  // namespace c2g
