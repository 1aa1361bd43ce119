// c2g bench-service: the DDS service against the in-process planner on the same queries. Starts `c2g serve` as a
// child process on a loopback domain, then measures warm round trips with 1, 4 and 16 concurrent clients, cold
// workspace loads by image size, and requests of 1, 10 and 100 goals; then, with the server stopped, a bare echo
// service on the same topics, QoS, partitions and transport (echo_floor.hpp) with the same client counts and request
// and reply sizes: the DDS floor of the same run. results.csv, summary.md and PNGs in --out.
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <thread>

#include "bench_report.hpp"
#include "bench_stats.hpp"
#include "c2g/client/client.hpp"
#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/common/progress.hpp"
#include "c2g/common/status.hpp"
#include "c2g/common/timer.hpp"
#include "c2g/learning/dataset.hpp"
#include "c2g/learning/learned_context.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/robot/robot_files.hpp"
#include "c2g/server/engine_protocol.hpp"
#include "c2g/server/server_process.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "commands.hpp"
#include "echo_floor.hpp"
#include "render.hpp"
#include "scene_options.hpp"

namespace c2g::tool {

namespace {

namespace fs = std::filesystem;

struct Args {
  std::string robot, model, planner, out, clients = "1,4,16", sizes = "128,256,512,1024", goals = "1,10,100";
  std::string security;  // keystore of scripts/make_security.sh with identities "server" and "client"; "" = none
  int queries = 200, loads = 5, repeats = 5, workers = 0, domain = -1;
  std::uint64_t seed = 5000001;
  bool quick = false;
};

// Queries per second of a concurrent run: while every client still had queries to send (the steady state: up to the
// first client's last reply), and up to the last client's last reply (which a short run's slowest client decides).
// With the CPU time per request of the server process and of this process (the clients), over the whole run.
struct Throughput {
  double steady = 0, to_last = 0;
  double server_cpu_us = 0, client_cpu_us = 0;
};

// CPU time used so far by every thread of process `pid` (0: this process), exited threads included; nan where the
// kernel does not tell.
double cpu_seconds(pid_t pid) {
  clockid_t clock = CLOCK_PROCESS_CPUTIME_ID;
  timespec t{};
  if ((pid != 0 && clock_getcpuclockid(pid, &clock) != 0) || clock_gettime(clock, &t) != 0)
    return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Row {
  std::string section, setting, path;  // path: in-process | service
  int rep;
  std::string status;
  double time_ms, server_ms;  // server_ms: the server's own handling (service rows)
  int waypoints = 0;          // warm service rows: the reply's trajectory length
};

std::vector<int> parse_ints(const std::string& text, const char* option) {
  std::vector<int> out;
  std::stringstream ss(text);
  for (std::string t; std::getline(ss, t, ',');) {
    try {
      out.push_back(std::stoi(t));
    } catch (const std::exception&) {
      throw InputError(std::string(option) + ": '" + t + "' is not an integer");
    }
    if (out.back() <= 0) throw InputError(std::string(option) + ": values must be positive");
  }
  if (out.empty()) throw InputError(std::string(option) + ": give at least one value");
  return out;
}

std::vector<double> to_vec(const Config& q) { return {q.data(), q.data() + q.size()}; }

// A random overhead workspace of `side` pixels over the dataset's 1 m x 1 m, as an uncompressed PGM so that the
// upload's size grows with the side.
struct Image {
  std::vector<uint8_t> bytes;
  WorkspaceSpec spec;
};
Image random_image(const RobotModel& robot, int side, std::mt19937_64& rng) {
  Image im;
  const auto px = random_workspace_image(robot, side, 0.5, rng);
  const std::string header = "P5\n" + std::to_string(side) + " " + std::to_string(side) + "\n255\n";
  im.bytes.assign(header.begin(), header.end());
  im.bytes.insert(im.bytes.end(), px.begin(), px.end());
  im.spec.kind = "image";
  im.spec.name = "bench.pgm";
  im.spec.params.mpp = 1.0 / side;
  if (robot.dof() == 3) im.spec.params.extrude = 0.15;  // arm3: boxes 15 cm high
  return im;
}

WorkspaceUpload upload_of(const Image& im, const std::string& robot_name) {
  WorkspaceUpload up;
  static_cast<WorkspaceParams&>(up) = server::to_params(im.spec);
  up.robot = robot_name;
  up.name = im.spec.name;
  up.data = im.bytes;
  return up;
}

struct Query {
  Config start;
  std::vector<Config> goals;
};
std::vector<Query> make_queries(const PlanningScene& scene, int count, int goals, std::mt19937_64& rng) {
  std::vector<Query> out;
  for (int k = 0; k < count; ++k) {
    Query q;
    q.start = random_free_config(scene, rng);
    const long comp = scene.components()[static_cast<std::size_t>(scene.snap_to_free_cell(q.start))];
    for (int g = 0; g < goals; ++g) q.goals.push_back(random_free_config(scene, rng, comp));
    out.push_back(std::move(q));
  }
  return out;
}

std::string status_of(const PlanReply& r) {
  if (r.status != Status::kOk) return to_string(r.status);
  for (const auto& g : r.results)
    if (g.status != Status::kOk || !g.verified) return to_string(g.status);
  return "ok";
}

class Bench {
 public:
  explicit Bench(const Args& a) : a_(a), rng_(a.seed) {
    robot_ = load_robot(a.robot);
    robot_name_ = fs::path(a.robot).stem().string();
    if (!a.model.empty()) {
      model_ = LearnedModel::load(a.model, *robot_);
      // The server takes the robot file's `model:` key, else <models-dir>/<robot>/ (model_for): it must plan with
      // the model measured here.
      const std::string keyed = model_key_dir(a.robot);
      std::error_code ec;
      if (!keyed.empty() && !fs::equivalent(keyed, a.model, ec))
        throw InputError("--model " + a.model + ": the robot file's model: key names " + keyed +
                         ", which the server would use; give --model " + keyed + " or a robot file without the key");
      if (keyed.empty() && fs::path(a.model).filename().string() != robot_name_)
        throw InputError("--model " + a.model + ": the server looks models up as <models-dir>/" + robot_name_ +
                         "/, so the directory must be named " + robot_name_);
    }
    planner_ = a.planner.empty() ? (model_ ? "c2g" : "astar") : a.planner;
    if (planner_needs_model(planner_) && !model_) throw InputError("--planner " + planner_ + " needs --model DIR");
    main_ = random_image(*robot_, 128, rng_);
  }

  int run() {
    fs::create_directories(a_.out);
    const int domain = a_.domain >= 0 ? a_.domain : server::pick_free_domain();
    std::vector<std::string> args{fs::read_symlink("/proc/self/exe").string(),
                                  "serve",
                                  "--domain",
                                  std::to_string(domain),
                                  "--robots-dir",
                                  fs::absolute(a_.robot).parent_path().string(),
                                  "--log-level",
                                  "warn"};
    if (model_) args.insert(args.end(), {"--models-dir", fs::absolute(a_.model).parent_path().string()});
    if (a_.workers > 0) args.insert(args.end(), {"--workers", std::to_string(a_.workers)});
    std::string server_identity;  // the server's (and the echo server's) DDS Security identity folder
    if (!a_.security.empty()) {
      for (const char* name : {"server", "client"}) {
        if (!fs::is_directory(fs::path(a_.security) / name))
          throw InputError("--security " + a_.security + ": no identity folder '" + name +
                           "' (make it with scripts/make_security.sh " + a_.security + " server:server client:client)");
      }
      server_identity = (fs::absolute(a_.security) / "server").string();
      args.insert(args.end(), {"--security", server_identity});
      co_.dds.security_dir = (fs::absolute(a_.security) / "client").string();
    }
    std::cerr << "bench-service: server on loopback DDS domain " << domain << ", planner " << planner_ << "\n";
    co_.dds.domain = domain;
    co_.request_timeout_s = 300;
    {
      server::ServerProcess server(args, a_.out + "/server.log");  // SIGTERM at the end of this scope
      std::string error;
      if (!server.start(&error)) throw InputError(error);
      server_pid_ = server.pid();
      Client client(co_);
      if (!client.connect(60.0)) throw InputError("no server answered: " + client.last_error());
      const LoadReply ws = client.load_workspace(upload_of(main_, robot_name_));
      if (ws.status != Status::kOk) throw InputError("workspace upload failed: " + ws.message);
      ws_id_ = ws.workspace_id;
      scene_ = local_scene(main_);

      for (int c : parse_ints(a_.clients, "--clients")) warm(client, c);
      for (int side : parse_ints(a_.sizes, "--sizes")) cold(client, side);
      for (int g : parse_ints(a_.goals, "--goals")) multi_goal(client, g);
      if (!server.alive()) std::cerr << "bench-service: the server exited early; see " << a_.out << "/server.log\n";
    }
    // The DDS floor: the echo server alone on the domain, with the warm runs' reply size.
    std::vector<std::string> echo_args{fs::read_symlink("/proc/self/exe").string(),
                                       "echo-serve",
                                       "--domain",
                                       std::to_string(domain),
                                       "--waypoints",
                                       std::to_string(reply_waypoints())};
    if (!server_identity.empty()) echo_args.insert(echo_args.end(), {"--security", server_identity});
    {
      server::ServerProcess echo(echo_args, a_.out + "/echo.log");
      std::string error;
      if (!echo.start(&error)) throw InputError(error);
      echo_pid_ = echo.pid();
      for (int c : parse_ints(a_.clients, "--clients")) echo_floor(c);
    }
    write_csv();
    std::cout << summary(domain);
    return 0;
  }

 private:
  // The in-process scene of an image, with the learned context when there is a model.
  LocalScene local_scene(const Image& im) const {
    LocalScene out;
    out.scene = std::make_shared<const PlanningScene>(load_workspace(im.bytes, robot_, im.spec), tables_);
    if (model_) out.learned = std::make_shared<const LearnedContext>(out.scene, model_);
    return out;
  }
  PlanRequest request(const Config& start, const Config& goal) const {
    PlanRequest r;
    r.start = start;
    r.goal = goal;
    r.planner = planner_;
    return r;
  }
  PlanParams params() const {
    PlanParams p;
    p.planner = planner_;
    return p;
  }
  // Plans every goal of `q` in this process, one after another: the in-process row of a measurement.
  Row in_process(const std::string& section, const std::string& setting, int rep, const LocalScene& scene,
                 const Query& q, double extra_ms = 0) const {
    Timer t;
    std::string status = "ok";
    for (const auto& g : q.goals) {
      const PlanResult r = scene.plan(request(q.start, g));
      if (r.status != Status::kOk || !r.verified) status = to_string(r.status);
    }
    return {section, setting, "in-process", rep, status, extra_ms + t.ms(), 0};
  }

  // Warm queries: the same queries in this process (one thread) and through the service with `clients`
  // concurrent clients, each with its own DDS participant, connected before the clock starts.
  void warm(Client& first, int clients) {
    const auto qs = make_queries(*scene_.scene, a_.queries, 1, rng_);
    const std::string setting = std::to_string(clients) + (clients == 1 ? " client" : " clients");
    Progress bar("warm, " + setting, qs.size() * 2);
    Timer wall;
    for (std::size_t i = 0; i < qs.size(); ++i) {
      rows_.push_back(in_process("warm", setting, static_cast<int>(i), scene_, qs[i]));
      bar.update(i + 1);
    }
    const double local = 1000.0 * static_cast<double>(qs.size()) / wall.ms();
    throughput_[{"in-process", setting}] = {local, local};
    std::vector<std::unique_ptr<Client>> own;
    std::vector<Client*> cl{&first};
    for (int c = 1; c < clients; ++c) {
      own.push_back(std::make_unique<Client>(co_));
      if (!own.back()->connect(60.0)) throw InputError("client " + std::to_string(c) + ": " + own.back()->last_error());
      cl.push_back(own.back().get());
    }
    for (auto* c : cl) c->plan(ws_id_, to_vec(qs[0].start), {to_vec(qs[0].goals[0])}, params());  // warm-up
    const Throughput qps =
        concurrently(server_pid_, cl.size(), qs.size(), bar, qs.size(), [&](std::size_t c, std::size_t i) {
          Timer t;
          const PlanReply r = cl[c]->plan(ws_id_, to_vec(qs[i].start), {to_vec(qs[i].goals[0])}, params());
          Row row{"warm", setting, "service", static_cast<int>(i), status_of(r), t.ms(), r.server_ms};
          if (!r.results.empty()) row.waypoints = static_cast<int>(r.results[0].trajectory.size());
          return row;
        });
    throughput_[{"service", setting}] = qps;
  }

  // The warm service replies' median trajectory length: the echo replies' size.
  int reply_waypoints() const {
    std::vector<double> w;
    for (const auto& r : rows_)
      if (r.section == "warm" && r.path == "service" && r.waypoints > 0) w.push_back(r.waypoints);
    return w.empty() ? 2 : static_cast<int>(std::lround(median(w)));
  }

  // The echo service with `clients` concurrent clients (each its own participant), the warm runs' request shape
  // (one start, one goal, the planner's name) and query count: rows "echo" with path "echo".
  void echo_floor(int clients) {
    const auto qs = make_queries(*scene_.scene, a_.queries, 1, rng_);
    const std::string setting = std::to_string(clients) + (clients == 1 ? " client" : " clients");
    Progress bar("echo floor, " + setting, qs.size());
    std::vector<std::unique_ptr<EchoClient>> cl;
    for (int c = 0; c < clients; ++c) {
      cl.push_back(std::make_unique<EchoClient>(co_.dds));
      if (!cl.back()->connect(60.0)) throw InputError("echo client: " + cl.back()->error());
    }
    auto request = [&](const Query& q) {
      msg::Request r;
      r.kind(msg::RequestKind::KIND_PLAN);
      r.workspace_id(ws_id_);
      r.start().v(to_vec(q.start));
      msg::Vector g;
      g.v(to_vec(q.goals[0]));
      r.goals().push_back(g);
      r.planner(planner_);
      r.smooth(true);
      r.seed(1);
      return r;
    };
    for (auto& c : cl)
      if (!c->call(request(qs[0]), 60.0)) throw InputError("echo warm-up: " + c->error());
    throughput_[{"echo", setting}] =
        concurrently(echo_pid_, cl.size(), qs.size(), bar, 0, [&](std::size_t c, std::size_t i) {
          Timer t;
          const bool ok = cl[c]->call(request(qs[i]), 30.0);
          return Row{"echo", setting, "echo", static_cast<int>(i), ok ? "ok" : "timeout", t.ms(), 0};
        });
  }

  // Runs queries 0 .. n-1 on `clients` threads (client c takes queries c, c + clients, ...), all starting together;
  // call(c, i) returns query i's row. Keeps the rows, shows progress from `shown` on, and returns the throughput and
  // the CPU time per request of `server` (the serving process) and of this one.
  template <class Call>
  Throughput concurrently(pid_t server, std::size_t clients, std::size_t n, Progress& bar, std::size_t shown,
                          Call call) {
    std::vector<std::vector<Row>> per(clients);
    std::vector<std::vector<double>> replied_ms(clients);  // when each reply came, from the start
    std::atomic<std::size_t> done{0};
    std::promise<void> go;
    std::shared_future<void> started = go.get_future().share();
    const double server_cpu0 = cpu_seconds(server), client_cpu0 = cpu_seconds(0);
    Timer wall;
    std::vector<std::thread> threads;
    for (std::size_t c = 0; c < clients; ++c)
      threads.emplace_back([&, c] {
        started.wait();
        for (std::size_t i = c; i < n; i += clients) {
          per[c].push_back(call(c, i));
          replied_ms[c].push_back(wall.ms());
          ++done;
        }
      });
    wall.reset();
    go.set_value();
    while (done < n) {
      bar.update(shown + done);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    for (auto& t : threads) t.join();
    const double per_request_us = 1e6 / static_cast<double>(n);
    const double server_us = (cpu_seconds(server) - server_cpu0) * per_request_us;
    const double client_us = (cpu_seconds(0) - client_cpu0) * per_request_us;
    bar.finish();
    for (auto& v : per) rows_.insert(rows_.end(), v.begin(), v.end());
    double first_done = std::numeric_limits<double>::infinity(), last_done = 0;
    for (const auto& r : replied_ms) {
      if (r.empty()) continue;  // more clients than queries: this one sent none
      first_done = std::min(first_done, r.back());
      last_done = std::max(last_done, r.back());
    }
    std::size_t steady = 0;
    for (const auto& r : replied_ms) steady += std::upper_bound(r.begin(), r.end(), first_done) - r.begin();
    return {1000.0 * static_cast<double>(steady) / first_done, 1000.0 * static_cast<double>(n) / last_done, server_us,
            client_us};
  }

  // Cold: a new workspace of `side` pixels, loaded and planned once. One untimed load of the size first, so that the
  // one-time C-map table of that grid geometry is not counted (it is shared by all workspaces of the size).
  void cold(Client& client, int side) {
    const int reps = a_.loads;
    Progress bar("cold, " + std::to_string(side) + " px", static_cast<std::size_t>(reps + 1));
    for (int rep = -1; rep < reps; ++rep) {
      const Image im = random_image(*robot_, side, rng_);
      if (rep == 0) cold_bytes_[side] = im.bytes.size();
      const std::string name = std::to_string(side) + " px";
      // The query comes from an untimed scene of the same workspace.
      auto ref = std::make_shared<const PlanningScene>(load_workspace(im.bytes, robot_, im.spec), tables_);
      const Query q = make_queries(*ref, 1, 1, rng_)[0];
      Timer t;
      const LocalScene scene = local_scene(im);
      const double load_ms = t.ms();
      const Row local = in_process("cold", name, rep, scene, q, load_ms);
      t.reset();
      const LoadReply l = client.load_workspace(upload_of(im, robot_name_));
      const double upload_ms = t.ms();
      PlanReply r;
      if (l.status == Status::kOk) r = client.plan(l.workspace_id, to_vec(q.start), {to_vec(q.goals[0])}, params());
      const std::string st = l.status == Status::kOk ? status_of(r) : to_string(l.status);
      if (rep >= 0) {  // rep -1 is the untimed warm-up of this size
        rows_.push_back(local);
        rows_.push_back({"cold", name, "service", rep, st, upload_ms + r.round_trip_ms, l.server_ms + r.server_ms});
        rows_.push_back({"cold-load", name, "service", rep, to_string(l.status), upload_ms, l.server_ms});
        rows_.push_back({"cold-load", name, "in-process", rep, "ok", load_ms, 0});
      }
      if (l.status == Status::kOk) client.drop_workspace(l.workspace_id);
      bar.update(static_cast<std::size_t>(rep + 2));
    }
    bar.finish();
  }

  // One request with `goals` goals from one start on the warm workspace, against planning them one by one here.
  void multi_goal(Client& client, int goals) {
    const auto qs = make_queries(*scene_.scene, a_.repeats, goals, rng_);
    const std::string setting = std::to_string(goals) + (goals == 1 ? " goal" : " goals");
    Progress bar("multi-goal, " + setting, qs.size());
    for (std::size_t i = 0; i < qs.size(); ++i) {
      rows_.push_back(in_process("goals", setting, static_cast<int>(i), scene_, qs[i]));
      std::vector<std::vector<double>> gs;
      for (const auto& g : qs[i].goals) gs.push_back(to_vec(g));
      Timer t;
      const PlanReply r = client.plan(ws_id_, to_vec(qs[i].start), gs, params());
      rows_.push_back({"goals", setting, "service", static_cast<int>(i), status_of(r), t.ms(), r.server_ms});
      bar.update(i + 1);
    }
    bar.finish();
  }

  void write_csv() const {
    std::ofstream out(a_.out + "/results.csv");
    out << "section,setting,path,rep,status,time_ms,server_ms\n";
    out.precision(10);
    for (const auto& r : rows_)
      out << r.section << ',' << r.setting << ',' << r.path << ',' << r.rep << ',' << r.status << ',' << r.time_ms
          << ',' << r.server_ms << '\n';
  }

  std::vector<double> times(const std::string& section, const std::string& setting, const std::string& path,
                            bool ok_only = true, int* ok = nullptr, int* n = nullptr) const {
    std::vector<double> v;
    for (const auto& r : rows_) {
      if (r.section != section || r.setting != setting || r.path != path) continue;
      if (n) ++*n;
      if (r.status == "ok" && ok) ++*ok;
      if (!ok_only || r.status == "ok") v.push_back(r.time_ms);
    }
    return v;
  }
  std::vector<std::string> settings(const std::string& section) const {
    std::vector<std::string> out;
    for (const auto& r : rows_)
      if (r.section == section && std::find(out.begin(), out.end(), r.setting) == out.end()) out.push_back(r.setting);
    return out;
  }

  std::string summary(int domain) const {
    std::ostringstream md;
    md << "# c2g service benchmark: " << robot_->kind() << ", planner " << planner_
       << "\n\n- command: `c2g bench-service --robot " << a_.robot << (a_.model.empty() ? "" : " --model " + a_.model)
       << " --queries " << a_.queries << " --clients " << a_.clients << " --sizes " << a_.sizes << " --goals "
       << a_.goals << " --seed " << a_.seed << "`\n- machine: " << machine_description()
       << "\n- model: " << (model_ ? model_->description() : "none")
       << "\n- server: `c2g serve` child process, loopback DDS domain " << domain
       << (dds::uses_shared_memory(dds::ParticipantOptions{}) ? " (UDP on 127.0.0.1 and shared memory)"
                                                              : " (UDP on 127.0.0.1)")
       << (a_.security.empty()
               ? ", no DDS Security"
               : ", DDS Security on (authentication, access control, encrypted payloads; keystore " + a_.security + ")")
       << "\n- glibc malloc tunables of the three processes (in-process path, server, echo server): "
       << (std::getenv("GLIBC_TUNABLES") ? std::getenv("GLIBC_TUNABLES") : "none")
       << "\n- warm workspace: a random 128 px overhead image (1 m x 1 m), "
          "queries random free start/goal pairs in one component\n\n"
          "Times are wall-clock milliseconds per request as the caller sees them; the in-process path calls "
          "PlanningScene::plan on one thread.\n\n## Warm queries\n\n"
          "| clients | path | ok | median ms | p90 ms | p99 ms | throughput q/s |\n|---|---|---|---|---|---|---|\n";
    std::vector<Series> hist;
    for (const auto& s : settings("warm"))
      for (const std::string path : {"in-process", "service"}) {
        int ok = 0, n = 0;
        const auto v = times("warm", s, path, true, &ok, &n);
        md << "| " << s << " | " << path << " | " << ok << "/" << n << " | " << num(median(v)) << " | "
           << num(percentile(v, 0.9)) << " | " << num(percentile(v, 0.99)) << " | "
           << num(throughput_.at({path, s}).steady, 4) << " |\n";
        if (path == "service" || s == settings("warm").front())
          hist.push_back({path == "service" ? "service, " + s : "in-process", {}, v});
      }
    md << "\nThe in-process rows are the same queries planned in this process on one thread, run just before the "
          "service rows.\n\n## Cold workspaces by size\n\nA new workspace: upload (service) or decode (in-process), "
          "C-map, network encoding and the first plan (the in-process decode leaves the C-map to the first plan; the "
          "server builds it at load). Median of "
       << a_.loads
       << " loads per size, each a new random image; one untimed load per size first builds the C-map table of "
          "that grid geometry.\n\n| image | bytes | in-process decode ms | service upload + load ms (server side) | "
          "in-process load + plan ms | service load + plan ms |\n|---|---|---|---|---|---|\n";
    Series cold_in{"in-process", {}, {}}, cold_svc{"service", {}, {}};
    for (const auto& s : settings("cold")) {
      std::vector<double> server_side;
      for (const auto& r : rows_)
        if (r.section == "cold-load" && r.setting == s && r.path == "service") server_side.push_back(r.server_ms);
      const int side = std::stoi(s);
      const double a = median(times("cold", s, "in-process")), b = median(times("cold", s, "service"));
      md << "| " << s << " | " << cold_bytes_.at(side) << " | " << num(median(times("cold-load", s, "in-process")))
         << " | " << num(median(times("cold-load", s, "service", false))) << " (" << num(median(server_side)) << ") | "
         << num(a) << " | " << num(b) << " |\n";
      cold_in.x.push_back(static_cast<double>(cold_bytes_.at(side)) / 1e6);
      cold_in.y.push_back(a);
      cold_svc.x.push_back(static_cast<double>(cold_bytes_.at(side)) / 1e6);
      cold_svc.y.push_back(b);
    }
    md << "\n## Several goals in one request\n\nOne request with G goals from one start (service) against G plans one "
          "after another in this process. Median of "
       << a_.repeats
       << " requests.\n\n| goals | in-process ms | service ms | service ms per goal | service / in-process "
          "|\n|---|---|---|---|---|\n";
    Series goals_in{"in-process", {}, {}}, goals_svc{"service", {}, {}};
    for (const auto& s : settings("goals")) {
      const double g = std::stod(s);
      const double a = median(times("goals", s, "in-process", false)), b = median(times("goals", s, "service", false));
      int ok = 0, n = 0;
      times("goals", s, "service", false, &ok, &n);
      md << "| " << s << " | " << num(a) << " | " << num(b) << " | " << num(b / g) << " | " << num(b / a) << "x |"
         << (ok < n ? " " + std::to_string(n - ok) + " requests not all ok" : "") << "\n";
      goals_in.x.push_back(g);
      goals_in.y.push_back(a);
      goals_svc.x.push_back(g);
      goals_svc.y.push_back(b);
    }
    md << "\n## The DDS floor: a bare echo service\n\nThe same client counts and query count against `c2g echo-serve` "
          "(echo_floor.hpp): the service's topics, types, QoS, partitions and transport, a reply of "
       << reply_waypoints()
       << " waypoints (the warm replies' median) at once, no c2g logic; run after the server stopped, in the same "
          "run. Targets (issue 22): one client's service round trip <= echo + in-process plan + 0.05 ms; 16 clients' "
          "service throughput >= 70% of the echo's. Throughput is counted while every client still has queries to send "
          "(up to the first client's last reply); in brackets, up to the last client's last reply, which in a short "
          "run the slowest client decides. CPU per request: microseconds of CPU time of the server process and of the "
          "clients (this process) over the run, divided by the requests; both share this machine's cores.\n\n"
          "| clients | echo median ms | service median ms | in-process median ms | service - echo - in-process ms | "
          "echo q/s | service q/s | service / echo throughput | CPU us per request, echo: server + clients | service: "
          "server + clients |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& s : settings("echo")) {
      int ok = 0, n = 0;
      const double e = median(times("echo", s, "echo", true, &ok, &n)), v = median(times("warm", s, "service"));
      const double in = median(times("warm", s, "in-process"));
      md << "| " << s << " | " << num(e) << (ok < n ? " (" + std::to_string(n - ok) + " timed out)" : "") << " | "
         << num(v) << " | " << num(in) << " | " << num(v - e - in) << " | ";
      const Throughput te = throughput_.at({"echo", s}), ts = throughput_.at({"service", s});
      md << num(te.steady, 4) << " (" << num(te.to_last, 4) << ") | " << num(ts.steady, 4) << " (" << num(ts.to_last, 4)
         << ") | " << num(100.0 * ts.steady / te.steady, 3) << "% (" << num(100.0 * ts.to_last / te.to_last, 3)
         << "%) | " << num(te.server_cpu_us, 3) << " + " << num(te.client_cpu_us, 3) << " | "
         << num(ts.server_cpu_us, 3) << " + " << num(ts.client_cpu_us, 3) << " |\n";
    }
    md << "\n![warm](warm_latency_histogram.png) ![cold](cold_by_size.png) ![goals](goals_per_request.png)\n";
    std::ofstream(a_.out + "/summary.md") << md.str();  // before drawing, as bench_report does
    render().histogram(a_.out + "/warm_latency_histogram.png",
                       robot_->kind() + " " + planner_ + ": warm round trip (ms), share of queries", hist, 30, true);
    render().line_plot(a_.out + "/cold_by_size.png", "cold load + first plan (ms) against upload size (MB)",
                       {cold_in, cold_svc}, true);
    render().line_plot(a_.out + "/goals_per_request.png", "request time (ms) against goals per request",
                       {goals_in, goals_svc}, true);
    return md.str();
  }

  Args a_;
  std::mt19937_64 rng_;
  std::shared_ptr<const RobotModel> robot_;
  std::string robot_name_, planner_, ws_id_;
  pid_t server_pid_ = 0, echo_pid_ = 0;  // the child processes, while they run
  std::shared_ptr<const LearnedModel> model_;
  Image main_;
  ClientOptions co_;
  std::shared_ptr<CMapTables> tables_ = std::make_shared<CMapTables>();  // shared by the in-process scenes
  LocalScene scene_;
  std::vector<Row> rows_;
  std::map<std::pair<std::string, std::string>, Throughput> throughput_;
  std::map<int, std::size_t> cold_bytes_;
};

}  // namespace

void register_bench_service(CLI::App& app, Registry& reg) {
  // The echo server of the DDS floor (echo_floor.hpp), started by bench-service as its child; not for users.
  auto* echo = app.add_subcommand("echo-serve", "bench-service's bare echo server (the DDS floor)");
  echo->group("");
  auto eo = std::make_shared<dds::ParticipantOptions>();
  auto waypoints = std::make_shared<int>(10);
  echo->add_option("--domain", eo->domain, "DDS domain")->required();
  echo->add_option("--waypoints", *waypoints, "waypoints of each reply's trajectory")->capture_default_str();
  echo->add_option("--security", eo->security_dir, "DDS Security identity folder");
  reg.push_back({echo, [eo, waypoints] { return run_echo_server(*eo, *waypoints); }});

  auto* cmd = app.add_subcommand("bench-service", "benchmark the DDS service against the in-process planner");
  auto a = std::make_shared<Args>();
  cmd->add_option("--robot", a->robot, "robot description (its directory is the server's --robots-dir)")->required();
  cmd->add_option("--model", a->model, "trained model directory, named after the robot (needed for c2g)");
  cmd->add_option("--planner", a->planner, "planner (default: c2g with --model, else astar)");
  cmd->add_option("--out", a->out, "output directory (results.csv, summary.md, *.png, server.log)")->required();
  cmd->add_option("--queries", a->queries, "warm queries per client count")
      ->check(CLI::Range(1, 100000000))
      ->capture_default_str();
  cmd->add_option("--clients", a->clients, "concurrent client counts")->capture_default_str();
  cmd->add_option("--sizes", a->sizes, "image sides (pixels) of the cold loads")->capture_default_str();
  cmd->add_option("--loads", a->loads, "cold loads per size")->capture_default_str();
  cmd->add_option("--goals", a->goals, "goals per request of the multi-goal runs")->capture_default_str();
  cmd->add_option("--repeats", a->repeats, "requests per multi-goal setting")->capture_default_str();
  cmd->add_option("--workers", a->workers, "server planning threads (0: the server's default)")->capture_default_str();
  cmd->add_option("--domain", a->domain, "DDS domain (default: C2G_DOMAIN_ID, else random 1-200)");
  cmd->add_option("--seed", a->seed, "seed of workspaces and queries")->capture_default_str();
  cmd->add_option("--security", a->security,
                  "DDS Security on: a scripts/make_security.sh keystore with identities 'server' and 'client'");
  cmd->add_flag("--quick", a->quick, "small run for tests: 20 queries, 1 and 4 clients, 64/128 px, 1 and 10 goals");
  reg.push_back({cmd, [a] {
                   if (a->quick) {
                     a->queries = 20;
                     a->clients = "1,4";
                     a->sizes = "64,128";
                     a->loads = 2;
                     a->goals = "1,10";
                     a->repeats = 2;
                   }
                   if (a->queries < 1 || a->loads < 1 || a->repeats < 1)
                     throw InputError("--queries, --loads and --repeats must be at least 1");
                   return Bench(*a).run();
                 }});
}

}  // namespace c2g::tool
