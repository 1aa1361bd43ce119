// Writes the request harness's seed corpus: CDR-encoded c2g::msg::Request samples (load by name and by robot text,
// image and depth and OctoMap sources, plans with one and several goals on the "preloaded" workspace, a C-map and a
// drop). Usage: fuzz_request_seeds OUT_DIR (run by hand; the output is committed under fuzz/corpus/request).
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "c2g/msg/c2gPubSubTypes.h"
#include "c2g/protocol/wire.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace_source.hpp"

using namespace c2g;

namespace {

std::string src(const std::string& rel) { return std::string(C2G_SOURCE_DIR) + "/" + rel; }

void write(const std::string& path, msg::Request req) {
  static msg::RequestPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&req)());
  if (!type.serialize(&req, &payload)) throw std::runtime_error("serialize failed: " + path);
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(payload.data), payload.length);
}

WorkspaceUpload upload(const std::string& robot, const std::string& kind, const std::string& file) {
  WorkspaceUpload up;
  up.robot = robot;
  up.kind = kind;
  up.name = file.substr(file.rfind('/') + 1);
  up.data = read_file_bytes(src(file));
  return up;
}

msg::Request load(const WorkspaceUpload& up) {
  msg::Request req;
  req.client_id("seed");
  req.request_id(1);
  req.kind(msg::RequestKind::KIND_LOAD_WORKSPACE);
  wire::put_upload(up, &req);
  return req;
}

msg::Request plan(std::vector<std::vector<double>> goals, const std::string& planner) {
  msg::Request req;
  req.client_id("seed");
  req.request_id(2);
  req.kind(msg::RequestKind::KIND_PLAN);
  req.workspace_id("preloaded");
  req.start(wire::to_wire(std::vector<double>{0.5, 0.3}));
  for (auto& g : goals) req.goals().push_back(wire::to_wire(g));
  req.planner(planner);
  req.smooth(true);
  req.seed(1);
  return req;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_request_seeds OUT_DIR\n");
    return 2;
  }
  const std::string out = argv[1];
  auto planar = upload("planar2", "image", "fuzz/corpus/image/block_32.pgm");
  planar.mpp = 1.0 / 32;
  write(out + "/load_planar2_pgm", load(planar));
  auto arm3 = upload("arm3", "image", "fuzz/corpus/image/block_32.pgm");
  arm3.mpp = 1.0 / 32;
  arm3.extrude = 0.1;
  write(out + "/load_arm3_extruded", load(arm3));
  auto depth = upload("arm3", "depth", "fuzz/corpus/depth/box_32.depth.png");
  depth.fx = depth.fy = 32;
  depth.cx = depth.cy = 16;
  depth.cam_pos = {0.5, 0.5, 1.0};
  write(out + "/load_arm3_depth", load(depth));
  write(out + "/load_arm3_octomap", load(upload("arm3", "octomap", "fuzz/corpus/octomap/box.bt")));
  auto inline_robot = upload("", "image", "fuzz/corpus/image/block_32.pgm");
  inline_robot.mpp = 1.0 / 32;
  std::ifstream robot(src("models/robots/planar2.yaml"));
  inline_robot.robot_yaml = std::string(std::istreambuf_iterator<char>(robot), {});
  write(out + "/load_inline_robot", load(inline_robot));
  // A URDF robot sent with its files (protocol 3): desk6 with its URDF and STL mesh.
  auto urdf_robot = upload("", "image", "fuzz/corpus/image/block_32.pgm");
  urdf_robot.mpp = 1.0 / 32;
  urdf_robot.extrude = 0.1;
  std::ifstream desk6(src("models/robots/desk6.yaml"));
  urdf_robot.robot_yaml = std::string(std::istreambuf_iterator<char>(desk6), {});
  for (const auto& [name, path] : robot_file_assets(src("models/robots/desk6.yaml")))
    urdf_robot.robot_files.push_back({name, read_file_bytes(path)});
  write(out + "/load_urdf_robot_with_files", load(urdf_robot));
  write(out + "/plan_astar", plan({{-2.0, 1.0}}, "astar"));
  write(out + "/plan_c2g_3goals", plan({{-2.0, 1.0}, {2.0, -1.0}, {1.0, 1.0}}, "c2g"));
  write(out + "/plan_rrtconnect", plan({{-2.0, 1.0}}, "rrtconnect"));
  msg::Request timed = plan({{-2.0, 1.0}}, "astar");
  TimingParams t;
  t.enabled = true;
  t.velocity_scaling = 0.5;
  timed.timing(wire::to_wire(t));
  write(out + "/plan_astar_timed", timed);
  msg::Request with_settings = plan({{-2.0, 1.0}}, "rrtconnect");
  msg::Setting simplify;
  simplify.name("simplify");
  simplify.value(0);
  with_settings.settings().push_back(simplify);
  write(out + "/plan_rrtconnect_settings", with_settings);
  msg::Request cmap;
  cmap.kind(msg::RequestKind::KIND_CMAP);
  cmap.workspace_id("preloaded");
  write(out + "/cmap", cmap);
  msg::Request drop;
  drop.kind(msg::RequestKind::KIND_DROP_WORKSPACE);
  drop.workspace_id("preloaded");
  write(out + "/drop", drop);
  return 0;
}
