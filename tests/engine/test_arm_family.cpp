// The arm family of the joint-count models (arm_family.hpp): the same seed writes the same files; each drawn arm,
// read back through the URDF loader, has the drawn link lengths, radii, limits and joint count; the held-out ranges
// hold the training ranges; drawn arms' fast C-maps agree with the FCL reference; a robot file without a model of
// its own gets the model of its joint count.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/cmap/collision_checker.hpp"
#include "c2g/common/status.hpp"
#include "c2g/learning/dataset.hpp"
#include "c2g/robot/arm_family.hpp"
#include "c2g/robot/robot_files.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The drawn parameters of arm `name` from arms.csv.
std::map<std::string, double> csv_params(const std::string& dir, const std::string& name) {
  std::ifstream in(dir + "/arms.csv");
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> keys;
  std::stringstream hs(header);
  for (std::string k; std::getline(hs, k, ',');) keys.push_back(k);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::vector<std::string> v;
    for (std::string x; std::getline(ls, x, ',');) v.push_back(x);
    if (v.empty() || v[0] != name) continue;
    std::map<std::string, double> out;
    for (std::size_t i = 1; i < v.size() && i < keys.size(); ++i) out[keys[i]] = std::stod(v[i]);
    return out;
  }
  return {};
}

TEST(ArmFamily, SameSeedSameArmsOtherSeedOtherArms) {
  const std::string a = test::temp_dir() + "/a", b = test::temp_dir() + "/b", c = test::temp_dir() + "/c";
  const auto fa = write_arms(arm_family(3, false), 5, 4, a);
  const auto fb = write_arms(arm_family(3, false), 5, 4, b);
  const auto fc = write_arms(arm_family(3, false), 6, 4, c);
  ASSERT_EQ(fa.size(), 4u);
  for (std::size_t i = 0; i < fa.size(); ++i) {
    EXPECT_EQ(read(fa[i]), read(fb[i]));
    EXPECT_NE(read(fa[i]), read(fc[i]));
  }
  EXPECT_THROW(arm_family(4, false), InputError);
}

TEST(ArmFamily, DrawnArmsLoadWithTheDrawnGeometry) {
  for (int joints : {2, 3}) {
    for (bool held_out : {false, true}) {
      const std::string dir = test::temp_dir() + "/arms" + std::to_string(joints) + (held_out ? "h" : "t");
      const auto files = write_arms(arm_family(joints, held_out), 11, 12, dir);
      int wrists = 0;
      for (const auto& f : files) {
        const std::string name = std::filesystem::path(f).stem().string();
        const auto p = csv_params(dir, name);
        auto robot = load_robot(f);
        ASSERT_EQ(robot->dof(), joints) << f;
        EXPECT_EQ(robot->cmap_cells(), std::vector<int>(static_cast<std::size_t>(joints), joints == 2 ? 64 : 32));
        EXPECT_EQ(robot->has_table(), joints == 3);
        for (const auto& l : robot->limits()) {
          EXPECT_LT(l.min, 0) << f;
          EXPECT_GT(l.max, 0) << f;
          EXPECT_LE(l.max - l.min, 2 * M_PI + 1e-9) << f;
        }
        // At q = 0 the links lie along x: the capsules' lengths and radii are the drawn ones.
        const auto bodies = robot->bodies(Config::Zero(joints));
        const std::size_t first = joints == 3 ? 1 : 0;  // the column comes first on a 3-joint arm
        ASSERT_GE(bodies.size(), first + 2) << f;
        EXPECT_NEAR((bodies[first].b - bodies[first].a).norm(), std::hypot(p.at("l1"), p.at("offset")), 1e-5) << f;
        EXPECT_NEAR((bodies[first + 1].b - bodies[first + 1].a).norm(), p.at("l2"), 1e-5) << f;
        EXPECT_NEAR(bodies[first].radius, p.at("r1"), 1e-6) << f;
        EXPECT_NEAR(bodies[first + 1].radius, p.at("r2"), 1e-6) << f;
        EXPECT_EQ(bodies.size(), first + 2 + (p.at("wrist") > 0 ? 1 : 0)) << f;
        wrists += p.at("wrist") > 0;
        // The links' axes stay within reach_max (and the elbow offset) of the shoulder (so nearly all of the arm is in
        // the 1 m workspace).
        const ArmFamily fam = arm_family(joints, held_out);
        for (std::size_t i = first; i < bodies.size(); ++i)
          for (const Eigen::Vector3d& e : {bodies[i].a, bodies[i].b})
            EXPECT_LE((e - bodies[first].a).norm(), fam.reach_max + std::abs(p.at("offset")) + 1e-5) << f;
      }
      EXPECT_GT(wrists, 0) << "no drawn arm had a wrist on a fixed joint";
      EXPECT_LT(wrists, 12) << "every drawn arm had a wrist";
    }
  }
}

TEST(ArmFamily, HeldOutRangesHoldTheTrainingRanges) {
  for (int joints : {2, 3}) {
    const ArmFamily t = arm_family(joints, false), h = arm_family(joints, true);
    EXPECT_LT(h.length_lo, t.length_lo);
    EXPECT_GT(h.length_hi, t.length_hi);
    EXPECT_LT(h.length2_lo, t.length2_lo);
    EXPECT_GT(h.length2_hi, t.length2_hi);
    EXPECT_LT(h.radius_lo, t.radius_lo);
    EXPECT_GT(h.radius_hi, t.radius_hi);
    EXPECT_GT(h.offset_max, t.offset_max);
    EXPECT_LT(h.range_lo, t.range_lo);
    EXPECT_GT(h.wrist_max, t.wrist_max);
    if (joints == 3) {
      EXPECT_GT(h.tilt_max, t.tilt_max);
      EXPECT_LT(h.column_lo, t.column_lo);
      EXPECT_GT(h.column_hi, t.column_hi);
      EXPECT_LT(h.shoulder_min_lo, t.shoulder_min_lo);
      EXPECT_GT(h.shoulder_max_hi, t.shoulder_max_hi);
      EXPECT_LT(h.elbow_lo, t.elbow_lo);
      EXPECT_GT(h.elbow_hi, t.elbow_hi);
    }
  }
}

// The training data's C-maps come from the fast builder: for drawn arms (tilted axes, wrists, offsets) it must never
// call a cell free that the FCL reference finds colliding.
TEST(ArmFamily, FastCMapOfDrawnArmsAgreesWithTheReference) {
  DatasetOptions data;
  data.image_side = 64;
  std::mt19937_64 rng(3);
  for (int joints : {2, 3}) {
    const std::string dir = test::temp_dir() + "/ref" + std::to_string(joints);
    for (const auto& f : write_arms(arm_family(joints, true), 21, 2, dir)) {
      auto robot = load_robot(f);
      const Workspace ws = random_workspace(*robot, data, rng);
      const CollisionChecker checker(robot, ws);
      const CMap fast = CMapTable(*robot, ws).build(ws), reference = build_cmap_reference(*robot, checker);
      std::size_t free_where_colliding = 0, differ = 0;
      for (std::size_t i = 0; i < fast.total(); ++i) {
        free_where_colliding += !fast.cells[i] && reference.cells[i];
        differ += fast.cells[i] != reference.cells[i];
      }
      EXPECT_EQ(free_where_colliding, 0u) << f;
      EXPECT_LE(static_cast<double>(differ), 0.002 * static_cast<double>(fast.total())) << f;
    }
  }
}

// A robot file without `model:` and without a model folder of its name gets joints-N of its models folder; its own
// folder wins.
TEST(ArmFamily, ARobotFileWithoutAModelGetsTheModelOfItsJointCount) {
  const std::string root = test::temp_dir() + "/models";
  const auto files = write_arms(arm_family(2, true), 3, 1, root + "/robots");
  std::filesystem::create_directories(root + "/joints-2");
  test::write_file(root + "/joints-2/model.yaml", "format: c2g-hof-1\ncells: [64, 64]\n");
  EXPECT_EQ(default_model_dir(files[0]), std::filesystem::path(root + "/joints-2").lexically_normal().string());
  // Other C-map cells than the model's: no default model (astar and the others still plan).
  std::string text = read(files[0]);
  text.replace(text.find("[64, 64]"), 8, "[32, 32]");
  test::write_file(root + "/robots/coarse.yaml", text);
  EXPECT_EQ(default_model_dir(root + "/robots/coarse.yaml"), "");
  std::filesystem::create_directories(root + "/arm-000");
  test::write_file(root + "/arm-000/model.yaml", "format: c2g-hof-1\n");
  EXPECT_EQ(default_model_dir(files[0]), std::filesystem::path(root + "/arm-000").lexically_normal().string());
  EXPECT_EQ(joint_count_model_dir(root, 3), "");
  // The shipped tree: a drawn 3-joint arm anywhere finds models/joints-3 through the search path.
  const auto elsewhere = write_arms(arm_family(3, true), 3, 1, test::temp_dir() + "/loose");
  EXPECT_EQ(default_model_dir(elsewhere[0]),
            std::filesystem::path(test::source_path("models/joints-3")).lexically_normal().string());
}

}  // namespace
}  // namespace c2g
