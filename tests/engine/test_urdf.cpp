// Robots from URDF (issue 18, parts 2-4 as far as done): planar2 and arm3 written as URDFs give their bodies and
// C-maps; random chains' fast C-maps agree with the FCL reference C-map; capsules contain their shapes; every bad
// robot file is refused by name; the classical planners plan verified paths for the shipped URDF arms (re-checked
// by the independent reference).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/cmap/collision_checker.hpp"
#include "c2g/common/status.hpp"
#include "c2g/learning/dataset.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/robot/serial_arm.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "reference_check.hpp"
#include "test_support.hpp"
#include "urdf_robot.hpp"

namespace c2g {
namespace {

void expect_same_bodies(const RobotModel& a, const RobotModel& b, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int k = 0; k < 500; ++k) {
    const Config q = test::random_config(a, rng);
    const auto x = a.bodies(q), y = b.bodies(q);
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_LT((x[i].a - y[i].a).norm(), 1e-12);
      EXPECT_LT((x[i].b - y[i].b).norm(), 1e-12);
      EXPECT_DOUBLE_EQ(x[i].radius, y[i].radius);
    }
    EXPECT_EQ(a.self_or_table_collision(q), b.self_or_table_collision(q));
  }
}

// Cells that differ between two C-maps of one workspace.
std::size_t differing(const CMap& a, const CMap& b) {
  std::size_t d = 0;
  for (std::size_t i = 0; i < a.total(); ++i) d += a.cells[i] != b.cells[i];
  return d;
}

TEST(UrdfRobot, Desk2IsPlanar2CellForCell) {
  auto planar2 = test::shipped_robot("planar2");
  auto desk2 = test::shipped_robot("desk2");
  EXPECT_EQ(desk2->kind(), "serial");
  expect_same_bodies(*planar2, *desk2, 1);
  EXPECT_EQ(planar2->body_joint_prefix(), desk2->body_joint_prefix());
  std::mt19937_64 rng(2);
  DatasetOptions data;
  for (int w = 0; w < 3; ++w) {
    const Workspace ws = random_workspace(*planar2, data, rng);
    const CMap a = CMapTable(*planar2, ws).build(ws), b = CMapTable(*desk2, ws).build(ws);
    EXPECT_EQ(differing(a, b), 0u) << "workspace " << w;
  }
}

// arm3 as a URDF: a column, a yaw joint on top of it, two pitch joints along -y (positive lifts the arm).
std::string arm3_urdf() {
  return R"(<?xml version="1.0"?>
<robot name="arm3">
  <link name="base"><collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.03" length="0.1"/></geometry>
  </collision></link>
  <joint name="yaw" type="revolute"><parent link="base"/><child link="turret"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/><limit lower="-3.14159265" upper="3.14159265" effort="1" velocity="1"/></joint>
  <link name="turret"/>
  <joint name="shoulder" type="revolute"><parent link="turret"/><child link="upper"/><axis xyz="0 -1 0"/>
    <limit lower="-0.35" upper="1.5707963" effort="1" velocity="1"/></joint>
  <link name="upper"><collision><origin xyz="0.125 0 0" rpy="0 1.5707963267948966 0"/>
    <geometry><cylinder radius="0.02" length="0.25"/></geometry></collision></link>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.25 0 0"/>
    <axis xyz="0 -1 0"/><limit lower="-2.6" upper="2.6" effort="1" velocity="1"/></joint>
  <link name="fore"><collision><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
    <geometry><cylinder radius="0.02" length="0.2"/></geometry></collision></link>
</robot>
)";
}

TEST(UrdfRobot, Arm3AsAUrdfIsArm3CellForCell) {
  const std::string dir = test::temp_dir();
  test::write_file(dir + "/arm3.urdf", arm3_urdf());
  test::write_file(dir + "/arm3.yaml",
                   "urdf: arm3.urdf\njoints: [yaw, shoulder, elbow]\ncmap: {cells: [32, 32, 32]}\n"
                   "base: [0.5, 0.5, 0.0]\ntable: {z: 0.0}\n");
  auto arm3 = test::shipped_robot("arm3");
  auto urdf = load_robot(dir + "/arm3.yaml");
  expect_same_bodies(*arm3, *urdf, 3);
  // The column touches the upper arm at every configuration (excluded); the forearm-column pair stays, as arm3's.
  EXPECT_EQ(urdf->self_pairs(), arm3->self_pairs());
  std::mt19937_64 rng(4);
  DatasetOptions data;
  for (int w = 0; w < 2; ++w) {
    const Workspace ws = random_workspace(*arm3, data, rng);
    const CMap a = CMapTable(*arm3, ws).build(ws), b = CMapTable(*urdf, ws).build(ws);
    EXPECT_EQ(differing(a, b), 0u) << "workspace " << w;
  }
}

TEST(UrdfRobot, RandomChainsFastCMapAgreesWithTheReference) {
  const std::string dir = test::temp_dir();
  std::mt19937_64 rng(5);
  DatasetOptions data;
  data.image_side = 64;
  for (int k = 0; k < 6; ++k) {
    const int planned = 2 + k % 2, layout = k % 3;
    const bool table = layout != 0;
    auto robot = load_robot(test::random_chain_robot(rng, dir, planned, k % 2 ? 1 : 2, layout, table));
    const Workspace ws = random_workspace(*robot, data, rng);
    const CollisionChecker checker(robot, ws);
    const CMap fast = CMapTable(*robot, ws).build(ws), reference = build_cmap_reference(*robot, checker);
    std::size_t free_where_colliding = 0;
    for (std::size_t i = 0; i < fast.total(); ++i) free_where_colliding += !fast.cells[i] && reference.cells[i];
    EXPECT_EQ(free_where_colliding, 0u) << "chain " << k;
    EXPECT_LE(static_cast<double>(differing(fast, reference)), 0.001 * static_cast<double>(fast.total()))
        << "chain " << k;
  }
}

// Writes `urdf` as arm.urdf into a fresh folder beside a robot file of `yaml` that points at it, and loads that.
std::shared_ptr<RobotModel> load_urdf_arm(const std::string& urdf, const std::string& yaml) {
  const std::string dir = test::temp_dir();
  test::write_file(dir + "/arm.urdf", urdf);
  test::write_file(dir + "/arm.yaml", "urdf: arm.urdf\n" + yaml);
  return load_robot(dir + "/arm.yaml");
}

// A body of radius zero (a URDF sphere of radius 0: a point) collides wherever it lies in a box; the checker's
// configurations and the FCL reference agree on it.
TEST(UrdfRobot, AZeroRadiusBodyCollidesInsideABox) {
  std::string urdf = arm3_urdf();
  urdf.replace(urdf.find("</robot>"), 8, R"(
  <joint name="probe_mount" type="fixed"><parent link="upper"/><child link="probe"/><origin xyz="0.1 0.06 0"/></joint>
  <link name="probe"><collision><geometry><sphere radius="0"/></geometry></collision></link>
</robot>)");
  auto robot = load_urdf_arm(urdf,
                             "tip_link: fore\njoints: [yaw, shoulder, elbow]\ncmap: {cells: [32, 32, 32]}\n"
                             "base: [0.5, 0.5, 0.0]\ntable: {z: 0.0}\n");
  const Config q = (Eigen::VectorXd(3) << 0.0, 0.5, 0.0).finished();
  const auto bodies = robot->bodies(q);
  ASSERT_EQ(bodies.size(), 4u);  // column, upper, probe, fore
  ASSERT_EQ(bodies[2].radius, 0.0);
  Workspace ws;
  ws.origin = Eigen::Vector3d(0, 0, 0);
  ws.voxel = Eigen::Vector3d::Constant(0.01);
  ws.size = Eigen::Vector3i(100, 100, 50);
  ws.occupied.assign(100 * 100 * 50, 0);
  const Eigen::Vector3i c = ((bodies[2].a - ws.origin).array() / ws.voxel.array()).floor().cast<int>();
  ws.occupied[ws.index(c.x(), c.y(), c.z())] = 1;
  EXPECT_TRUE(test::ReferenceCheck(robot, ws).in_collision(q));
  EXPECT_TRUE(CollisionChecker(robot, ws).in_collision(q));
  ws.occupied.assign(100 * 100 * 50, 0);
  EXPECT_FALSE(CollisionChecker(robot, ws).in_collision(q));
}

// Links that branch off the chain are checked with the chain link they hang from: a camera on arm3's upper arm
// (fixed joint) and a finger beside the tool frame (revolute, held by `fixed:`), against hand-computed poses; an
// obstacle that only the camera touches makes the configuration collide; a mimic of a planned joint is refused.
TEST(UrdfRobot, LinksThatBranchOffTheChainAreChecked) {
  std::string urdf = arm3_urdf();
  const std::string branches = R"(
  <joint name="camera_mount" type="fixed"><parent link="upper"/><child link="camera"/><origin xyz="0.1 0.06 0"/></joint>
  <link name="camera"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="tool_joint" type="fixed"><parent link="fore"/><child link="tool"/><origin xyz="0.2 0 0"/></joint>
  <link name="tool"/>
  <joint name="finger_joint" type="revolute"><parent link="fore"/><child link="finger"/><origin xyz="0.2 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="finger"><collision><origin xyz="0.03 0 0" rpy="0 1.5707963267948966 0"/>
    <geometry><cylinder radius="0.01" length="0.06"/></geometry></collision></link>
</robot>)";
  urdf.replace(urdf.find("</robot>"), 8, branches);
  auto robot = load_urdf_arm(urdf,
                             "tip_link: tool\njoints: [yaw, shoulder, elbow]\nfixed: {finger_joint: 0.5}\n"
                             "cmap: {cells: [32, 32, 32]}\nbase: [0.5, 0.5, 0.0]\ntable: {z: 0.0}\n");
  const std::string dir = test::temp_dir();
  std::mt19937_64 rng(4);
  for (int k = 0; k < 200; ++k) {
    const Config q = test::random_config(*robot, rng);
    const auto bodies = robot->bodies(q);
    ASSERT_EQ(bodies.size(), 5u);  // column, upper, camera, fore, finger
    // Hand-computed: yaw q0 about z at (0.5, 0.5, 0.1); pitch q1 about -y; the upper arm's frame R = Rz(q0) Ry(-q1).
    const Eigen::Matrix3d r1 =
        (Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-q[1], Eigen::Vector3d::UnitY()))
            .toRotationMatrix();
    const Eigen::Vector3d shoulder(0.5, 0.5, 0.1);
    const Eigen::Vector3d camera = shoulder + r1 * Eigen::Vector3d(0.1, 0.06, 0);
    EXPECT_LT((bodies[2].a - camera).norm(), 1e-9);
    EXPECT_LT((bodies[2].b - camera).norm(), 1e-9);
    EXPECT_DOUBLE_EQ(bodies[2].radius, 0.03);
    const Eigen::Matrix3d r2 = r1 * Eigen::AngleAxisd(-q[2], Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d wrist = shoulder + r1 * Eigen::Vector3d(0.25, 0, 0) + r2 * Eigen::Vector3d(0.2, 0, 0);
    const Eigen::Matrix3d rf = r2 * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_LT((bodies[4].a - wrist).norm(), 1e-9);
    EXPECT_LT((bodies[4].b - (wrist + rf * Eigen::Vector3d(0.06, 0, 0))).norm(), 1e-9);
  }
  // A small box where only the camera is, at q = (0, 0.5, 0): colliding with the branch, free without it.
  const Config q = (Eigen::VectorXd(3) << 0.0, 0.5, 0.0).finished();
  const Eigen::Vector3d cam = robot->bodies(q)[2].a;
  Workspace ws;
  ws.origin = Eigen::Vector3d(0, 0, 0);
  ws.voxel = Eigen::Vector3d::Constant(0.01);
  ws.size = Eigen::Vector3i(100, 100, 50);
  ws.occupied.assign(100 * 100 * 50, 0);
  const Eigen::Vector3i c = ((cam - ws.origin).array() / ws.voxel.array()).floor().cast<int>();
  ws.occupied[ws.index(c.x(), c.y(), c.z())] = 1;
  EXPECT_TRUE(CollisionChecker(robot, ws).in_collision(q));
  std::string plain = arm3_urdf();
  test::write_file(dir + "/plain.urdf", plain);
  test::write_file(dir + "/plain.yaml",
                   "urdf: plain.urdf\njoints: [yaw, shoulder, elbow]\ncmap: {cells: [32, 32, 32]}\n"
                   "base: [0.5, 0.5, 0.0]\ntable: {z: 0.0}\n");
  EXPECT_FALSE(CollisionChecker(load_robot(dir + "/plain.yaml"), ws).in_collision(q));
  // A finger that mimics a planned joint would move with it: refused by name, with a `fixed:` value for it or not.
  {
    std::string m = urdf;
    m.replace(m.find("<axis xyz=\"0 0 1\"/><limit lower=\"-1\""), 0, "<mimic joint=\"elbow\"/>");
    test::write_file(dir + "/fixed_mimic.urdf", m);
    test::write_file(
        dir + "/fixed_mimic.yaml",
        "urdf: fixed_mimic.urdf\ntip_link: tool\njoints: [yaw, shoulder, elbow]\nfixed: {finger_joint: 0.2}\n"
        "cmap: {cells: [32, 32, 32]}\n");
    EXPECT_THROW(load_robot(dir + "/fixed_mimic.yaml"), InputError);
  }
  std::string mimic = urdf;
  mimic.replace(mimic.find("<axis xyz=\"0 0 1\"/><limit lower=\"-1\""), 0, "<mimic joint=\"elbow\"/>");
  test::write_file(dir + "/arm.urdf", mimic);
  test::write_file(dir + "/mimic.yaml",
                   "urdf: arm.urdf\ntip_link: tool\njoints: [yaw, shoulder, elbow]\ncmap: {cells: [32, 32, 32]}\n");
  try {
    load_robot(dir + "/mimic.yaml");
    FAIL() << "a mimic of a planned joint was held fixed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mimics planned joint 'elbow'"), std::string::npos) << e.what();
  }
}

// What a client sends a server with a robot file: the URDF and its meshes by their paths from the robot file's folder;
// a mesh outside the robot file's folder is refused (a server gets that folder's files only), and a robot read with a
// files root reads nothing outside it.
TEST(UrdfRobot, RobotFileAssetsAndTheFilesRoot) {
  const std::string desk6 = test::source_path("models/robots/desk6.yaml");
  const auto assets = robot_file_assets(desk6);
  ASSERT_EQ(assets.size(), 2u);
  EXPECT_EQ(assets[0].first, "robots/desk6.urdf");
  EXPECT_EQ(assets[1].first, "robots/meshes/forearm.stl");
  EXPECT_TRUE(robot_file_assets(test::source_path("models/robots/planar2.yaml")).empty());
  const std::string dir = test::temp_dir();
  std::filesystem::create_directories(dir + "/inner");
  test::write_file(dir + "/inner/arm.urdf", arm3_urdf());
  test::write_file(dir + "/inner/arm.yaml",
                   "urdf: arm.urdf\njoints: [yaw, shoulder, elbow]\ncmap: {cells: [8, 8, 8]}\n");
  EXPECT_NO_THROW(parse_robot_yaml("urdf: arm.urdf\njoints: [yaw, shoulder, elbow]\ncmap: {cells: [8, 8, 8]}\n",
                                   dir + "/inner/arm.yaml", dir + "/inner"));
  try {
    parse_robot_yaml("urdf: ../x/arm.urdf\njoints: [yaw, shoulder, elbow]\ncmap: {cells: [8, 8, 8]}\n",
                     dir + "/inner/arm.yaml", dir + "/inner/x");
    FAIL() << "a URDF outside the files root was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the files sent"), std::string::npos) << e.what();
  }
  // A mesh that leads out of the files root, by a relative path or file://, is refused before it is read.
  test::write_file(dir + "/forearm.stl", "solid x\nendsolid x\n");
  std::string mesh = arm3_urdf();
  mesh.replace(mesh.find("<cylinder radius=\"0.02\" length=\"0.2\"/>"), 38, "<mesh filename=\"../forearm.stl\"/>");
  test::write_file(dir + "/inner/arm.urdf", mesh);
  for (const std::string& uri : {std::string("../forearm.stl"), "file://" + dir + "/forearm.stl"}) {
    std::string m = mesh;
    m.replace(m.find("../forearm.stl"), 14, uri);
    test::write_file(dir + "/inner/arm.urdf", m);
    try {
      parse_robot_yaml("urdf: arm.urdf\njoints: [yaw, shoulder, elbow]\ncmap: {cells: [8, 8, 8]}\n",
                       dir + "/inner/arm.yaml", dir + "/inner");
      FAIL() << "a mesh outside the files root was read: " << uri;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("outside the files sent"), std::string::npos) << e.what();
    }
  }
  test::write_file(dir + "/inner/arm.urdf", mesh);
  try {
    robot_file_assets(dir + "/inner/arm.yaml");
    FAIL() << "a mesh outside the robot file's folder was listed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the robot file's folder"), std::string::npos) << e.what();
  }
}

// A joint whose parent is its own child (urdfdom accepts it) makes a loop: refused by name, not walked forever.
TEST(UrdfRobot, ALoopOfParentsIsRefused) {
  const std::string dir = test::temp_dir();
  std::string urdf = arm3_urdf();
  urdf.replace(urdf.find("<parent link=\"upper\"/>"), 22, "<parent link=\"fore\"/>");
  test::write_file(dir + "/loop.urdf", urdf);
  test::write_file(dir + "/loop.yaml",
                   "urdf: loop.urdf\ntip_link: fore\njoints: [yaw, shoulder, elbow]\n"
                   "cmap: {cells: [8, 8, 8]}\n");
  EXPECT_THROW(load_robot(dir + "/loop.yaml"), InputError);
}

// A loop with a broken joint after it: urdfdom fails on the broken joint after it has linked the loop, and loses that
// model in its shared_ptr cycles (a fuzzed upload leaked so). The joints are checked before urdfdom reads them: the
// loop is named, and urdfdom never builds it.
TEST(UrdfRobot, ALoopBeforeABrokenJointIsNamedBeforeUrdfdomReadsIt) {
  const std::string dir = test::temp_dir();
  test::write_file(dir + "/bad.urdf",
                   "<robot name='bad'><link name='a'/><link name='b'/><link name='c'/>"
                   "<joint name='j1' type='fixed'><parent link='a'/><child link='b'/></joint>"
                   "<joint name='j2' type='fixed'><parent link='b'/><child link='a'/></joint>"
                   "<joint name='j3' type='fixed'><parent link='b'/><child link='c'/></joint>"
                   "<joint name='j4' type='fixed'><parent link='c'/></joint></robot>");
  test::write_file(dir + "/bad.yaml", "urdf: bad.urdf\njoints: [j1]\ncmap: {cells: [8]}\n");
  try {
    load_robot(dir + "/bad.yaml");
    FAIL() << "a URDF with a loop of parents was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no parent or child link"), std::string::npos) << e.what();
  }
  // Without the broken joint, the loop itself is named.
  test::write_file(dir + "/loop.urdf",
                   "<robot name='loop'><link name='a'/><link name='b'/>"
                   "<joint name='j1' type='fixed'><parent link='a'/><child link='b'/></joint>"
                   "<joint name='j2' type='fixed'><parent link='b'/><child link='a'/></joint></robot>");
  test::write_file(dir + "/loop.yaml", "urdf: loop.urdf\njoints: [j1]\ncmap: {cells: [8]}\n");
  try {
    load_robot(dir + "/loop.yaml");
    FAIL() << "a URDF with a loop of parents was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the links' parents form a loop"), std::string::npos) << e.what();
  }
}

TEST(UrdfRobot, CapsulesContainTheirShapes) {
  std::mt19937_64 rng(6);
  std::normal_distribution<double> g(0, 1);
  for (int k = 0; k < 50; ++k) {
    std::vector<Eigen::Vector3d> pts;
    const Eigen::Vector3d scale(0.3 * std::abs(g(rng)), 0.1 * std::abs(g(rng)), 0.05 * std::abs(g(rng)));
    for (int i = 0; i < 200; ++i) pts.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).cwiseProduct(scale));
    const Capsule c = capsule_around(pts);
    for (const auto& p : pts) {
      const Eigen::Vector3d d = c.b - c.a;
      const double t = d.squaredNorm() > 0 ? std::clamp((p - c.a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      EXPECT_LE((p - (c.a + t * d)).norm(), c.radius);
    }
  }
  // desk6's forearm mesh: a hexagonal prism along x from 0 to 0.2 m, corners 20 mm from the axis.
  auto desk6 = test::shipped_robot("desk6");
  const auto& d = static_cast<const SerialArm&>(*desk6).description();
  const auto fore = std::find_if(d.bodies.begin(), d.bodies.end(), [](const auto& b) { return b.link == "forearm"; });
  ASSERT_NE(fore, d.bodies.end());
  for (int s = 0; s < 6; ++s)
    for (double x : {0.0, 0.2}) {
      const Eigen::Vector3d p(x, 0.02 * std::cos(M_PI * s / 3), 0.02 * std::sin(M_PI * s / 3));
      const Eigen::Vector3d ab = fore->b - fore->a;
      const double t = std::clamp((p - fore->a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      EXPECT_LE((p - (fore->a + t * ab)).norm(), fore->radius + 1e-6);  // the STL stores floats
    }
}

// Each bad robot file is refused with a message naming the element.
TEST(UrdfRobot, BadRobotFilesAreRefusedByName) {
  const std::string dir = test::temp_dir();
  test::write_file(dir + "/arm.urdf", arm3_urdf());
  const std::string ok = "urdf: arm.urdf\ncmap: {cells: [8, 8, 8]}\n";
  struct Case {
    std::string yaml, urdf, expect;
  };
  const std::string prismatic =
      std::string(arm3_urdf())
          .replace(arm3_urdf().find("type=\"revolute\"><parent link=\"upper\""), 15, "type=\"prismatic\"");
  const std::string continuous =
      std::string(arm3_urdf())
          .replace(arm3_urdf().find("type=\"revolute\"><parent link=\"upper\""), 15, "type=\"continuous\"");
  std::string mimic = arm3_urdf();
  mimic.replace(mimic.find("<axis xyz=\"0 -1 0\"/><limit lower=\"-2.6\""), 0, "<mimic joint=\"shoulder\"/>");
  std::string mesh = arm3_urdf();
  mesh.replace(mesh.find("<cylinder radius=\"0.02\" length=\"0.2\"/>"), 38, "<mesh filename=\"missing.stl\"/>");
  std::string huge = arm3_urdf();
  huge.replace(huge.find("xyz=\"0.25 0 0\""), 14, "xyz=\"2e7 0 0\"");
  const std::vector<Case> cases = {
      {ok + "joints: [yaw, shoulder, elbow]\nbase_link: nowhere\n", "", "nowhere"},
      {ok + "joints: [yaw, shoulder, elbow]\nbase_link: fore\ntip_link: base\n", "", "no chain"},
      {ok + "joints: [yaw, shoulder, wrist]\n", "", "wrist"},
      {ok + "joints: [yaw, shoulder, yaw]\n", "", "listed twice"},
      {ok + "joints: [yaw]\n", "", "2 or 3"},
      {ok + "joints: [yaw, shoulder, elbow, yaw]\n", "", "2 or 3"},
      {ok + "joints: [yaw, shoulder, elbow]\n", prismatic, "elbow"},
      {ok + "joints: [yaw, shoulder, elbow]\n", continuous, "limits.elbow"},
      {ok + "joints: [yaw, shoulder, elbow]\n", mimic, "mimic"},
      {ok + "joints: [yaw, shoulder, elbow]\n", mesh, "missing.stl"},
      {ok + "joints: [yaw, shoulder, elbow]\n", huge, "1e6"},
      {ok + "joints: [yaw, shoulder, elbow]\n", "<robot name='x'><joint name='a'/></robot>", "not a URDF"},
      {ok + "joints: [yaw, shoulder, elbow]\nlimits: {elbow: [-4, 1]}\n", "", "limits.elbow"},
      {ok + "joints: [yaw, shoulder, elbow]\nfixed: {nothing: 1}\n", "", "fixed.nothing"},
      {ok + "joints: [yaw, shoulder, elbow]\nbase: [0, .nan, 0]\n", "", "base[1]"},
      {ok + "joints: [yaw, shoulder, elbow]\ndisable_collisions: [[base, ghost]]\n", "", "ghost"},
      {"urdf: /dev/zero\ncmap: {cells: [8, 8, 8]}\njoints: [yaw, shoulder, elbow]\n", "", "not a readable file"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string stem = dir + "/bad" + std::to_string(k++);
    std::string yaml = c.yaml;
    if (!c.urdf.empty()) {
      test::write_file(stem + ".urdf", c.urdf);
      yaml.replace(0, std::string("urdf: arm.urdf").size(), "urdf: " + stem + ".urdf");
    }
    test::write_file(stem + ".yaml", yaml);
    try {
      load_robot(stem + ".yaml");
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
      if (std::getenv("C2G_SHOW")) std::printf("%s\n", e.what());
    }
  }
}

TEST(UrdfRobot, ClassicalPlannersPlanVerifiedPathsForTheShippedUrdfArms) {
  for (const char* name : {"desk2", "desk6"}) {
    auto robot = test::shipped_robot(name);
    std::mt19937_64 rng(7);
    DatasetOptions data;
    data.image_side = 96;
    auto scene =
        std::make_shared<PlanningScene>(robot, random_workspace(*robot, data, rng), std::make_shared<CMapTables>());
    const test::ReferenceCheck reference(robot, scene->workspace());
    int ok = 0;
    for (int k = 0; k < 3; ++k) {
      const Config s = test::random_free_config(*scene, rng), g = test::random_free_config(*scene, rng, s);
      for (const char* planner : {"dijkstra", "astar", "astar-lazy", "rrt", "rrtconnect"}) {
        PlanRequest req;
        req.start = s;
        req.goal = g;
        req.planner = planner;
        req.options.timeout_s = 10;
        const PlanResult r = scene->plan(req);
        ASSERT_TRUE(r.status == Status::kOk || r.status == Status::kTimeout)
            << name << ' ' << planner << ": " << r.message;
        if (r.status != Status::kOk) continue;
        ++ok;
        EXPECT_TRUE(r.verified);
        EXPECT_TRUE(reference.path_free(r.trajectory)) << name << ' ' << planner;
      }
    }
    EXPECT_GE(ok, 13) << name;
  }
}

// `collides_throughout` (the `unreachable` proof) on random URDF chains, self-collision pairs and the table
// included: every claimed cell collides at its corners and at random points inside (the FCL reference).
TEST(UrdfRobot, CollidesThroughoutOnlyWhereTheReferenceCollidesEverywhere) {
  const std::string dir = test::temp_dir();
  std::mt19937_64 rng(8);
  DatasetOptions data;
  data.image_side = 64;
  int proven = 0, by_pairs = 0;
  for (int k = 0; k < 6; ++k) {
    auto robot = load_robot(test::random_chain_robot(rng, dir, 2 + k % 2, 2, k % 3, k % 3 != 0));
    const Workspace ws = random_workspace(*robot, data, rng);
    const CollisionChecker checker(robot, ws);
    proven += test::expect_proofs_hold(checker, test::ReferenceCheck(robot, ws), rng, 300, 10, &by_pairs);
  }
  EXPECT_GT(proven, 50);
  EXPECT_GT(by_pairs, 5);  // the table and self-collision pairs take part in the proofs
}

}  // namespace
}  // namespace c2g
