// bench_service: round-trip latency (median, p99) and throughput of the DDS service against the in-process
// planner on the same queries, for warm (cached) and cold (new) workspaces. Starts its own c2g-server child on
// a random loopback domain (or C2G_DOMAIN_ID).
//   bench_service [--queries N] [--cold N] [--clients N] [--planner NAME] [--server-bin PATH]
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <future>
#include <map>
#include <random>
#include <thread>

#include "c2g/client/client.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace_source.hpp"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::vector<uint8_t> pgm(int side, int seed, int boxes, int box) {
  std::string h = "P5\n" + std::to_string(side) + " " + std::to_string(side) + "\n255\n";
  std::vector<uint8_t> out(h.begin(), h.end());
  std::vector<uint8_t> px(static_cast<std::size_t>(side) * side, 255);
  std::mt19937 rng(static_cast<unsigned>(seed));
  for (int b = 0; b < boxes; ++b) {
    int r0 = static_cast<int>(rng() % (side - box)), c0 = static_cast<int>(rng() % (side - box));
    if (std::abs(r0 + box / 2 - side / 2) < side / 8 && std::abs(c0 + box / 2 - side / 2) < side / 8) continue;
    for (int r = r0; r < r0 + box; ++r)
      for (int c = c0; c < c0 + box; ++c) px[static_cast<std::size_t>(r) * side + c] = 0;
  }
  out.insert(out.end(), px.begin(), px.end());
  return out;
}

struct Stats {
  double median = 0, p99 = 0, mean = 0;
};
Stats stats(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median = v[v.size() / 2];
  s.p99 = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * v.size()))];
  for (double x : v) s.mean += x / v.size();
  return s;
}

void row(const char* what, const Stats& s, double throughput) {
  std::printf("| %-44s | %9.3f | %9.3f | %10.1f |\n", what, s.median, s.p99, throughput);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"c2g service benchmark"};
  int queries = 300, cold = 10, clients = 4;
  std::string planner = "astar", server_bin = C2G_SERVER_BIN, robots = C2G_SOURCE_DIR "/models/robots";
  app.add_option("--queries", queries, "warm queries")->capture_default_str();
  app.add_option("--cold", cold, "cold workspaces")->capture_default_str();
  app.add_option("--clients", clients, "concurrent clients for the throughput run")->capture_default_str();
  app.add_option("--planner", planner)->capture_default_str();
  app.add_option("--server-bin", server_bin)->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  int domain;
  if (const char* env = std::getenv("C2G_DOMAIN_ID")) {
    domain = std::atoi(env);
  } else {
    std::random_device rd;
    domain = static_cast<int>(1 + rd() % 200);
  }
  // Queries: random configurations, the same for both paths.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  std::vector<std::pair<std::vector<double>, std::vector<double>>> qs;
  for (int i = 0; i < queries; ++i) qs.push_back({{u(rng), u(rng)}, {u(rng), u(rng)}});

  std::printf("planner %s, planar2, 256x256 image with 6 boxes, %d warm queries, %d cold workspaces\n\n",
              planner.c_str(), queries, cold);
  std::printf("| %-44s | %9s | %9s | %10s |\n", "path", "median ms", "p99 ms", "queries/s");
  std::printf("|%s|%s|%s|%s|\n", std::string(46, '-').c_str(), std::string(11, '-').c_str(),
              std::string(11, '-').c_str(), std::string(12, '-').c_str());

  // ---- in-process ----
  c2g::WorkspaceSpec spec;
  spec.kind = "image";
  spec.name = "bench.pgm";
  auto bytes = pgm(256, 1, 6, 16);
  auto scene_robot = c2g::load_robot(robots + "/planar2.yaml");
  auto scene = std::make_shared<c2g::PlanningScene>(scene_robot, c2g::load_workspace(bytes, *scene_robot, spec));
  scene->cmap();
  std::vector<double> lat;
  std::map<std::string, int> statuses;
  for (int i = 0; i < 20; ++i) {  // warm up as the service path does (lazy structures, caches)
    c2g::PlanRequest req;
    req.start = Eigen::Map<const c2g::Config>(qs[i].first.data(), 2);
    req.goal = Eigen::Map<const c2g::Config>(qs[i].second.data(), 2);
    req.planner = planner;
    scene->plan(req);
  }
  auto t0 = Clock::now();
  for (const auto& [s, g] : qs) {
    c2g::PlanRequest req;
    req.start = Eigen::Map<const c2g::Config>(s.data(), 2);
    req.goal = Eigen::Map<const c2g::Config>(g.data(), 2);
    req.planner = planner;
    auto t = Clock::now();
    auto res = scene->plan(req);
    lat.push_back(ms_since(t));
    ++statuses[c2g::to_string(res.status)];
  }
  double total = ms_since(t0);
  row("in-process, warm scene, 1 thread", stats(lat), 1000.0 * queries / total);

  std::vector<double> cold_lat;
  for (int i = 0; i < cold; ++i) {
    auto b = pgm(256, 1000 + i, 6, 16);
    auto t = Clock::now();
    auto rb = c2g::load_robot(robots + "/planar2.yaml");
    auto sc = std::make_shared<c2g::PlanningScene>(rb, c2g::load_workspace(b, *rb, spec));
    c2g::PlanRequest req;
    req.start = Eigen::Map<const c2g::Config>(qs[i].first.data(), 2);
    req.goal = Eigen::Map<const c2g::Config>(qs[i].second.data(), 2);
    req.planner = planner;
    sc->plan(req);
    cold_lat.push_back(ms_since(t));
  }
  row("in-process, cold (load + C-map + plan)", stats(cold_lat), 1000.0 / stats(cold_lat).mean);

  // ---- service ---- (started only now: its start-up would steal CPU from the in-process runs)
  std::vector<std::string> args{server_bin,    "--domain", std::to_string(domain), "--robots-dir", robots,
                                "--log-level", "warn"};
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, cargs[0], nullptr, nullptr, cargs.data(), environ) != 0) {
    std::fprintf(stderr, "cannot start %s\n", server_bin.c_str());
    return 1;
  }

  c2g::ClientOptions co;
  co.dds.domain = domain;
  c2g::Client client(co);
  if (!client.connect(30.0)) {
    std::fprintf(stderr, "%s\n", client.last_error().c_str());
    kill(pid, SIGKILL);
    return 1;
  }
  c2g::WorkspaceUpload up;
  up.robot = "planar2";
  up.kind = "image";
  up.name = "bench.pgm";
  up.data = bytes;
  auto ws = client.load_workspace(up);
  if (ws.status != c2g::WireStatus::STATUS_OK) {
    std::fprintf(stderr, "load failed: %s\n", ws.message.c_str());
    kill(pid, SIGKILL);
    return 1;
  }
  c2g::PlanParams pp;
  pp.planner = planner;
  for (int i = 0; i < 20; ++i) client.plan(ws.workspace_id, qs[i].first, {qs[i].second}, pp);  // warm up
  lat.clear();
  std::vector<double> server_ms;
  t0 = Clock::now();
  for (const auto& [s, g] : qs) {
    auto t = Clock::now();
    auto r = client.plan(ws.workspace_id, s, {g}, pp);
    lat.push_back(ms_since(t));
    server_ms.push_back(r.server_ms);
  }
  total = ms_since(t0);
  row("service, warm workspace, 1 client", stats(lat), 1000.0 * queries / total);
  row("  (of which server-side handling)", stats(server_ms), 0);

  // Throughput: several clients, each sequential.
  std::atomic<int> done{0};
  t0 = Clock::now();
  std::vector<std::thread> th;
  std::vector<std::vector<double>> per(clients);
  for (int c = 0; c < clients; ++c) {
    th.emplace_back([&, c] {
      c2g::Client cl(co);
      if (!cl.connect(30.0)) return;
      for (int i = c; i < queries; i += clients) {
        auto t = Clock::now();
        cl.plan(ws.workspace_id, qs[i].first, {qs[i].second}, pp);
        per[c].push_back(ms_since(t));
        ++done;
      }
    });
  }
  for (auto& t : th) t.join();
  total = ms_since(t0);  // includes the clients' discovery (~1 s): reported separately below
  std::vector<double> all;
  double busy = 0;
  for (auto& v : per) {
    all.insert(all.end(), v.begin(), v.end());
    double s = 0;
    for (double x : v) s += x;
    busy = std::max(busy, s);
  }
  row(("service, warm, " + std::to_string(clients) + " clients (excl. discovery)").c_str(), stats(all),
      1000.0 * done / busy);

  std::vector<double> svc_cold;
  for (int i = 0; i < cold; ++i) {
    c2g::WorkspaceUpload u2 = up;
    u2.data = pgm(256, 2000 + i, 6, 16);
    auto t = Clock::now();
    auto l = client.load_workspace(u2);
    client.plan(l.workspace_id, qs[i].first, {qs[i].second}, pp);
    svc_cold.push_back(ms_since(t));
  }
  row("service, cold (upload + load + C-map + plan)", stats(svc_cold), 1000.0 / stats(svc_cold).mean);

  std::printf("\nin-process statuses:");
  for (const auto& [k, v] : statuses) std::printf(" %s=%d", k.c_str(), v);
  std::printf("\n");
  kill(pid, SIGTERM);
  int st = 0;
  waitpid(pid, &st, 0);
  return 0;
}
