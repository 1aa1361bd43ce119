// The c2g command-line tool against the contract of docs/contract.md (JSON, exit codes, .npy export).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "c2g/common/npy.hpp"
#include "c2g/params/robot_params.hpp"
#include "c2g/params/timing_params.hpp"
#include "c2g/params/workspace_params.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

struct ToolRun {
  int status;
  std::string out;
};

// stdout, or stdout and stderr together.
ToolRun run(const std::string& args, bool with_stderr = false) {
  const std::string cmd = std::string(C2G_BIN) + " " + args + (with_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* p = popen(cmd.c_str(), "r");
  ToolRun r{-1, ""};
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  r.status = WEXITSTATUS(pclose(p));
  return r;
}

class Tool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir();
    // 1 m x 1 m at 256 px: a block right of the base, the rest free.
    cv::Mat img(256, 256, CV_8UC1, cv::Scalar(255));
    img(cv::Rect(200, 100, 30, 40)).setTo(0);
    image_ = dir_ + "/ws.png";
    cv::imwrite(image_, img);
    robot_ = test::source_path("models/robots/planar2.yaml");
  }
  std::string dir_, image_, robot_;
};

TEST_F(Tool, PlanPrintsTheContractJson) {
  const ToolRun r = run("plan --local --robot " + robot_ + " --workspace " + image_ +
                        " --mpp 0.00390625 --start 0.5,0.3 --goal -2.0,1.0 --planner astar --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["planner"], "astar");
  EXPECT_TRUE(j["verified"].get<bool>());
  const auto traj = j["trajectory"].get<std::vector<std::vector<double>>>();
  ASSERT_GE(traj.size(), 2u);
  EXPECT_EQ(traj.front(), (std::vector<double>{0.5, 0.3}));
  EXPECT_EQ(traj.back(), (std::vector<double>{-2.0, 1.0}));
  double len = 0;
  for (std::size_t i = 1; i < traj.size(); ++i)
    len += std::hypot(traj[i][0] - traj[i - 1][0], traj[i][1] - traj[i - 1][1]);
  EXPECT_NEAR(j["length"].get<double>(), len, 1e-9);
  EXPECT_GT(j["time_ms"]["total"].get<double>(), 0.0);
}

TEST_F(Tool, PlanWithTimingPrintsTheTimedTrajectoryAndItsPicture) {
  const std::string png = dir_ + "/timed.png";
  const ToolRun r = run("plan --local --robot " + robot_ + " --workspace " + image_ +
                        " --start 0.5,0.3 --goal -2.0,1.0 --planner astar --json --timing --sample-period 0.02 "
                        "--velocity-scaling 0.5 --png " +
                        png);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const auto& timed = j["timed"];
  const auto t = timed["t"].get<std::vector<double>>();
  const auto q = timed["q"].get<std::vector<std::vector<double>>>();
  const auto qd = timed["qd"].get<std::vector<std::vector<double>>>();
  ASSERT_GE(t.size(), 3u);
  EXPECT_EQ(t[1], 0.02);
  EXPECT_DOUBLE_EQ(t.back(), timed["duration"].get<double>());
  EXPECT_EQ(q.front(), (std::vector<double>{0.5, 0.3}));
  EXPECT_EQ(q.back(), (std::vector<double>{-2.0, 1.0}));
  EXPECT_EQ(qd.back(), (std::vector<double>{0.0, 0.0}));
  for (const auto& v : qd) EXPECT_LE(std::abs(v[0]), 1.0 * (1 + 1e-9));  // planar2: 2.0 rad/s, half of it
  EXPECT_FALSE(cv::imread(dir_ + "/timed_timing.png").empty());
  const ToolRun bad = run("plan --local --robot " + robot_ + " --workspace " + image_ +
                          " --start 0.5,0.3 --goal -2.0,1.0 --planner astar --json --timing --acceleration-scaling 0");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("acceleration scaling must be in (0, 1]"), std::string::npos) << bad.out;
}

TEST_F(Tool, BadInputGivesStatusMessageAndNonZeroExit) {
  const std::string base = "plan --local --robot " + robot_ + " --workspace " + image_ + " --json --planner astar ";
  const auto status_of = [&](const std::string& args) {
    const ToolRun r = run(base + args);
    EXPECT_NE(r.status, 0) << args;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["message"].get<std::string>().empty());
    return j["status"].get<std::string>();
  };
  EXPECT_EQ(status_of("--start 0,0,0 --goal 1,1"), "bad_request");
  EXPECT_EQ(status_of("--start nan,0 --goal 1,1"), "bad_request");
  EXPECT_EQ(status_of("--start 0,0 --goal 9,1"), "out_of_limits");
  EXPECT_EQ(status_of("--start abc,0 --goal 1,1"), "bad_request");
  // Link 1 pointing into the block at x = 0.78..0.9 m, y = 0.45..0.61 m: start in collision.
  EXPECT_EQ(status_of("--start 0.0,0.0 --goal 1,1"), "start_in_collision");
  const ToolRun missing =
      run("plan --local --robot " + robot_ + " --workspace /nonexistent.png --start 0,0 --goal 1,1 --json");
  EXPECT_NE(missing.status, 0);
  EXPECT_EQ(nlohmann::json::parse(missing.out)["status"], "bad_request");
}

TEST_F(Tool, CmapWritesTheNpyContract) {
  const std::string out = dir_ + "/c.npy", png = dir_ + "/c.png";
  const ToolRun r =
      run("cmap --local --robot " + robot_ + " --workspace " + image_ + " --out " + out + " --png " + png);
  ASSERT_EQ(r.status, 0);
  std::vector<int> shape;
  const auto cells = read_npy_u8(out, &shape);
  EXPECT_EQ(shape, (std::vector<int>{64, 64}));
  // q = (0, 0) points the arm along +x through the block: cells around joint 0 = 0 are blocked.
  EXPECT_EQ(cells[32 * 64 + 32], 1);
  // q0 = pi/2 points up, away from the block.
  EXPECT_EQ(cells[48 * 64 + 32], 0);
  EXPECT_FALSE(cv::imread(png).empty());
}

// The first word of each line under "Subcommands:" in CLI11's help is a sub-command name; the description above it
// ("C-maps, planners, training") must not count.
TEST_F(Tool, HelpListsTheSubcommands) {
  const ToolRun r = run("--help");
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream lines(r.out);
  std::set<std::string> listed;
  bool in_list = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("Subcommands:", 0) == 0) {
      in_list = true;
    } else if (in_list && line.rfind("  ", 0) == 0) {
      std::istringstream words(line);
      std::string name;
      words >> name;
      listed.insert(name);
    } else if (in_list && !line.empty()) {
      in_list = false;
    }
  }
  std::set<std::string> expected{"cmap", "plan", "render", "dataset", "train", "bench", "robot", "arms"};
  // A build without the DDS service (C2G_BUILD_SERVICE=OFF) has no service sub-commands, a default build all four.
  if (listed.count("serve")) expected.insert({"serve", "load", "status", "bench-service"});
  EXPECT_EQ(listed, expected) << r.out;
}

// `c2g arms` writes each drawn arm as a URDF and a robot file that `c2g robot show` reads; a bad joint count is
// refused.
TEST_F(Tool, ArmsWritesRobotFilesThatLoad) {
  const std::string dir = test::temp_dir() + "/arms";
  const ToolRun r = run("arms --joints 3 --held-out --count 2 --seed 9 --out " + dir);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(dir + "/arm-001.yaml"), std::string::npos) << r.out;
  const ToolRun show = run("robot show " + dir + "/arm-001.yaml");
  EXPECT_EQ(show.status, 0) << show.out;
  EXPECT_NE(show.out.find("3 planned joints"), std::string::npos) << show.out;
  EXPECT_NE(run("arms --joints 4 --out " + dir).status, 0);
}

// `c2g train ...` is c2g-train's command line (the trainer is its own binary, the one that loads LibTorch): its help
// comes back through c2g, and its errors name the command.
TEST_F(Tool, TrainRunsTheTrainer) {
  const ToolRun help = run("train --help");
  ASSERT_EQ(help.status, 0) << help.out;
  EXPECT_NE(help.out.find("--convert-pt"), std::string::npos) << help.out;
  const ToolRun bad = run("train --robot /nonexistent/robot.yaml --out " + test::temp_dir() + "/m");
  EXPECT_EQ(bad.status, 2) << bad.out;
  // The message (stderr, which run() drops) names the command and the file.
  const std::string cmd =
      std::string(C2G_BIN) + " train --robot /nonexistent/robot.yaml --out " + test::temp_dir() + "/m 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string err;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) err.append(buf.data(), n);
  pclose(p);
  EXPECT_NE(err.find("c2g train: cannot open robot file /nonexistent/robot.yaml"), std::string::npos) << err;
}

TEST(ToolBench, QuickModeWritesTheCsvContractAndEveryOkRowIsVerified) {
  const std::string dir = test::temp_dir() + "/bench";
  const std::string cmd = std::string(C2G_BIN) + " bench --quick --robot " +
                          test::source_path("models/robots/planar2.yaml") +
                          " --planners astar,astar-lazy,rrtconnect --out " + dir + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream csv(dir + "/results.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("workspace,query,planner,regime,status,time_ms,length,verified", 0), 0u) << line;
  int rows = 0, ok = 0, cold = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    ASSERT_GE(f.size(), 8u) << line;
    ++rows;
    cold += f[3] == "cold";
    if (f[4] == "ok") {
      ++ok;
      EXPECT_EQ(f[7], "true") << line;
      EXPECT_GT(std::stod(f[6]), 0.0);
    }
  }
  EXPECT_EQ(rows, 3 * 5 * 3);  // --quick: 3 workspaces x 5 queries, three planners
  EXPECT_EQ(cold, 3 * 3);
  EXPECT_GE(ok, rows - 2);
  for (const char* png : {"times_histogram.png", "time_mean_sd.png", "length_mean_sd.png"})
    EXPECT_FALSE(cv::imread(dir + "/" + png).empty()) << png;
  std::ifstream md(dir + "/summary.md");
  const std::string summary((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(summary.find("| astar |"), std::string::npos);
  EXPECT_NE(summary.find("machine:"), std::string::npos);
}

}  // namespace
}  // namespace c2g

// The command line as a newcomer meets it (issue 11): shipped robots by name, their shipped models by default, a
// quick in-process decision when no server can be there, and the C-map table cached on disk across processes.
namespace c2g {
namespace {

struct ToolRunErr {
  int status;
  std::string out, err;
};

// Runs the tool with `env` ("NAME=value ...") before it, capturing stdout and stderr.
ToolRunErr run_env(const std::string& env, const std::string& args, const std::string& dir) {
  const std::string err_file = dir + "/stderr.txt";
  const std::string cmd = env + " " + std::string(C2G_BIN) + " " + args + " 2>" + err_file;
  FILE* p = popen(cmd.c_str(), "r");
  ToolRunErr r{-1, "", ""};
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  r.status = WEXITSTATUS(pclose(p));
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A DDS domain of our own: its lock file taken as the service tests take theirs (/tmp/c2g-domain-N.lock, kept open
// until exit) and none of its Fast DDS ports (7400 + 250 d + 10 ...) bound on this machine.
int unused_domain() {
  std::string bound;
  for (const char* t : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(t);
    bound.append(std::istreambuf_iterator<char>(in), {});
  }
  for (int i = 0; i < 200; ++i) {
    const int d = 1 + (getpid() + 37 * i) % 200;
    bool used = false;
    for (int port = 7400 + 250 * d + 10; port < 7400 + 250 * d + 250 && !used; ++port) {
      char hex[8];
      std::snprintf(hex, sizeof hex, ":%04X ", port);
      used = contains(bound, hex);
    }
    if (used) continue;
    const int fd = ::open(("/tmp/c2g-domain-" + std::to_string(d) + ".lock").c_str(), O_RDWR | O_CREAT, 0666);
    if (fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // fd stays open: the domain is ours
    if (fd >= 0) ::close(fd);
  }
  return 200;
}

std::vector<std::string> table_files(const std::string& dir) {
  std::vector<std::string> out;
  if (!std::filesystem::exists(dir)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().rfind("cmap-table-", 0) == 0) out.push_back(e.path().string());
  return out;
}

TEST_F(Tool, ShippedRobotByNameWithItsShippedModelPlansWithTheLearnedPlanner) {
  // Before: "bad_request: c2g needs a trained model (--model DIR)" (no --model) and no robot called "planar2".
  const ToolRun r = run("plan --local --robot planar2 --workspace " + image_ +
                        " --mpp 0.00390625 --start 0.5,0.3 --goal -2.0,1.0 --planner c2g --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "ok") << r.out;
  EXPECT_EQ(j["planner"], "c2g");
  EXPECT_TRUE(j["verified"].get<bool>());
  EXPECT_TRUE(j["time_ms"].contains("network")) << "the learned network ran: " << r.out;
  // The same plan as with the file and the model named explicitly.
  const ToolRun explicit_run =
      run("plan --local --robot " + robot_ + " --model " + test::source_path("models/planar2") + " --workspace " +
          image_ + " --mpp 0.00390625 --start 0.5,0.3 --goal -2.0,1.0 --planner c2g --json");
  ASSERT_EQ(explicit_run.status, 0) << explicit_run.out;
  // Without --planner: the default, A* (kDefaultPlanner), which needs no model.
  const ToolRun plain = run("plan --local --robot planar2 --workspace " + image_ +
                            " --mpp 0.00390625 --start 0.5,0.3 --goal -2.0,1.0 --json");
  ASSERT_EQ(plain.status, 0) << plain.out;
  EXPECT_EQ(nlohmann::json::parse(plain.out)["planner"], "astar");
  EXPECT_EQ(nlohmann::json::parse(explicit_run.out)["trajectory"], j["trajectory"]);
}

TEST_F(Tool, UnknownRobotNameSaysWhereItLooked) {
  const ToolRun r = run("plan --local --robot planar9 --workspace " + image_ + " --start 0,0 --goal 1,1 --json");
  EXPECT_NE(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "bad_request");
  const std::string msg = j["message"];
  EXPECT_TRUE(contains(msg, "planar9")) << msg;
  EXPECT_TRUE(contains(msg, "no shipped robot")) << msg;
  EXPECT_TRUE(contains(msg, "/robots")) << "lists the folders searched: " << msg;
}

TEST_F(Tool, RobotFileModelKeyPicksTheModelAndARobotWithoutOneNeedsModel) {
  std::ifstream in(robot_);
  const std::string yaml((std::istreambuf_iterator<char>(in)), {});
  const std::string query = " --workspace " + image_ + " --start 0.5,0.3 --goal -2.0,1.0 --json --planner ";
  // A copy elsewhere with `model:` naming the shipped model (absolute): planned by the network.
  test::write_file(dir_ + "/with_key.yaml", yaml + "model: " + test::source_path("models/planar2") + "\n");
  const ToolRun keyed = run("plan --local --robot " + dir_ + "/with_key.yaml" + query + "c2g");
  ASSERT_EQ(keyed.status, 0) << keyed.out;
  EXPECT_EQ(nlohmann::json::parse(keyed.out)["status"], "ok");
  // A copy with no key and no models folder beside it gets the model of its joint count (models/joints-2).
  test::write_file(dir_ + "/bare.yaml", yaml);
  const ToolRun bare = run("plan --local --robot " + dir_ + "/bare.yaml" + query + "c2g");
  ASSERT_EQ(bare.status, 0) << bare.out;
  EXPECT_EQ(nlohmann::json::parse(bare.out)["planner"], "c2g");
  // One whose C-map no shipped model fits (32 x 32 cells): the learned planner asks for --model, a grid planner runs.
  std::string coarse = yaml;
  coarse.replace(coarse.find("[64, 64]"), 8, "[32, 32]");
  test::write_file(dir_ + "/coarse.yaml", coarse);
  const ToolRun none = run("plan --local --robot " + dir_ + "/coarse.yaml" + query + "c2g");
  EXPECT_NE(none.status, 0);
  EXPECT_TRUE(contains(nlohmann::json::parse(none.out)["message"].get<std::string>(), "--model")) << none.out;
  EXPECT_EQ(run("plan --local --robot " + dir_ + "/coarse.yaml" + query + "astar").status, 0);
  // `model:` naming a folder without a model is an error that names the key.
  test::write_file(dir_ + "/bad_key.yaml", yaml + "model: ../nowhere\n");
  const ToolRun bad = run("plan --local --robot " + dir_ + "/bad_key.yaml" + query + "c2g");
  EXPECT_NE(bad.status, 0);
  const auto jb = nlohmann::json::parse(bad.out);
  EXPECT_EQ(jb["status"], "bad_request");
  EXPECT_TRUE(contains(jb["message"].get<std::string>(), "key 'model'")) << bad.out;
}

TEST_F(Tool, WithoutAServerPlansInProcessAtOnceAndSaysSo) {
  // Before: every call without --local waited the 2 s connect timeout ("no c2g server answered within 2 s").
  const int domain = unused_domain();
  const ToolRunErr r = run_env(
      "C2G_DOMAIN_ID=" + std::to_string(domain),
      "plan --robot planar2 --workspace " + image_ + " --start 0.5,0.3 --goal -2.0,1.0 --planner astar --json", dir_);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "ok");
  EXPECT_TRUE(contains(r.err, "c2g plan: in-process")) << r.err;
  // The quick decision (no DDS participant of the domain on this machine), not the connect timeout.
  EXPECT_TRUE(contains(r.err, "no DDS participant of domain " + std::to_string(domain))) << r.err;
  EXPECT_FALSE(contains(r.err, "within")) << r.err;
  // --remote waits for a server (it may be starting) and refuses to plan here, with the reason.
  const ToolRunErr remote = run_env("C2G_DOMAIN_ID=" + std::to_string(domain),
                                    "plan --remote --connect-timeout 0.5 --robot planar2 --workspace " + image_ +
                                        " --start 0.5,0.3 --goal -2.0,1.0 --planner astar --json",
                                    dir_);
  EXPECT_NE(remote.status, 0);
  const auto jr = nlohmann::json::parse(remote.out);
  EXPECT_TRUE(contains(jr["message"].get<std::string>(), "no c2g server")) << remote.out;
  EXPECT_EQ(jr["status"], "timeout") << remote.out;  // the wait ran out; the request itself was fine
}

TEST_F(Tool, CMapTableBuiltByOneProcessIsReadByTheNext) {
  const std::string cache = dir_ + "/cache", env = "C2G_CACHE_DIR=" + cache;
  const std::string args = "cmap --local --robot planar2 --workspace " + image_ + " --out ";
  const ToolRunErr first = run_env(env, args + dir_ + "/a.npy", dir_);
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_TRUE(contains(first.err, "table built and saved to " + cache)) << first.err;
  const auto files = table_files(cache);
  ASSERT_EQ(files.size(), 1u);
  const ToolRunErr second = run_env(env, args + dir_ + "/b.npy", dir_);
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_TRUE(contains(second.err, "table from the disk cache " + cache)) << second.err;
  std::vector<int> sa, sb;
  EXPECT_EQ(read_npy_u8(dir_ + "/a.npy", &sa), read_npy_u8(dir_ + "/b.npy", &sb));

  // A damaged file (one byte flipped in the middle) is not used: the table is built again and the file replaced.
  {
    std::fstream f(files[0], std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(0, std::ios::end);
    const auto mid = f.tellg() / 2;
    f.seekg(mid);
    char c = 0;
    f.read(&c, 1);
    c = static_cast<char>(c ^ 0x5a);
    f.seekp(mid);
    f.write(&c, 1);
  }
  const ToolRunErr third = run_env(env, args + dir_ + "/c.npy", dir_);
  ASSERT_EQ(third.status, 0) << third.err;
  EXPECT_TRUE(contains(third.err, "table built and saved")) << third.err;
  std::vector<int> sc;
  EXPECT_EQ(read_npy_u8(dir_ + "/a.npy", &sa), read_npy_u8(dir_ + "/c.npy", &sc));
  EXPECT_TRUE(contains(run_env(env, args + dir_ + "/d.npy", dir_).err, "from the disk cache"));

  // C2G_CACHE_DIR=none: no cache at all.
  const ToolRunErr off = run_env("C2G_CACHE_DIR=none", args + dir_ + "/e.npy", dir_);
  ASSERT_EQ(off.status, 0) << off.err;
  EXPECT_FALSE(contains(off.err, "cache")) << off.err;
}

TEST(ToolRobot, ShowPrintsTheChainThePairsAndWritesAPicture) {
  const std::string png = test::temp_dir() + "/desk6.png";
  const ToolRun r = run("robot show " + test::source_path("models/robots/desk6.yaml") + " --png " + png);
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* part : {"q0 shoulder_pan", "wrist_1 = 0.0000", "forearm  q2", "mesh forearm.stl",
                           "base_link - forearm", "base_link - upper_arm: touching at every", "table: z = 0"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part << " missing in:\n" << r.out;
  const cv::Mat img = cv::imread(png);
  EXPECT_GT(img.cols, 800);
  const ToolRun bad = run("robot show " + test::source_path("models/robots/desk6.urdf"));
  EXPECT_NE(bad.status, 0);
}

// A mesh given as package://mypkg/... is found in a --package-path folder, and not without it.
TEST(ToolRobot, PackagePathFindsAUrdfsMeshPackage) {
  const std::string dir = test::temp_dir();
  std::filesystem::create_directories(dir + "/share/mypkg/meshes");
  std::filesystem::create_directories(dir + "/robot");
  std::filesystem::copy_file(test::source_path("models/robots/meshes/forearm.stl"),
                             dir + "/share/mypkg/meshes/forearm.stl");
  std::ifstream in(test::source_path("models/robots/desk6.urdf"));
  std::stringstream urdf;
  urdf << in.rdbuf();
  std::string text = urdf.str();
  const std::string from = "package://robots/meshes/forearm.stl";
  text.replace(text.find(from), from.size(), "package://mypkg/meshes/forearm.stl");
  test::write_file(dir + "/robot/arm.urdf", text);
  test::write_file(dir + "/robot/arm.yaml",
                   "urdf: arm.urdf\njoints: [shoulder_pan, shoulder_lift, elbow]\n"
                   "cmap: {cells: [8, 8, 8]}\ntable: {z: 0.0}\n");
  EXPECT_NE(run("robot show " + dir + "/robot/arm.yaml").status, 0);
  const ToolRun r = run("robot show " + dir + "/robot/arm.yaml --package-path " + dir + "/share");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("mesh forearm.stl"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace c2g

// --- The field lists (c2g/params): the docs tables, the CLI flags and the engine's messages come from them ---

namespace c2g {
namespace {

template <class P>
std::string fields_table() {
  std::ostringstream t;
  t << "| name (wire, Python) | CLI flag | used by | unit | default | meaning |\n|---|---|---|---|---|---|\n";
  P p;
  for_each_field(p, [&t](const FieldInfo& f, const auto&, const auto& def) {
    std::ostringstream d;
    using T = std::decay_t<decltype(def)>;
    if constexpr (std::is_arithmetic_v<T>) {
      d << def;
    } else if constexpr (is_optional_field<T>::value) {
      d << "unset";
    } else {
      d << def[0] << "," << def[1] << "," << def[2];
    }
    t << "| `" << f.name << "` | `" << cli_flag(f) << "` | " << (*f.used_by ? f.used_by : "all") << " | " << f.unit
      << " | " << d.str() << " | " << f.help << (f.zero_is_default ? "; 0 on the wire = the default" : "") << " |\n";
  });
  return t.str();
}

// The text between "<!-- fields: NAME -->\n" and "<!-- end fields -->" in docs/contract.md.
std::string docs_table(const std::string& name) {
  std::ifstream f(test::source_path("docs/contract.md"));
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string doc = ss.str();
  const std::string open = "<!-- fields: " + name + " -->\n";
  const auto a = doc.find(open);
  if (a == std::string::npos) return "(no " + open + "in docs/contract.md)";
  const auto b = doc.find("<!-- end fields -->", a);
  return doc.substr(a + open.size(), b == std::string::npos ? std::string::npos : b - a - open.size());
}

TEST(FieldLists, TheDocsTablesAreTheLists) {
  EXPECT_EQ(docs_table("workspace"), fields_table<SourceParams>())
      << "docs/contract.md's workspace table is not c2g/params/workspace_params.hpp's list; it should read:\n"
      << fields_table<SourceParams>();
  EXPECT_EQ(docs_table("timing"), fields_table<TimingOptions>())
      << "docs/contract.md's timing table is not c2g/params/timing_params.hpp's list; it should read:\n"
      << fields_table<TimingOptions>();
  EXPECT_EQ(docs_table("robot"), fields_table<RobotSourceParams>())
      << "docs/contract.md's robot table is not c2g/params/robot_params.hpp's list; it should read:\n"
      << fields_table<RobotSourceParams>();
}

TEST(FieldLists, EveryFieldIsAFlagOfPlanWithItsDefault) {
  const ToolRun help = run("plan --help");
  ASSERT_EQ(help.status, 0);
  auto check = [&help](const FieldInfo& f, const auto&, const auto& def) {
    const auto at = help.out.find(cli_flag(f) + " ");
    ASSERT_NE(at, std::string::npos) << cli_flag(f) << " is not an option of c2g plan:\n" << help.out;
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(def)>>) {
      std::ostringstream d;
      d << def;
      const std::string line = help.out.substr(at, help.out.find('\n', at) - at);
      EXPECT_NE(line.find(d.str()), std::string::npos) << cli_flag(f) << " does not show its default " << d.str();
    }
  };
  SourceParams s;
  for_each_field(s, check);
  TimingOptions t;
  for_each_field(t, check);
  RobotSourceParams r;
  for_each_field(r, check);
}

TEST_F(Tool, AFieldOfTheListReachesTheEngineAndItsMessageNamesTheFlag) {
  ToolRun r = run("plan --local --robot " + robot_ + " --workspace " + image_ +
                      " --start 0,0 --goal 0.5,0 --planner astar --json --mpp -1",
                  true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("metres per pixel must be a positive number (set with --mpp)"), std::string::npos) << r.out;
  r = run("plan --local --robot " + robot_ + " --workspace " + image_ +
              " --start 0,0 --goal 0.5,0 --planner astar --json --cam-pos 1,2",
          true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("--cam-pos"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 numbers"), std::string::npos) << r.out;
  // The image does not read the camera: a valid camera changes nothing, and the plan is the one without it.
  const ToolRun a = run("plan --local --robot " + robot_ + " --workspace " + image_ +
                        " --start 0.5,0.3 --goal -2.0,1.0 --planner astar --json");
  const ToolRun b = run("plan --local --robot " + robot_ + " --workspace " + image_ +
                        " --start 0.5,0.3 --goal -2.0,1.0 --planner astar --json --cam-pos 1,2,3 --max-range 2");
  ASSERT_EQ(a.status, 0);
  ASSERT_EQ(b.status, 0);
  EXPECT_EQ(nlohmann::json::parse(a.out)["trajectory"], nlohmann::json::parse(b.out)["trajectory"]);
}

// The robot source's rows (c2g/params/robot_params.hpp) are flags too: --base stands the robot elsewhere (q = 0 points
// link 1 into the block from the file's base, and past it from y = 0.9 m), a bad base is named with its flag, and
// the flag takes 2 or 3 numbers.
TEST_F(Tool, ARobotFieldOfTheListReachesTheEngineAndItsMessageNamesTheFlag) {
  const std::string plan =
      "plan --local --robot " + robot_ + " --workspace " + image_ + " --start 0,0 --goal 1,1 --planner astar --json";
  const ToolRun at_file = run(plan, true);
  EXPECT_EQ(nlohmann::json::parse(at_file.out)["status"], "start_in_collision") << at_file.out;
  const ToolRun moved = run(plan + " --base 0.5,0.9", true);
  ASSERT_EQ(moved.status, 0) << moved.out;
  EXPECT_EQ(nlohmann::json::parse(moved.out)["status"], "ok") << moved.out;
  const ToolRun nan_base = run(plan + " --base 0.5,nan", true);
  EXPECT_NE(nan_base.status, 0);
  EXPECT_NE(nan_base.out.find("the robot base's y = nan"), std::string::npos) << nan_base.out;
  EXPECT_NE(nan_base.out.find("(set with --base)"), std::string::npos) << nan_base.out;
  const ToolRun four = run(plan + " --base 1,2,3,4", true);
  EXPECT_NE(four.status, 0);
  EXPECT_NE(four.out.find("--base"), std::string::npos) << four.out;
  EXPECT_NE(four.out.find("2 or 3 numbers"), std::string::npos) << four.out;
}

}  // namespace
}  // namespace c2g
