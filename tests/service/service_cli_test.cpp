// The `c2g` tool against a running server: `c2g load`, and `c2g plan` / `c2g cmap` without --local.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "service_test_util.hpp"

namespace c2g::test {
namespace {

// Runs a shell command; returns its exit status and stdout.
int run(const std::string& cmd, std::string* out) {
  std::string full = "C2G_DOMAIN_ID=" + std::to_string(test_domain()) + " " + cmd;
  FILE* p = ::popen(full.c_str(), "r");
  if (!p) return -1;
  std::array<char, 4096> buf;
  out->clear();
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out->append(buf.data(), n);
  int st = ::pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

class ServiceCli : public ::testing::Test {
 protected:
  void SetUp() override {
    server_.start();
    ASSERT_TRUE(server_.running());
    dir_ = "/tmp/c2g-cli-test-" + std::to_string(::getpid());
    std::system(("mkdir -p " + dir_).c_str());
    auto img = pgm_image(256, 11, 2, 12);
    std::ofstream(dir_ + "/ws.pgm", std::ios::binary).write(reinterpret_cast<const char*>(img.data()), img.size());
    base_ = std::string(C2G_BIN) + " ";
    scene_ = " --robot " C2G_SOURCE_DIR "/models/robots/planar2.yaml --workspace " + dir_ + "/ws.pgm";
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }
  ServerProcess server_{{"--id", "cli-server"}};
  std::string dir_, base_, scene_;
};

TEST_F(ServiceCli, LoadThenPlanAndCMapThroughTheServer) {
  std::string out;
  ASSERT_EQ(run(base_ + "load" + scene_ + " --json --connect-timeout 20", &out), 0) << out;
  auto load = nlohmann::json::parse(out);
  EXPECT_EQ(load["status"], "ok");
  EXPECT_EQ(load["server_id"], "cli-server");
  std::string id = load["workspace_id"];
  EXPECT_EQ(id.rfind("ws-", 0), 0u);

  // The same upload again: same id, a cache hit.
  ASSERT_EQ(run(base_ + "load" + scene_ + " --json --connect-timeout 20", &out), 0) << out;
  EXPECT_EQ(nlohmann::json::parse(out)["workspace_id"], id);
  EXPECT_TRUE(nlohmann::json::parse(out)["cache_hit"].get<bool>());

  // The C++ client with default fields (robot by name, zeros for the defaults) uploads the same workspace: the
  // tool's upload (robot file text, every default spelled out) and this one are one cache entry.
  Client client(client_options());
  ASSERT_TRUE(client.connect(20.0)) << client.last_error();
  WorkspaceUpload up;
  up.robot = "planar2";
  up.name = "ws.pgm";
  up.data = pgm_image(256, 11, 2, 12);
  const auto by_client = client.load_workspace(up);
  ASSERT_EQ(by_client.status, Status::kOk) << by_client.message;
  EXPECT_EQ(by_client.workspace_id, id);
  EXPECT_TRUE(by_client.cache_hit);

  ASSERT_EQ(run(base_ + "plan" + scene_ +
                    " --start 1.5,0.1 --goal 1.9,-0.2 --planner astar --json --remote --connect-timeout 20",
                &out),
            0)
      << out;
  auto plan = nlohmann::json::parse(out);
  EXPECT_EQ(plan["status"], "ok");
  EXPECT_EQ(plan["trajectory"].front(), (std::vector<double>{1.5, 0.1}));
  EXPECT_EQ(plan["trajectory"].back(), (std::vector<double>{1.9, -0.2}));
  EXPECT_TRUE(plan["time_ms"].contains("round_trip"));  // it went through the server

  ASSERT_EQ(run(base_ + "cmap" + scene_ + " --out " + dir_ + "/remote.npy --remote --connect-timeout 20", &out), 0);
  ASSERT_EQ(run(base_ + "cmap" + scene_ + " --out " + dir_ + "/local.npy --local", &out), 0);
  std::ifstream a(dir_ + "/remote.npy", std::ios::binary), b(dir_ + "/local.npy", std::ios::binary);
  std::string ra((std::istreambuf_iterator<char>(a)), {}), rb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_FALSE(ra.empty());
  EXPECT_EQ(ra, rb);  // the server's C-map is the in-process one
}

TEST_F(ServiceCli, PlanFailureStatusesComeBackFromTheServer) {
  std::string out;
  int rc = run(base_ + "plan" + scene_ + " --start 9,0 --goal 1,1 --planner astar --json --remote --connect-timeout 20",
               &out);
  EXPECT_NE(rc, 0);
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["status"], "out_of_limits") << out;
  EXPECT_FALSE(j["message"].get<std::string>().empty());
}

// A URDF robot the server has never seen, in a folder of the user's: `c2g plan` sends the robot file with its URDF and
// mesh, and the server plans for it with the model of its joint count (models/joints-3).
TEST_F(ServiceCli, AUrdfRobotOfTheUsersTravelsWithItsFilesAndGetsALearnedPlanner) {
  const std::string robots = dir_ + "/robots";  // desk6's URDF finds its mesh as package://robots/...
  std::system(("mkdir -p " + robots + "/meshes && cp " C2G_SOURCE_DIR "/models/robots/desk6.urdf " + robots +
               " && cp " C2G_SOURCE_DIR "/models/robots/meshes/forearm.stl " + robots + "/meshes/")
                  .c_str());
  std::ifstream in(C2G_SOURCE_DIR "/models/robots/desk6.yaml");
  std::string yaml((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(robots + "/my_arm.yaml") << yaml << "# my copy\n";
  std::string out;
  ASSERT_EQ(run(base_ + "plan --robot " + robots + "/my_arm.yaml --workspace " + dir_ +
                    "/ws.pgm --extrude 0.1 --start 0,0.8,0.3 --goal 2,0.8,0.3 --planner c2g --json --remote "
                    "--connect-timeout 20",
                &out),
            0)
      << out << "\n"
      << server_.log();
  const auto plan = nlohmann::json::parse(out);
  EXPECT_EQ(plan["status"], "ok");
  EXPECT_EQ(plan["planner"], "c2g");
  EXPECT_TRUE(plan["verified"].get<bool>());
  EXPECT_TRUE(plan["time_ms"].contains("round_trip"));  // it went through the server
}

// `--send-path`: the path travels and the server reads the file itself, under its path policy. The same bytes make
// the same workspace as an upload; a server that reads no paths, or a file outside its roots, is refused.
TEST(ServiceCliPaths, SendPathLoadsTheServersOwnFile) {
  const std::string dir = "/tmp/c2g-cli-paths-" + std::to_string(::getpid());
  const std::string outside = dir + "-outside";
  std::system(("mkdir -p " + dir + " " + outside).c_str());
  const auto img = pgm_image(256, 12, 2, 12);
  for (const std::string& d : {dir, outside})
    std::ofstream(d + "/ws.pgm", std::ios::binary).write(reinterpret_cast<const char*>(img.data()), img.size());
  const std::string robot = " --robot " C2G_SOURCE_DIR "/models/robots/planar2.yaml";
  const std::string load = std::string(C2G_BIN) + " load" + robot + " --json --connect-timeout 20 --workspace ";
  std::string out;
  {
    ServerProcess server({"--allow-paths", "true", "--path-root", dir});
    server.start();
    ASSERT_EQ(run(load + dir + "/ws.pgm", &out), 0) << out << "\n" << server.log();
    const std::string id = nlohmann::json::parse(out)["workspace_id"];
    ASSERT_EQ(run(load + dir + "/ws.pgm --send-path", &out), 0) << out;
    auto by_path = nlohmann::json::parse(out);
    EXPECT_EQ(by_path["workspace_id"], id);
    EXPECT_TRUE(by_path["cache_hit"].get<bool>());
    // A plan that sends the path plans on the server's file.
    ASSERT_EQ(run(std::string(C2G_BIN) + " plan" + robot + " --workspace " + dir +
                      "/ws.pgm --send-path --start 1.5,0.1 --goal 1.9,-0.2 --planner astar --json --remote "
                      "--connect-timeout 20",
                  &out),
              0)
        << out;
    EXPECT_EQ(nlohmann::json::parse(out)["status"], "ok");
    // The same picture outside the roots: the server checked the path it was sent.
    EXPECT_NE(run(load + outside + "/ws.pgm --send-path", &out), 0) << out;
    EXPECT_EQ(nlohmann::json::parse(out)["status"], "bad_request") << out;
  }
  {
    ServerProcess server({"--allow-paths", "false"});
    server.start();
    EXPECT_NE(run(load + dir + "/ws.pgm --send-path", &out), 0) << out;
    auto refused = nlohmann::json::parse(out);
    EXPECT_EQ(refused["status"], "bad_request");
    EXPECT_NE(refused["message"].get<std::string>().find("allow_paths"), std::string::npos) << out;
    EXPECT_EQ(run(load + dir + "/ws.pgm", &out), 0) << out;  // bytes are still welcome
  }
  std::system(("rm -rf " + dir + " " + outside).c_str());
}

// `c2g bench-service --quick` starts its own server and writes one row per request; every request is answered ok
// (astar on feasible queries), in both paths and all three sections, and by the echo service of the DDS floor.
TEST(ServiceBench, QuickRunWritesEveryRequestAndItsSummary) {
  const std::string dir = "/tmp/c2g-bench-service-test-" + std::to_string(::getpid());
  std::string out;
  ASSERT_EQ(
      run(std::string(C2G_BIN) +
              " bench-service --quick --planner astar --robot " C2G_SOURCE_DIR "/models/robots/planar2.yaml --out " +
              dir + " 2>&1",
          &out),
      0)
      << out;
  std::ifstream csv(dir + "/results.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "section,setting,path,rep,status,time_ms,server_ms");
  std::map<std::string, int> rows;  // section/path -> count
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    ASSERT_EQ(f.size(), 7u) << line;
    EXPECT_EQ(f[4], "ok") << line;
    EXPECT_GT(std::stod(f[5]), 0.0) << line;
    ++rows[f[0] + "/" + f[2]];
  }
  // --quick: 20 warm queries for 1 and 4 clients; 2 sizes x 2 loads; 1 and 10 goals x 2 requests.
  EXPECT_EQ(rows["warm/in-process"], 40);
  EXPECT_EQ(rows["warm/service"], 40);
  EXPECT_EQ(rows["cold/service"], 4);
  EXPECT_EQ(rows["cold/in-process"], 4);
  EXPECT_EQ(rows["goals/service"], 4);
  EXPECT_EQ(rows["goals/in-process"], 4);
  EXPECT_EQ(rows["echo/echo"], 40);  // the DDS floor: the same 20 queries for 1 and 4 clients, every one answered
  std::ifstream md(dir + "/summary.md");
  const std::string summary((std::istreambuf_iterator<char>(md)), {});
  for (const char* part : {"## Warm queries", "| 4 clients | service |", "## Cold workspaces by size", "| 10 goals |",
                           "## The DDS floor", "waypoints (the warm replies' median)", "CPU us per request, echo"})
    EXPECT_NE(summary.find(part), std::string::npos) << part;
  // bench-service re-executed itself with huge pages for malloc (c2g/common/malloc_tunables.hpp), and says so.
  EXPECT_NE(summary.find("echo server): glibc.malloc.hugetlb=1"), std::string::npos);
  // The floor's CPU columns come from the kernel's process clocks (clock_getcpuclockid): numbers, not nan.
  const std::size_t floor = summary.find("## The DDS floor");
  ASSERT_NE(floor, std::string::npos);
  EXPECT_EQ(summary.find("nan", floor), std::string::npos) << summary.substr(floor);
  for (const char* png : {"warm_latency_histogram.png", "cold_by_size.png", "goals_per_request.png"})
    EXPECT_TRUE(std::ifstream(dir + "/" + png).good()) << png;
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace
}  // namespace c2g::test
