// Kinematics against hand-computed poses, and robot-file validation.
#include <gtest/gtest.h>

#include <cmath>

#include "c2g/common/status.hpp"
#include "c2g/robot/robot_model.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

void expect_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  EXPECT_NEAR((a - b).norm(), 0.0, 1e-9) << a.transpose() << " vs " << b.transpose();
}

TEST(PlanarArm, ForwardKinematicsMatchesHandComputedPoses) {
  auto robot = test::shipped_robot("planar2");
  ASSERT_EQ(robot->dof(), 2);
  auto b = robot->bodies(Config::Zero(2));
  ASSERT_EQ(b.size(), 2u);
  expect_near(b[0].a, {0.5, 0.5, 0});
  expect_near(b[0].b, {0.75, 0.5, 0});
  expect_near(b[1].b, {0.95, 0.5, 0});
  // q0 = 90 deg, q1 = -90 deg: link 1 points up, link 2 points along +x again.
  b = robot->bodies((Config(2) << M_PI / 2, -M_PI / 2).finished());
  expect_near(b[0].b, {0.5, 0.75, 0});
  expect_near(b[1].b, {0.7, 0.75, 0});
  EXPECT_DOUBLE_EQ(b[1].radius, 0.015);
}

TEST(Arm3, ForwardKinematicsMatchesHandComputedPoses) {
  auto robot = test::shipped_robot("arm3");
  ASSERT_EQ(robot->dof(), 3);
  auto b = robot->bodies(Config::Zero(3));
  ASSERT_EQ(b.size(), 3u);
  expect_near(b[0].a, {0.5, 0.5, 0.0});   // column from the base
  expect_near(b[0].b, {0.5, 0.5, 0.1});   // to the shoulder
  expect_near(b[1].b, {0.75, 0.5, 0.1});  // link 1 horizontal along +x
  expect_near(b[2].b, {0.95, 0.5, 0.1});
  // Yaw 90 deg, link 1 straight up, link 2 horizontal (pitch q1 + q2 = 0) along +y.
  b = robot->bodies((Config(3) << M_PI / 2, M_PI / 2, -M_PI / 2).finished());
  expect_near(b[1].b, {0.5, 0.5, 0.35});
  expect_near(b[2].b, {0.5, 0.7, 0.35});
}

TEST(Arm3, TableAndSelfCollision) {
  auto robot = test::shipped_robot("arm3");
  EXPECT_FALSE(robot->self_or_table_collision(Config::Zero(3)));
  // Link 1 pitched down 0.35 rad: the elbow is 0.1 - 0.25 sin(0.35) = 0.014 m up, less than the 0.02 m radius.
  EXPECT_TRUE(robot->self_or_table_collision((Config(3) << 0, -0.35, 0).finished()));
  // With the shipped sizes link 2 (0.2 m + radii 0.05 m) cannot reach back to the column from an elbow 0.25 m
  // from the shoulder; an arm with a 0.3 m link 2 folded straight down (q1 = pi/2, q2 = pi) ends 0.05 m above the
  // table, inside the column's top: self-collision, not table collision.
  const auto robot_longer = parse_robot_yaml(
      "kind: arm3\nbase: [0.5, 0.5, 0.0]\ncolumn: {length: 0.1, radius: 0.03}\nlinks:\n  - {length: 0.25, radius: "
      "0.02}\n"
      "  - {length: 0.3, radius: 0.02}\njoints:\n  - {min: -3.1416, max: 3.1416}\n  - {min: -3.1416, max: 3.1416}\n"
      "  - {min: -3.1416, max: 3.1416}\ncmap: {cells: [32, 32, 32]}\ntable: {z: 0.0}\n",
      "longer arm3");
  const RobotModel& longer = *robot_longer;
  const Config folded = (Config(3) << 0, M_PI / 2, M_PI).finished();
  const auto b = longer.bodies(folded);
  EXPECT_NEAR(b[2].b.z(), 0.05, 1e-9);
  EXPECT_TRUE(longer.self_or_table_collision(folded));
  EXPECT_FALSE(longer.self_or_table_collision((Config(3) << 0, M_PI / 2, 0).finished()));
}

TEST(RobotModel, WithinLimitsRejectsNanWrongCountAndOutside) {
  auto robot = test::shipped_robot("planar2");
  EXPECT_TRUE(robot->within_limits((Config(2) << 0.1, -0.2).finished()));
  EXPECT_FALSE(robot->within_limits((Config(2) << NAN, 0).finished()));
  EXPECT_FALSE(robot->within_limits((Config(3) << 0, 0, 0).finished()));
  EXPECT_FALSE(robot->within_limits((Config(2) << 3.2, 0).finished()));
}

const char* kGoodPlanar = R"(
kind: planar
base: [0.5, 0.5]
links:
  - {length: 0.25, radius: 0.015}
  - {length: 0.20, radius: 0.015}
joints:
  - {min: -3.0, max: 3.0}
  - {min: -3.0, max: 3.0}
cmap: {cells: [64, 64]}
)";

std::string error_of(const std::string& yaml) {
  try {
    parse_robot_yaml(yaml, "robot.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

TEST(RobotLoader, AcceptsAValidFile) { EXPECT_EQ(error_of(kGoodPlanar), ""); }

TEST(RobotLoader, ErrorsNameTheKey) {
  EXPECT_NE(error_of(replace(kGoodPlanar, "base: [0.5, 0.5]\n", "")).find("'base'"), std::string::npos);
  EXPECT_NE(error_of(replace(kGoodPlanar, "length: 0.25", "length: -0.25")).find("links[0].length"), std::string::npos);
  EXPECT_NE(error_of(replace(kGoodPlanar, "{min: -3.0, max: 3.0}\n  - {min", "{min: 3.0, max: 3.0}\n  - {min"))
                .find("joints[0]"),
            std::string::npos);
  EXPECT_NE(error_of(replace(kGoodPlanar, "cells: [64, 64]", "cells: [64]")).find("cmap.cells"), std::string::npos);
  EXPECT_NE(error_of(replace(kGoodPlanar, "kind: planar", "kind: hexapod")).find("'kind'"), std::string::npos);
  EXPECT_NE(error_of(replace(kGoodPlanar, "base: [0.5, 0.5]", "base: [8e180, 0.5]")).find("base[0]"),
            std::string::npos);
  EXPECT_NE(error_of("{{{ not yaml").find("robot.yaml"), std::string::npos);
  EXPECT_THROW(load_robot("/nonexistent/robot.yaml"), InputError);
}

}  // namespace
}  // namespace c2g
