// The planning service without DDS (server/include/c2g/server/planning_service.hpp): loads, ids, plans, C-maps, drops,
// single-flight loads and shutdown, called in this process; plus the protocol's canonical form of an upload.
#include "c2g/server/planning_service.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "c2g/planning/planner.hpp"
#include "c2g/protocol/content_hash.hpp"
#include "c2g/protocol/wire.hpp"
#include "c2g/server/engine_protocol.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "service_test_util.hpp"

namespace c2g::test {
namespace {

using server::GoalsQuery;
using server::PlanningService;
using server::ServiceOptions;
constexpr double kPi = 3.14;  // below the joint limit 3.14159265

ServiceOptions options() {
  ServiceOptions o;
  o.robots_dir = C2G_SOURCE_DIR "/models/robots";
  o.models_dir = "/nonexistent";  // astar only: no learned model to load
  return o;
}

// 256 x 256 white picture with a black box where planar2 at q = (0, 0) lies (as in service_test.cpp).
WorkspaceUpload box_upload() {
  WorkspaceUpload up;
  up.robot = "planar2";
  up.name = "box.pgm";
  up.data = pgm_image(256, 0, 0, 1);
  const std::size_t header = up.data.size() - 256 * 256;
  for (int r = 118; r < 138; ++r) {
    for (int c = 225; c < 250; ++c) up.data[header + r * 256 + c] = 0;
  }
  return up;
}

std::string file_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

GoalsQuery query(const std::string& id, Config start, std::vector<Config> goals) {
  GoalsQuery q;
  q.workspace_id = id;
  q.start = std::move(start);
  q.goals = std::move(goals);
  return q;
}

Config q2(double a, double b) { return Config((Eigen::VectorXd(2) << a, b).finished()); }

TEST(PlanningService, LoadPlanCMapDrop) {
  PlanningService svc(options(), "unit");
  auto ws = svc.load(box_upload());
  ASSERT_EQ(ws.status, Status::kOk) << ws.message;
  EXPECT_EQ(ws.workspace_id.rfind("ws-", 0), 0u);
  EXPECT_EQ(ws.workspace_id.size(), 3u + 32u);
  EXPECT_FALSE(ws.cache_hit);
  EXPECT_TRUE(svc.load(box_upload()).cache_hit);

  auto p = svc.plan(query(ws.workspace_id, q2(kPi / 2, 0), {q2(kPi, 0.3)}));
  ASSERT_EQ(p.status, Status::kOk) << p.message;
  ASSERT_EQ(p.results.size(), 1u);
  EXPECT_TRUE(p.results[0].verified);
  EXPECT_EQ(p.results[0].planner, "astar");  // the default planner
  EXPECT_EQ(p.results[0].trajectory.back(), q2(kPi, 0.3));

  auto c = svc.cmap(ws.workspace_id);
  ASSERT_EQ(c.status, Status::kOk) << c.message;
  ASSERT_EQ(c.cmap.n, (std::vector<int>{64, 64}));
  EXPECT_EQ(c.cmap.cells[32 * 64 + 32], 1);  // q = (0, 0) lies in the box
  EXPECT_EQ(c.cmap.cells[48 * 64 + 32], 0);  // arm straight up is free

  EXPECT_EQ(svc.drop(ws.workspace_id), Status::kOk);
  EXPECT_EQ(svc.drop(ws.workspace_id), Status::kUnknownWorkspace);
  p = svc.plan(query(ws.workspace_id, q2(kPi / 2, 0), {q2(kPi, 0.3)}));
  EXPECT_EQ(p.status, Status::kUnknownWorkspace);
  EXPECT_NE(p.message.find("not loaded on server unit"), std::string::npos) << p.message;
  EXPECT_EQ(svc.cmap(ws.workspace_id).status, Status::kUnknownWorkspace);
}

// The server picks a robot's model by the CLI's rule (default_model_dir): its file's `model:` key first, then its
// own folder, then its joint count's. Here the key names models/arm3 for a 2-joint arm, which that model cannot serve:
// the learned planner is refused; the same robot without the key gets models/joints-2 and plans.
TEST(PlanningService, ARobotFilesModelKeyChoosesItsModel) {
  const std::string dir = "/tmp/c2g-model-key-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string planar = file_text(C2G_SOURCE_DIR "/models/robots/planar2.yaml");
  std::ofstream(dir + "/unkeyed.yaml") << planar;
  std::ofstream(dir + "/keyed.yaml") << planar << "model: " << C2G_SOURCE_DIR "/models/arm3\n";
  ServiceOptions o;
  o.robots_dir = dir;
  o.models_dir = C2G_SOURCE_DIR "/models";
  PlanningService svc(o, "unit");
  for (const std::string robot : {"unkeyed", "keyed"}) {
    WorkspaceUpload up = box_upload();
    up.robot = robot;
    const auto ws = svc.load(up);
    ASSERT_EQ(ws.status, Status::kOk) << ws.message;
    GoalsQuery q = query(ws.workspace_id, q2(kPi / 2, 0), {q2(kPi, 0.3)});
    q.planner = "c2g";
    const auto p = svc.plan(q);
    if (robot == "unkeyed") {
      EXPECT_EQ(p.status, Status::kOk) << p.message;
    } else {
      EXPECT_NE(p.status, Status::kOk) << "models/arm3 served a 2-joint arm";
      ASSERT_EQ(p.results.size(), 1u);
      EXPECT_NE(p.results[0].message.find("needs a trained model"), std::string::npos) << p.results[0].message;
    }
  }
  std::filesystem::remove_all(dir);
}

// The case: one image uploaded by the tool (robot file text, every field filled from the engine's
// defaults), by the C++ client with default fields (robot by name, zeros) and by a wire request with zeros in
// every field the image does not use (cam_pos and cam_rpy too) is one workspace.
TEST(PlanningService, OneImageOneIdFromEveryClient) {
  PlanningService svc(options(), "unit");
  const WorkspaceUpload client = box_upload();

  WorkspaceUpload tool;
  tool.robot_yaml = file_text(C2G_SOURCE_DIR "/models/robots/planar2.yaml");
  static_cast<WorkspaceParams&>(tool) = server::to_params(WorkspaceSpec{});  // what `c2g load` sends by default
  tool.name = "/some/dir/box.pgm";
  tool.data = client.data;
  ASSERT_EQ(tool.mpp, 1.0 / 256.0);
  ASSERT_EQ(tool.depth_resolution, 0.02);

  msg::Request zeros;  // every number 0, as a client of another vendor may send it
  zeros.kind(msg::RequestKind::KIND_LOAD_WORKSPACE);
  zeros.robot("planar2");
  zeros.source().kind("image");
  zeros.source().data(client.data);

  const auto a = svc.load(client);
  const auto b = svc.load(tool);
  const auto c = svc.load(wire::upload_of(std::move(zeros)));
  ASSERT_EQ(a.status, Status::kOk) << a.message;
  ASSERT_EQ(b.status, Status::kOk) << b.message;
  ASSERT_EQ(c.status, Status::kOk) << c.message;
  EXPECT_EQ(b.workspace_id, a.workspace_id);
  EXPECT_EQ(c.workspace_id, a.workspace_id);
  EXPECT_TRUE(b.cache_hit);
  EXPECT_TRUE(c.cache_hit);
  EXPECT_EQ(svc.cache_stats().entries.size(), 1u);

  // What changes the workspace changes the id; what the image kind does not use does not.
  WorkspaceUpload finer = client;
  finer.mpp = 1.0 / 512.0;
  EXPECT_NE(svc.load(finer).workspace_id, a.workspace_id);
  WorkspaceUpload depth_fields = client;
  depth_fields.fx = 500;
  depth_fields.cam_pos = {1, 2, 3};
  depth_fields.max_range = 2;
  EXPECT_EQ(svc.load(depth_fields).workspace_id, a.workspace_id);
  WorkspaceUpload based = client;
  based.base = Vec3{0.1, 0.2, 0};
  EXPECT_NE(svc.load(based).workspace_id, a.workspace_id);
  based.base = Vec3{0, 0, 0};  // a base at the origin is a base, not "the robot file's"
  EXPECT_NE(svc.load(based).workspace_id, a.workspace_id);
}

TEST(PlanningService, ConcurrentLoadsOfOneWorkspaceLoadItOnce) {
  PlanningService svc(options(), "unit");
  const WorkspaceUpload up = planar_upload(21);
  constexpr int kThreads = 6;
  std::vector<server::LoadOutcome> out(kThreads);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) threads.emplace_back([&, i] { out[i] = svc.load(up); });
  for (auto& t : threads) t.join();
  int built = 0;
  for (const auto& o : out) {
    ASSERT_EQ(o.status, Status::kOk) << o.message;
    EXPECT_EQ(o.workspace_id, out[0].workspace_id);
    built += o.cache_hit ? 0 : 1;
  }
  EXPECT_EQ(built, 1);  // the others waited for the first load or found it cached
  EXPECT_EQ(svc.cache_stats().entries.size(), 1u);
}

TEST(PlanningService, BadLoadsNameTheProblem) {
  ServiceOptions o = options();
  o.allow_paths = false;
  PlanningService svc(o, "unit");
  WorkspaceUpload up = box_upload();
  up.robot = "../etc/passwd";
  EXPECT_EQ(svc.load(up).status, Status::kBadRequest);
  up.robot = "no_such_robot";
  auto r = svc.load(up);
  EXPECT_EQ(r.status, Status::kBadRequest);
  EXPECT_NE(r.message.find("planar2"), std::string::npos) << r.message;  // lists the robots it has
  up = box_upload();
  up.data.clear();
  r = svc.load(up);
  EXPECT_EQ(r.status, Status::kBadRequest);
  EXPECT_NE(r.message.find("no workspace"), std::string::npos) << r.message;
  up.path = C2G_SOURCE_DIR "/models/robots/planar2.yaml";
  r = svc.load(up);
  EXPECT_EQ(r.status, Status::kBadRequest);
  EXPECT_NE(r.message.find("allow_paths"), std::string::npos) << r.message;
  // A NUL would cut file names and messages short (a name starting with one gave an empty message: fuzzing).
  up = box_upload();
  up.name = std::string(1, '\0') + "box.pgm";
  r = svc.load(up);
  EXPECT_EQ(r.status, Status::kBadRequest);
  EXPECT_EQ(r.message, "the workspace file name contains a NUL character (at byte 0)");
  up = box_upload();
  up.robot = std::string("planar2\0", 8);
  EXPECT_NE(svc.load(up).message.find("robot name contains a NUL"), std::string::npos);
  up = box_upload();
  up.data = std::vector<uint8_t>(1000, 0x42);
  r = svc.load(up);
  EXPECT_EQ(r.status, Status::kBadRequest);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(svc.cache_stats().entries.empty());
}

TEST(PlanningService, PlanRequestsAreCheckedAndSummarised) {
  ServiceOptions o = options();
  o.max_timeout_s = 0.5;
  PlanningService svc(o, "unit");
  const auto ws = svc.load(box_upload());
  ASSERT_EQ(ws.status, Status::kOk) << ws.message;
  EXPECT_EQ(svc.plan(query(ws.workspace_id, q2(kPi / 2, 0), {})).status, Status::kBadRequest);
  GoalsQuery q = query(ws.workspace_id, q2(kPi / 2, 0), {q2(kPi, 0)});
  q.timeout_s = -1;
  EXPECT_EQ(svc.plan(q).status, Status::kBadRequest);
  q.timeout_s = std::nan("");
  EXPECT_EQ(svc.plan(q).status, Status::kBadRequest);
  q = query(ws.workspace_id, q2(kPi / 2, 0), {q2(kPi, 0), q2(-kPi / 2, 0), q2(0, 0), q2(2.0, -1.0)});
  const auto r = svc.plan(q);
  ASSERT_EQ(r.results.size(), 4u);
  EXPECT_EQ(r.results[2].status, Status::kGoalInCollision);
  EXPECT_EQ(r.status, Status::kGoalInCollision);  // the first failing goal
  EXPECT_NE(r.message.find("1 of 4 goals failed"), std::string::npos) << r.message;
  for (int i : {0, 1, 3}) EXPECT_EQ(r.results[i].status, Status::kOk) << i << ": " << r.results[i].message;
  q = query(ws.workspace_id, q2(kPi / 2, 0), {q2(kPi, 0)});
  q.planner = "no-such-planner";
  EXPECT_EQ(svc.plan(q).status, Status::kBadRequest);
}

// max_timeout_s bounds a request from its arrival, all goals together, whatever timeout_s per goal it asks for.
TEST(PlanningService, MaxTimeoutBoundsTheWholeRequest) {
  ServiceOptions o = options();
  o.max_timeout_s = 1e-9;  // spent before the first goal can start
  PlanningService spent(o, "unit");
  auto ws = spent.load(box_upload());
  ASSERT_EQ(ws.status, Status::kOk) << ws.message;
  GoalsQuery q = query(ws.workspace_id, q2(kPi / 2, 0), {q2(kPi, 0), q2(-kPi / 2, 0), q2(2.0, -1.0)});
  q.timeout_s = 30;
  auto r = spent.plan(q);
  ASSERT_EQ(r.results.size(), 3u);
  EXPECT_EQ(r.status, Status::kTimeout);
  for (const auto& res : r.results) {
    EXPECT_EQ(res.status, Status::kTimeout);
    EXPECT_NE(res.message.find("max_timeout_s"), std::string::npos) << res.message;
    EXPECT_TRUE(res.trajectory.empty());
  }
  // The same request within a budget it does not exhaust: planned.
  o.max_timeout_s = 60;
  PlanningService enough(o, "unit");
  ws = enough.load(box_upload());
  ASSERT_EQ(ws.status, Status::kOk) << ws.message;
  q.workspace_id = ws.workspace_id;
  r = enough.plan(q);
  ASSERT_EQ(r.results.size(), 3u);
  for (const auto& res : r.results) EXPECT_EQ(res.status, Status::kOk) << res.message;
}

TEST(PlanningService, CacheBoundEvictsTheLeastRecent) {
  ServiceOptions o = options();
  o.cache_bytes = 1;  // every workspace is larger: only the last one loaded stays
  PlanningService svc(o, "unit");
  const auto a = svc.load(planar_upload(31));
  const auto b = svc.load(planar_upload(32));
  ASSERT_EQ(a.status, Status::kOk) << a.message;
  ASSERT_EQ(b.status, Status::kOk) << b.message;
  EXPECT_EQ(svc.plan(query(a.workspace_id, q2(kPi / 2, 0), {q2(kPi, 0)})).status, Status::kUnknownWorkspace);
  EXPECT_EQ(svc.plan(query(b.workspace_id, q2(kPi / 2, 0), {q2(kPi / 2 + 0.2, 0.1)})).status, Status::kOk);
  EXPECT_EQ(svc.cache_stats().evictions, 1u);
}

TEST(PlanningService, ShutdownStopsTheGoalsNotStarted) {
  PlanningService svc(options(), "unit");
  const auto ws = svc.load(box_upload());
  ASSERT_EQ(ws.status, Status::kOk) << ws.message;
  svc.shutdown();
  const auto r = svc.plan(query(ws.workspace_id, q2(kPi / 2, 0), {q2(kPi, 0), q2(-kPi / 2, 0)}));
  ASSERT_EQ(r.results.size(), 2u);
  for (const auto& g : r.results) {
    EXPECT_EQ(g.status, Status::kInternalError);
    EXPECT_NE(g.message.find("shutting down"), std::string::npos) << g.message;
  }
  EXPECT_NE(r.status, Status::kOk);
}

// Shutdown during a long multi-goal request: the goals after it are refused, the request returns early.
TEST(PlanningService, ShutdownStopsARunningRequestBetweenGoals) {
  PlanningService svc(options(), "unit");
  const auto ws = svc.load(planar_upload(41, 0));  // empty picture: every goal plans
  ASSERT_EQ(ws.status, Status::kOk) << ws.message;
  std::vector<Config> goals;
  for (int i = 0; i < 5000; ++i) goals.push_back(q2(-3.0 + 6.0 * (i % 97) / 97.0, 1.0));
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    svc.shutdown();
  });
  const auto r = svc.plan(query(ws.workspace_id, q2(0.5, -1.0), goals));
  stopper.join();
  ASSERT_EQ(r.results.size(), goals.size());
  EXPECT_EQ(r.results.back().status, Status::kInternalError) << "all 5000 goals planned before the shutdown";
  bool refused = false;
  for (const auto& g : r.results) {
    if (g.status == Status::kInternalError) refused = true;
    if (refused) {
      EXPECT_NE(g.status, Status::kOk) << "a goal planned after the shutdown";
    }
  }
}

// A source's fields as numbers, in list order (a 3-vector as 3).
std::vector<double> numbers(const SourceParams& p) {
  std::vector<double> out;
  for_each_field(p, [&out](const FieldInfo&, const auto& value, const auto&) {
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(value)>>) {
      out.push_back(static_cast<double>(value));
    } else {
      out.insert(out.end(), value.begin(), value.end());
    }
  });
  return out;
}

// Applies `change` to the i-th field of *p.
template <class F>
void change_field(SourceParams* p, std::size_t i, F&& change) {
  std::size_t k = 0;
  for_each_field(*p, [&](const FieldInfo& f, auto& value, const auto& def) {
    if (k++ == i) change(f, value, def);
  });
}

// Every row of the list (c2g/params/workspace_params.hpp) travels over the wire both ways, counts in the routing
// key and the workspace id where its kind reads it and nowhere else, and a zero on the wire is its default exactly
// where the row says so; the engine gets the same value through the server's conversion.
TEST(Protocol, EveryFieldTravelsAndCountsWhereItsKindReadsIt) {
  std::size_t n = 0;
  for_each_field(SourceParams{}, [&n](const FieldInfo&, const auto&, const auto&) { ++n; });
  ASSERT_GE(n, 11u);
  const WorkspaceUpload plain = box_upload();
  for (std::size_t i = 0; i < n; ++i) {
    WorkspaceUpload changed = plain, zeroed = plain;
    std::string name, used_by;
    bool zero_is_default = false;
    change_field(&changed, i, [&](const FieldInfo& f, auto& value, const auto& def) {
      name = f.name;
      used_by = f.used_by;
      zero_is_default = f.zero_is_default;
      if constexpr (std::is_arithmetic_v<std::decay_t<decltype(value)>>) {
        value = def + 3;
      } else {
        value[0] = def[0] + 0.25;
      }
    });
    change_field(&zeroed, i, [](const FieldInfo&, auto& value, const auto&) {
      if constexpr (std::is_arithmetic_v<std::decay_t<decltype(value)>>) {
        value = 0;
      } else {
        value = {0, 0, 0};
      }
    });
    SCOPED_TRACE(name);
    ASSERT_FALSE(used_by.empty()) << "every source field is read by one kind";

    auto over_wire = [](const WorkspaceUpload& up) {
      msg::Request req;
      wire::put_upload(up, &req);
      return wire::upload_of(std::move(req));
    };
    EXPECT_EQ(numbers(over_wire(changed)), numbers(changed));
    EXPECT_EQ(numbers(server::to_spec(over_wire(changed), "x").params), numbers(changed));
    EXPECT_EQ(numbers(over_wire(zeroed)), zero_is_default ? numbers(plain) : numbers(zeroed));

    for (const std::string kind : {"image", "depth", "octomap"}) {
      WorkspaceUpload a = plain, b = changed, z = zeroed;
      a.kind = b.kind = z.kind = kind;
      if (kind == used_by) {
        EXPECT_NE(upload_key(a), upload_key(b)) << "a change of a field the " << kind << " reads is not in the key";
      } else {
        EXPECT_EQ(upload_key(a), upload_key(b)) << "a field the " << kind << " does not read changed its key";
      }
      if (zero_is_default) {
        EXPECT_EQ(upload_key(a), upload_key(z)) << kind;
      }
    }
  }
}

// Every row of the robot source's list (c2g/params/robot_params.hpp) travels over the wire both ways, set or unset,
// reaches the engine's spec through the server's conversion, and counts in the routing key for every kind; -0.0 is
// 0.0 there.
TEST(Protocol, EveryRobotFieldTravelsAndCountsInTheKey) {
  std::size_t n = 0;
  for_each_field(RobotSourceParams{}, [&n](const FieldInfo&, const auto&, const auto&) { ++n; });
  ASSERT_GE(n, 1u);
  auto over_wire = [](const WorkspaceUpload& up) {
    msg::Request req;
    wire::put_upload(up, &req);
    return wire::upload_of(std::move(req));
  };
  const WorkspaceUpload plain = box_upload();
  for (std::size_t i = 0; i < n; ++i) {
    WorkspaceUpload set = plain, negative_zero = plain, zero = plain;
    std::string name;
    std::size_t k = 0;
    auto on_row = [&](WorkspaceUpload* up, const Vec3& v) {
      k = 0;
      for_each_field(static_cast<RobotSourceParams&>(*up), [&](const FieldInfo& f, auto& value, const auto&) {
        if (k++ != i) return;
        name = f.name;
        value = v;
      });
    };
    on_row(&set, Vec3{0.25, -0.5, 0.125});
    on_row(&zero, Vec3{0, 0, 0});
    on_row(&negative_zero, Vec3{-0.0, 0, -0.0});
    SCOPED_TRACE(name);
    auto row = [&](const auto& up) {
      std::optional<Vec3> out;
      k = 0;
      for_each_field(static_cast<const RobotSourceParams&>(up), [&](const FieldInfo&, const auto& value, const auto&) {
        if (k++ == i) out = value;
      });
      return out;
    };
    EXPECT_EQ(row(over_wire(set)), row(set));
    EXPECT_FALSE(row(over_wire(plain)).has_value()) << "unset stays unset";
    EXPECT_EQ(row(over_wire(zero)), row(zero)) << "set to zeros is set";
    EXPECT_EQ(row(server::to_spec(over_wire(set), "x").robot), row(set));
    for (const std::string kind : {"image", "depth", "octomap"}) {
      WorkspaceUpload a = plain, b = set, z = zero, nz = negative_zero;
      a.kind = b.kind = z.kind = nz.kind = kind;
      EXPECT_NE(upload_key(a), upload_key(b)) << kind;
      EXPECT_NE(upload_key(a), upload_key(z)) << kind << ": a base at the origin is not the robot file's";
      EXPECT_EQ(upload_key(z), upload_key(nz)) << kind;
    }
  }
}

// The routing key is docs/service.md's recipe: the golden keys were computed from that text alone, with Python's
// hashlib (SHA-256 over the tag, str(robot), str(kind), the 15 source numbers in list order, the robot rows' numbers
// (has_base and base) as little-endian doubles, str(data), str(path)). A field list in another order, or a row added
// without a new tag, fails here.
TEST(Protocol, WorkspaceIdsAreTheDocumentedHash) {
  WorkspaceUpload image;
  image.robot = "planar2";
  image.kind = "image";
  image.name = "a.png";
  image.data = {1, 2, 3};
  image.mpp = 0.01;
  image.threshold = 100;
  EXPECT_EQ(upload_key(image), "up-7d62f1eb8e53bd134a906f3353c90d71");
  WorkspaceUpload depth;
  depth.robot = "arm3";
  depth.kind = "depth";
  depth.data = {9, 8};
  depth.mpp = 0.5;  // not read by a depth image
  depth.fx = 200;
  depth.fy = 210;
  depth.cx = 100;
  depth.cy = 90;
  depth.cam_pos = {0.5, 0.5, 1.0};
  depth.depth_resolution = 0;  // the default, 0.02
  depth.max_range = 2;
  depth.base = Vec3{0.1, 0.2, 0};
  EXPECT_EQ(upload_key(depth), "up-0c10fe1d1a18bfeedc2b61df327c6500");
}

TEST(Protocol, KindGuessAgreesWithTheEngine) {
  for (const char* name : {"a.bt", "b.OT", "c.depth.png", "d_depth.PNG", "e.png", "f.pgm", "", "g.bt.png"})
    EXPECT_EQ(resolve_workspace_kind("", name), guess_workspace_kind(name)) << name;
  EXPECT_EQ(resolve_workspace_kind("depth", "a.bt"), "depth");
}

TEST(Protocol, CanonicalParamsKeepWhatTheKindUses) {
  WorkspaceParams p;
  p.kind = "depth";
  p.mpp = 0.5;
  p.fx = 300;
  p.cam_pos = {-0.0, 1, 2};
  const WorkspaceParams c = canonical_params(p, "x");
  EXPECT_EQ(c.mpp, 0.0);
  EXPECT_EQ(c.fx, 300.0);
  EXPECT_EQ(c.depth_resolution, SourceParams().depth_resolution);
  EXPECT_FALSE(std::signbit(c.cam_pos[0]));
  const WorkspaceParams o = canonical_params(p, "scan.bt"), oc = canonical_params(WorkspaceParams{}, "scan.bt");
  EXPECT_EQ(o.kind, "depth");  // the kind given wins over the name
  EXPECT_EQ(oc.kind, "octomap");
  EXPECT_EQ(oc.fx + oc.mpp + oc.cam_pos[2] + oc.cam_rpy[0], 0.0);  // an OctoMap uses no parameter
}

}  // namespace
}  // namespace c2g::test

namespace c2g::test {
namespace {

// A URDF robot of the robots folder, loaded by name (its URDF and mesh found beside its file), plans; the same robot
// sent inline is refused, since inline text may not make the server open files.
TEST(PlanningService, UrdfRobotsByNameAndNotInline) {
  server::PlanningService svc(options(), "unit");
  WorkspaceUpload up = box_upload();
  up.robot = "desk2";
  const auto ws = svc.load(up);
  ASSERT_EQ(ws.status, Status::kOk) << ws.message;
  const auto p = svc.plan(query(ws.workspace_id, q2(kPi / 2, 0), {q2(kPi, 0.3)}));
  ASSERT_EQ(p.status, Status::kOk) << p.message;
  EXPECT_TRUE(p.results[0].verified);
  WorkspaceUpload inline_up = box_upload();
  inline_up.robot = "";
  inline_up.robot_yaml = "urdf: /etc/hostname\njoints: [a, b]\ncmap: {cells: [8, 8]}\n";
  const auto refused = svc.load(inline_up);
  EXPECT_EQ(refused.status, Status::kBadRequest);
  EXPECT_NE(refused.message.find("cannot point at a URDF"), std::string::npos) << refused.message;
  EXPECT_EQ(svc.load(box_upload()).status, Status::kOk);  // and it keeps serving
}

// A robot without a model of its own, by name (desk2, a URDF) or inline (a planar arm of other links), gets the model
// of its joint count (models/joints-2) and plans with the learned planner.
TEST(PlanningService, RobotsWithoutTheirOwnModelUseTheJointCountModel) {
  ServiceOptions o = options();
  o.models_dir = C2G_SOURCE_DIR "/models";
  server::PlanningService svc(o, "unit");
  WorkspaceUpload by_name = box_upload();
  by_name.robot = "desk2";
  WorkspaceUpload in_line = box_upload();
  in_line.robot = "";
  in_line.robot_yaml =
      "kind: planar\nbase: [0.5, 0.5]\nlinks:\n  - {length: 0.2, radius: 0.02}\n  - {length: 0.25, radius: 0.02}\n"
      "joints:\n  - {min: -3.14159265, max: 3.14159265}\n  - {min: -3.14159265, max: 3.14159265}\ncmap: {cells: [64, "
      "64]}\n";
  for (const auto& up : {by_name, in_line}) {
    const auto ws = svc.load(up);
    ASSERT_EQ(ws.status, Status::kOk) << ws.message;
    GoalsQuery q = query(ws.workspace_id, q2(kPi / 2, 0), {q2(kPi, 0.3), q2(-1.0, -2.0)});
    q.planner = "c2g";
    const auto p = svc.plan(q);
    ASSERT_EQ(p.status, Status::kOk) << up.robot << ": " << p.message;
    for (const auto& r : p.results) {
      EXPECT_TRUE(r.verified);
      EXPECT_EQ(r.planner, "c2g");
    }
  }
}

// A URDF robot sent inline with its URDF and mesh (robot_file_assets() lists them) loads and plans with every planner
// (the learned ones with the model of its joint count); the files are read
// from a private folder only: a name that climbs out of it, or a URDF that names a file outside the files sent, is
// refused by name, and the server keeps serving.
TEST(PlanningService, InlineUrdfRobotsTravelWithTheirFiles) {
  ServiceOptions o = options();
  o.models_dir = C2G_SOURCE_DIR "/models";
  server::PlanningService svc(o, "unit");
  const std::string robot_file = C2G_SOURCE_DIR "/models/robots/desk6.yaml";
  WorkspaceUpload up = box_upload();
  up.robot = "";
  up.robot_yaml = file_text(robot_file);
  up.extrude = 0.1;
  const auto assets = robot_file_assets(robot_file);
  ASSERT_EQ(assets.size(), 2u);  // robots/desk6.urdf and robots/meshes/forearm.stl
  for (const auto& [name, path] : assets) up.robot_files.push_back({name, read_file_bytes(path)});
  const auto ws = svc.load(up);
  ASSERT_EQ(ws.status, Status::kOk) << ws.message;
  const Config a = (Eigen::VectorXd(3) << 0.0, 0.8, 0.3).finished(),
               b = (Eigen::VectorXd(3) << 2.0, 0.8, 0.3).finished();
  for (const auto& info : planner_table()) {  // every planner, the learned ones with models/joints-3
    GoalsQuery q = query(ws.workspace_id, a, {b});
    q.planner = info.name;
    const auto p = svc.plan(q);
    ASSERT_EQ(p.status, Status::kOk) << info.name << ": " << p.message;
    EXPECT_TRUE(p.results[0].verified) << info.name;
  }
  // Another mesh is another robot: another id.
  WorkspaceUpload other = up;
  other.robot_files[1].data.push_back('\n');
  EXPECT_NE(svc.load(other).workspace_id, ws.workspace_id);

  WorkspaceUpload climbing = up;
  climbing.robot_files[0].name = "robots/../desk6.urdf";
  auto r = svc.load(climbing);
  EXPECT_EQ(r.status, Status::kBadRequest);
  EXPECT_NE(r.message.find("no '.' or '..' part"), std::string::npos) << r.message;
  WorkspaceUpload outside = up;
  std::string urdf(outside.robot_files[0].data.begin(), outside.robot_files[0].data.end());
  const auto at = urdf.find("package://robots/meshes/forearm.stl");
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, 35, "/etc/hostname");
  outside.robot_files[0].data.assign(urdf.begin(), urdf.end());
  r = svc.load(outside);
  EXPECT_EQ(r.status, Status::kBadRequest);
  EXPECT_NE(r.message.find("outside the files sent with the robot"), std::string::npos) << r.message;
  WorkspaceUpload none = up;  // not the server's own desk6 (whose text it would be)
  none.robot_files.clear();
  none.robot_yaml += "# my copy\n";
  r = svc.load(none);
  EXPECT_EQ(r.status, Status::kBadRequest);
  EXPECT_NE(r.message.find("send the URDF and its meshes with it"), std::string::npos) << r.message;
  // However the key is spelled, an inline robot reads no file of the server's.
  WorkspaceUpload quoted = none;
  quoted.robot_yaml = "\"urdf\": " C2G_SOURCE_DIR
                      "/models/robots/desk6.urdf\njoints: [shoulder_pan, shoulder_lift, elbow]\n"
                      "cmap: {cells: [32, 32, 32]}\n";
  r = svc.load(quoted);
  EXPECT_EQ(r.status, Status::kBadRequest);
  EXPECT_NE(r.message.find("outside the files sent with the robot"), std::string::npos) << r.message;
  // Our desk6 with our copies of its files is our robot (one cache entry with loading it by name).
  WorkspaceUpload by_name = box_upload();
  by_name.robot = "desk6";
  by_name.extrude = 0.1;
  const auto named = svc.load(by_name);
  EXPECT_EQ(named.workspace_id, ws.workspace_id);
  EXPECT_TRUE(named.cache_hit);
  EXPECT_EQ(svc.load(box_upload()).status, Status::kOk);  // and it keeps serving
}

}  // namespace
}  // namespace c2g::test
