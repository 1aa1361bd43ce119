#include "bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>
#include <thread>

#include "bench_stats.hpp"
#include "render.hpp"

namespace c2g::tool {

namespace {

// RFC 4180: a field with commas or quotes is quoted, quotes doubled.
std::string csv_quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + '"';
}

const std::vector<std::string> kOrder = {"c2g", "c2g-raw", "dijkstra", "astar", "astar-lazy", "rrt", "rrtconnect"};

}  // namespace

void write_results_csv(const std::string& path, const std::vector<BenchRow>& rows) {
  std::ofstream out(path);
  out << "workspace,query,planner,regime,status,time_ms,length,verified,optimum,network_ms,message,straight,phases\n";
  out.precision(10);
  for (const auto& r : rows)
    out << r.workspace << ',' << r.query << ',' << r.planner << ',' << r.regime << ',' << r.status << ',' << r.time_ms
        << ',' << r.length << ',' << (r.verified ? "true" : "false") << ',' << r.optimum << ',' << r.network_ms << ','
        << csv_quoted(r.message) << ',' << (r.straight ? "true" : "false") << ',' << r.phases << '\n';
}

std::string machine_description() {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpu, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

std::string write_summary(const std::string& dir, const std::vector<BenchRow>& rows, const BenchInfo& info) {
  std::vector<std::string> planners;
  for (const auto& p : kOrder)
    if (std::any_of(rows.begin(), rows.end(), [&](const BenchRow& r) { return r.planner == p; })) planners.push_back(p);
  // Per query key (workspace, query) -> planner -> row.
  std::map<std::pair<int, int>, std::map<std::string, const BenchRow*>> by_query;
  for (const auto& r : rows) by_query[{r.workspace, r.query}][r.planner] = &r;

  std::ostringstream md;
  md << "# c2g benchmark: " << info.robot << "\n\n";
  md << "- command: `" << info.command << "`\n- machine: " << info.machine << "\n- versions: " << info.versions
     << "\n- model: " << info.model << "\n- seed: " << info.seed << " (workspaces never used in training)\n- "
     << info.workspaces << " workspaces x " << info.queries << " queries; wall time " << num(info.seconds, 4)
     << " s\n\n";
  md << "Cold = first query on a new workspace (C-map, and for c2g the network encoding, counted in it); warm = the "
        "other queries on the cached workspace. Success = status ok and every segment verified by the certified "
        "checker (docs/contract.md). "
        "Lengths in radians of joint space, normalised by `astar` on the same query (and by the Dijkstra grid "
        "optimum).\n\n";
  md << "| planner | success | warm median ms | warm p90 ms | warm p99 ms | warm mean ms | warm sd ms | cold median ms "
        "| cold p90 ms | cold p99 ms | length / astar (mean +- sd) | length / Dijkstra (mean, median) |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<double> bar_time_mean, bar_time_sd, bar_len_mean, bar_len_sd;
  std::vector<Series> hist;
  for (const auto& p : planners) {
    std::vector<double> warm, cold, norm_astar, norm_opt;
    int ok = 0, n = 0;
    for (const auto& r : rows) {
      if (r.planner != p) continue;
      ++n;
      const bool success = r.status == "ok" && r.verified;
      ok += success;
      if (!success) continue;
      (r.regime == "cold" ? cold : warm).push_back(r.time_ms);
      const auto& q = by_query[{r.workspace, r.query}];
      const auto a = q.find("astar");
      if (a != q.end() && a->second->status == "ok" && a->second->length > 0)
        norm_astar.push_back(r.length / a->second->length);
      if (r.optimum > 0) norm_opt.push_back(r.length / r.optimum);
    }
    md << "| " << p << " | " << num(100.0 * ok / std::max(1, n), 4) << "% (" << ok << "/" << n << ") | "
       << num(median(warm)) << " | " << num(percentile(warm, 0.9)) << " | " << num(percentile(warm, 0.99)) << " | "
       << num(mean(warm)) << " | " << num(stddev(warm)) << " | " << num(median(cold)) << " | "
       << num(percentile(cold, 0.9)) << " | " << num(percentile(cold, 0.99)) << " | " << num(mean(norm_astar)) << " +- "
       << num(stddev(norm_astar)) << " | " << num(mean(norm_opt)) << ", " << num(median(norm_opt)) << " |\n";
    bar_time_mean.push_back(mean(warm));
    bar_time_sd.push_back(stddev(warm));
    bar_len_mean.push_back(mean(norm_astar));
    bar_len_sd.push_back(stddev(norm_astar));
    hist.push_back({p, {}, warm});
  }
  std::set<std::pair<int, int>> straight_queries;
  for (const auto& r : rows)
    if (r.straight) straight_queries.insert({r.workspace, r.query});
  md << "\n## Speed-up of c2g\n\nMedian over queries that both planners solved of (other planner's time / c2g's time), "
        "warm and cold separately; above 1 means c2g is faster. "
     << num(100.0 * straight_queries.size() / std::max<std::size_t>(1, by_query.size()), 3)
     << "% of the queries have a free straight segment from start to goal (every planner may find it quickly; "
        "c2g's descent takes it when the distance field certifies it): the last columns leave them out.\n\n"
        "| against | warm | cold | queries (warm) | warm, bent queries only | queries |\n|---|---|---|---|---|---|\n";
  for (const auto& p : planners) {
    if (p == "c2g") continue;
    std::vector<double> warm, cold, bent;
    for (const auto& [key, q] : by_query) {
      const auto a = q.find("c2g"), b = q.find(p);
      if (a == q.end() || b == q.end()) continue;
      if (a->second->status != "ok" || b->second->status != "ok" || !a->second->verified || !b->second->verified)
        continue;
      const double ratio = b->second->time_ms / std::max(1e-6, a->second->time_ms);
      (a->second->regime == "cold" ? cold : warm).push_back(ratio);
      if (a->second->regime == "warm" && !straight_queries.count(key)) bent.push_back(ratio);
    }
    md << "| " << p << " | " << num(median(warm)) << "x | " << num(median(cold)) << "x | " << warm.size() << " | "
       << num(median(bent)) << "x | " << bent.size() << " |\n";
  }
  for (const std::string p : {"c2g", "c2g-raw"}) {
    std::vector<double> net, rest;
    for (const auto& r : rows)
      if (r.planner == p && r.regime == "warm" && r.status == "ok") {
        net.push_back(r.network_ms);
        rest.push_back(r.time_ms - r.network_ms);
      }
    if (net.empty()) continue;
    md << "\n"
       << p << " on a cached workspace: a new goal costs the goal head, median " << num(median(net))
       << " ms; a new start on a cached goal costs the rest (gradient following, verification, repair), median "
       << num(median(rest)) << " ms.\n";
  }
  md << "\n## The paper's figures (extended abstract, same protocol: 200 workspaces x 50 queries)\n\n"
        "| | paper 2D | paper 3D |\n|---|---|---|\n| c2g-HOF vs RRT | 14x faster | n/a |\n| c2g-HOF vs A* | 5x faster "
        "| "
        "4x faster |\n| length vs A* | +5% | +17% |\n| success | 99% | n/a |\n\n"
        "The paper did not check its trajectories between waypoints; every success counted here is verified.\n\n"
        "![times](times_histogram.png) ![time](time_mean_sd.png) ![length](length_mean_sd.png)\n";
  std::ofstream(dir + "/summary.md") << md.str();  // before drawing: a missing render library loses no table
  render().histogram(dir + "/times_histogram.png", info.robot + ": warm planning time (ms), share of queries", hist, 30,
                     true);
  render().bar_chart(dir + "/time_mean_sd.png", info.robot + ": warm planning time, mean and sd (ms)", planners,
                     bar_time_mean, bar_time_sd, true);
  render().bar_chart(dir + "/length_mean_sd.png", info.robot + ": path length / astar, mean and sd", planners,
                     bar_len_mean, bar_len_sd, false);
  return md.str();
}

}  // namespace c2g::tool
