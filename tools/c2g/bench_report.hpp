#pragma once
// The benchmark's outputs: results.csv rows, summary.md, and the paper's Figure 3 plots.
#include <map>
#include <string>
#include <vector>

namespace c2g::tool {

struct BenchRow {
  int workspace, query;
  std::string planner, regime, status;
  double time_ms, length;
  bool verified;
  double optimum;         // Dijkstra grid optimum (plus snap segments) of the same query, radians
  double network_ms;      // c2g: encoder (cold) and goal head, i.e. what a new goal costs; 0 for other planners
  std::string message;    // why a query failed (empty when ok)
  bool straight = false;  // the straight segment from start to goal is free (no planner needs to search)
  std::string phases;     // the planner's phase times, "name=ms" separated by spaces (where a query's time goes)
};

struct BenchInfo {
  std::string robot, command, machine, versions, model;
  std::uint64_t seed;
  int workspaces, queries;
  double seconds;
};

void write_results_csv(const std::string& path, const std::vector<BenchRow>& rows);
// Writes summary.md and the PNGs into `dir`; returns the summary text.
std::string write_summary(const std::string& dir, const std::vector<BenchRow>& rows, const BenchInfo& info);
std::string machine_description();

}  // namespace c2g::tool
