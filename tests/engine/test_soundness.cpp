// Soundness of "free" for any geometry a user may bring (issue 18, part 1), each against a check that shares no code
// with the one under test:
// - lever arms: no point of a body's axis moves faster, per radian of a joint, than the robot's bound (finite
//   differences of forward kinematics over random configurations, shipped and randomly drawn robots);
// - the distance field is a lower bound at every voxel centre (brute force in double, no tolerance), and its signed
//   bound an upper bound;
// - the exact segment-to-box distance of the near-contact steps against dense sampling of the segment;
// - thin arms (0.5 mm radius) against one-voxel obstacles: the checker never calls a segment free where the
//   reference (FCL alone, states far closer than the obstacles are thick) finds a collision.
#include <gtest/gtest.h>

#include <iomanip>
#include <random>
#include <sstream>

#include "c2g/cmap/collision_checker.hpp"
#include "c2g/cmap/distance_field.hpp"
#include "c2g/cmap/segment_box.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "reference_check.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

std::shared_ptr<RobotModel> planar(double l0, double l1, double radius, double bx = 0.5, double by = 0.5) {
  std::ostringstream y;
  y.precision(17);
  y << "kind: planar\nbase: [" << bx << ", " << by << "]\nlinks:\n  - {length: " << l0 << ", radius: " << radius
    << "}\n  - {length: " << l1 << ", radius: " << radius
    << "}\njoints:\n  - {min: -3.14159265, max: 3.14159265}\n  - {min: -3.14159265, max: 3.14159265}\n"
       "cmap: {cells: [64, 64]}\n";
  return parse_robot_yaml(y.str(), "planar test robot");
}

std::shared_ptr<RobotModel> arm3(double column, double l1, double l2, double radius) {
  std::ostringstream y;
  y.precision(17);
  y << "kind: arm3\nbase: [0.5, 0.5, 0.0]\ncolumn: {length: " << column << ", radius: " << radius
    << "}\nlinks:\n  - {length: " << l1 << ", radius: " << radius << "}\n  - {length: " << l2 << ", radius: " << radius
    << "}\njoints:\n  - {min: -3.14159265, max: 3.14159265}\n  - {min: -0.35, max: 1.5707963}\n"
       "  - {min: -2.6, max: 2.6}\ncmap: {cells: [32, 32, 32]}\ntable: {z: 0.0}\n";
  return parse_robot_yaml(y.str(), "arm3 test robot");
}

Config random_config(const RobotModel& robot, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(0, 1);
  Config q(robot.dof());
  for (int j = 0; j < q.size(); ++j) {
    const auto& l = robot.limits()[static_cast<std::size_t>(j)];
    q[j] = l.min + uni(rng) * (l.max - l.min);
  }
  return q;
}

// The fastest a material point of each body axis moves per radian of each joint, by central differences at random
// configurations, must stay within body_lever_arms(). Rotations make a chord shorter than its arc, so the finite
// difference never overestimates; a bound too small by any margin above 1e-6 m/rad fails.
void expect_lever_arms_bound_motion(const RobotModel& robot, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto arms = robot.body_lever_arms();
  const auto bodies0 = robot.bodies(random_config(robot, rng));
  ASSERT_EQ(arms.size(), bodies0.size());
  std::vector<std::vector<double>> fastest(arms.size(), std::vector<double>(static_cast<std::size_t>(robot.dof()), 0));
  const double h = 1e-6;
  for (int k = 0; k < 2000; ++k) {
    const Config q = random_config(robot, rng);
    for (int j = 0; j < robot.dof(); ++j) {
      Config lo = q, hi = q;
      lo[j] -= h;
      hi[j] += h;
      const auto a = robot.bodies(lo), b = robot.bodies(hi);
      for (std::size_t i = 0; i < a.size(); ++i)
        for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
          const Eigen::Vector3d pa = a[i].a + s * (a[i].b - a[i].a), pb = b[i].a + s * (b[i].b - b[i].a);
          auto& f = fastest[i][static_cast<std::size_t>(j)];
          f = std::max(f, (pb - pa).norm() / (2 * h));
        }
    }
  }
  for (std::size_t i = 0; i < arms.size(); ++i)
    for (std::size_t j = 0; j < arms[i].size(); ++j)
      EXPECT_LE(fastest[i][j], arms[i][j] + 1e-6)
          << robot.kind() << ": body " << i << " moves " << fastest[i][j] << " m/rad about joint " << j
          << ", its lever arm says at most " << arms[i][j];
}

// The robots of the motion-bound tests: the shipped two, `pairs` random planar and arm3 arms, and 12 serial arms from
// URDF with random axes (planar, yaw-pitch-pitch, oblique), offsets, 2 and 3 planned joints and fixed joints after
// them (whose links move with the last planned joint).
std::vector<std::shared_ptr<const RobotModel>> bound_test_robots(std::uint64_t seed, int pairs) {
  std::vector<std::shared_ptr<const RobotModel>> out{test::shipped_robot("planar2"), test::shipped_robot("arm3")};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> len(0.02, 0.6);
  for (int k = 0; k < pairs; ++k) {
    out.push_back(planar(len(rng), len(rng), 0.01));
    out.push_back(arm3(len(rng), len(rng), len(rng), 0.01));
  }
  const std::string dir = test::temp_dir();
  for (int k = 0; k < 12; ++k)
    out.push_back(load_robot(test::random_chain_robot(rng, dir, 2 + k % 2, k % 3, k % 3, k % 3 != 0)));
  return out;
}

TEST(LeverArms, NoBodyPointMovesFasterThanItsBound) {
  const auto robots = bound_test_robots(3, 6);
  for (std::size_t k = 0; k < robots.size(); ++k) expect_lever_arms_bound_motion(*robots[k], 1 + k);
}

// The configuration-dependent bound: along random segments q -> q + s dq (short and long ones, up to whole joint
// ranges), the distance each body-axis point travels, summed over 256 chords (never more than the arc), must stay
// within s linear + s^2 / 2 quadratic. A bound that undercuts the travel by more than 1e-9 m fails.
void expect_motion_bound_holds(const RobotModel& robot, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0, 1);
  const int n = static_cast<int>(robot.bodies(random_config(robot, rng)).size());
  std::vector<double> linear(static_cast<std::size_t>(n)), quadratic(static_cast<std::size_t>(n));
  int tighter = 0;
  for (int k = 0; k < 400; ++k) {
    const Config q = random_config(robot, rng);
    const double scale = k % 3 == 0 ? 0.02 : (k % 3 == 1 ? 0.3 : 1.0);
    Eigen::VectorXd dq(robot.dof());
    for (int j = 0; j < robot.dof(); ++j) {
      const auto& l = robot.limits()[static_cast<std::size_t>(j)];
      dq[j] = scale * (2 * uni(rng) - 1) * (l.max - l.min);
    }
    const double s = 0.05 + 0.95 * uni(rng);
    robot.motion_bound(q, dq, linear.data(), quadratic.data());
    std::vector<double> travel(static_cast<std::size_t>(n) * 5, 0.0);
    auto prev = robot.bodies(q);
    for (int c = 1; c <= 256; ++c) {
      const auto next = robot.bodies(Config(q + (s * c / 256.0) * dq));
      for (int i = 0; i < n; ++i)
        for (int f = 0; f < 5; ++f) {
          const auto& a = prev[static_cast<std::size_t>(i)];
          const auto& b = next[static_cast<std::size_t>(i)];
          travel[static_cast<std::size_t>(i * 5 + f)] +=
              ((b.a + 0.25 * f * (b.b - b.a)) - (a.a + 0.25 * f * (a.b - a.a))).norm();
        }
      prev = next;
    }
    double arms_bound = 0;
    const auto arms = robot.body_lever_arms();
    for (int i = 0; i < n; ++i) {
      const double bound =
          s * linear[static_cast<std::size_t>(i)] + 0.5 * s * s * quadratic[static_cast<std::size_t>(i)];
      arms_bound = 0;
      for (int j = 0; j < robot.dof(); ++j)
        arms_bound += s * arms[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] * std::abs(dq[j]);
      if (bound < 0.9 * arms_bound) ++tighter;
      for (int f = 0; f < 5; ++f)
        ASSERT_LE(travel[static_cast<std::size_t>(i * 5 + f)], bound + 1e-9)
            << robot.kind() << " seed " << seed << " segment " << k << ": body " << i << " point " << f / 4.0
            << " travels " << travel[static_cast<std::size_t>(i * 5 + f)] << " m, its motion bound says at most "
            << bound;
    }
  }
  // It is worth having: on some segments it is at least 10% tighter than the lever arms' bound.
  EXPECT_GT(tighter, 0) << robot.kind();
}

TEST(MotionBound, NoBodyPointTravelsFartherThanTheConfigurationDependentBound) {
  const auto robots = bound_test_robots(5, 4);
  for (std::size_t k = 0; k < robots.size(); ++k) expect_motion_bound_holds(*robots[k], 1 + k);
}

// Exact distance from p to the nearest occupied box of ws, by brute force in double.
double exact_clearance(const Workspace& ws, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  ws.for_each_occupied([&](int x, int y, int z) {
    Eigen::Vector3d lo, hi;
    ws.box(x, y, z, &lo, &hi);
    best = std::min(best, (p - p.cwiseMax(lo).cwiseMin(hi)).norm());
  });
  return best;
}

TEST(DistanceField, IsALowerBoundAtEveryVoxelCentre) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(0, 1);
  int centres = 0;
  for (int g = 0; g < 12; ++g) {
    Workspace ws;
    // Awkward voxel edges and far origins: float storage of the distances rounds there.
    const double scale = g % 3 == 0 ? 1.0 : (g % 3 == 1 ? 0.00784313 : 2e5 + 0.00784);
    ws.origin = Eigen::Vector3d(uni(rng), uni(rng), uni(rng)) * (g % 2 ? 1e5 : 1.0);
    ws.voxel = scale * Eigen::Vector3d(0.5 + uni(rng), 0.5 + uni(rng), 0.5 + uni(rng));
    ws.size = Eigen::Vector3i(3 + static_cast<int>(uni(rng) * 12), 3 + static_cast<int>(uni(rng) * 12),
                              g % 4 == 0 ? 1 : 2 + static_cast<int>(uni(rng) * 5));
    ws.occupied.resize(static_cast<std::size_t>(ws.size.prod()));
    for (auto& o : ws.occupied) o = uni(rng) < 0.1;
    ws.occupied[0] = 1;
    const DistanceField field(ws);
    for (int z = 0; z < ws.size.z(); ++z)
      for (int y = 0; y < ws.size.y(); ++y)
        for (int x = 0; x < ws.size.x(); ++x) {
          if (ws.occ(x, y, z)) continue;
          Eigen::Vector3d lo, hi;
          ws.box(x, y, z, &lo, &hi);
          const Eigen::Vector3d c = (lo + hi) / 2;
          const double exact = exact_clearance(ws, c);
          EXPECT_LE(field.clearance(c), exact) << std::setprecision(17) << field.clearance(c) << " " << exact
                                               << " grid " << g << " voxel " << x << ',' << y << ',' << z;
          EXPECT_GE(field.signed_upper(c), exact) << "grid " << g << " voxel " << x << ',' << y << ',' << z;
          ++centres;
        }
  }
  EXPECT_GT(centres, 1000);
}

// The checker's search of its box tree (nearer child first, pruned by lower bounds) against brute force over every
// occupied voxel, one box each (the checker merges runs of voxels into boxes): random grids of every shape and
// density, segments of every length (points too) inside, across and outside the grid.
TEST(NearestBox, TheTreeSearchFindsTheNearestVoxel) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> uni(0, 1);
  int compared = 0;
  for (int g = 0; g < 16; ++g) {
    Workspace ws;
    ws.origin = Eigen::Vector3d(uni(rng), uni(rng), uni(rng)) - Eigen::Vector3d::Constant(0.5);
    ws.voxel = Eigen::Vector3d::Constant(0.005 + 0.03 * uni(rng));
    ws.size = Eigen::Vector3i(4 + static_cast<int>(uni(rng) * 28), 4 + static_cast<int>(uni(rng) * 28),
                              g % 4 == 0 ? 1 : 2 + static_cast<int>(uni(rng) * 14));
    ws.occupied.assign(static_cast<std::size_t>(ws.size.prod()), 0);
    const double density = g % 3 == 0 ? 0.01 : (g % 3 == 1 ? 0.08 : 0.3);
    for (auto& o : ws.occupied) o = uni(rng) < density;
    ws.occupied[static_cast<std::size_t>(uni(rng) * static_cast<double>(ws.occupied.size()))] = 1;
    const CollisionChecker checker(test::shipped_robot("arm3"), ws);
    const Eigen::Vector3d extent = ws.voxel.cwiseProduct(ws.size.cast<double>());
    for (int k = 0; k < 150; ++k) {
      auto point = [&] {  // within the grid and up to half its extent around it
        return Eigen::Vector3d(
            ws.origin +
            (Eigen::Vector3d(uni(rng), uni(rng), uni(rng)) * 2 - Eigen::Vector3d::Constant(0.5)).cwiseProduct(extent));
      };
      const Eigen::Vector3d a = point();
      const double scale = k % 4 == 0 ? 0.0 : (k % 4 == 1 ? 0.05 : (k % 4 == 2 ? 0.3 : 1.0));
      const Eigen::Vector3d b = a + scale * (point() - a);
      double brute = std::numeric_limits<double>::infinity();
      ws.for_each_occupied([&](int x, int y, int z) {
        Eigen::Vector3d lo, hi;
        ws.box(x, y, z, &lo, &hi);
        brute = std::min(brute, std::sqrt(segment_box_distance2(a, b, lo, hi)));
      });
      ASSERT_NEAR(checker.box_distance(a, b), brute, 1e-12) << "grid " << g << " segment " << k;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 16 * 150);
}

// The case of a field rounded up: the tip penetrates the obstacle by about 2 mm at (0, 0.1).
TEST(DistanceField, FarFromTheOriginTheTipIsNotCertifiedThroughAnObstacle) {
  auto robot = planar(0.25, 0.20, 0.015, 199999.54484, 100000.00392);
  SourceParams opt;
  opt.mpp = 200000.00784;
  const Workspace ws = workspace_from_gray({255, 0}, 1, 2, *robot, opt);
  const CollisionChecker checker(robot, ws);
  const test::ReferenceCheck reference(robot, ws);
  const Config a = Eigen::Vector2d(0, 0), b = Eigen::Vector2d(0, 0.1);
  ASSERT_FALSE(reference.segment_free(a, b));
  EXPECT_FALSE(checker.segment_free(a, b));
}

// Point-to-box distance is 1-Lipschitz along the segment: with n + 1 samples the true minimum lies within half a
// sample spacing below the smallest sample, and never above it.
TEST(SegmentBox, MatchesDenseSampling) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> uni(-1, 1);
  int touching = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d c(uni(rng), uni(rng), uni(rng)),
        half = 0.3 * Eigen::Vector3d(uni(rng), uni(rng), uni(rng)).cwiseAbs();
    const Eigen::Vector3d lo = c - half, hi = c + half;
    Eigen::Vector3d a(uni(rng), uni(rng), uni(rng)), b(uni(rng), uni(rng), uni(rng));
    if (k % 4 == 0) b[k % 3] = a[k % 3];  // parallel to a face
    if (k % 7 == 0) b = a;                // a point
    const int n = 20000;
    double sampled = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / n);
      sampled = std::min(sampled, (p - p.cwiseMax(lo).cwiseMin(hi)).norm());
    }
    const double d = std::sqrt(segment_box_distance2(a, b, lo, hi));
    EXPECT_LE(d, sampled + 1e-12) << k;
    EXPECT_GE(d, sampled - 0.5 * (b - a).norm() / n - 1e-12) << k;
    touching += d == 0;
  }
  EXPECT_GT(touching, 20);
}

// A 1000 x 1000 image at 1 mm per pixel, white but for `dots` (column, row) black pixels.
Workspace dotted_image(const RobotModel& robot, const std::vector<std::pair<int, int>>& dots) {
  std::vector<uint8_t> gray(1000 * 1000, 255);
  for (auto [c, r] : dots) gray[static_cast<std::size_t>(r) * 1000 + static_cast<std::size_t>(c)] = 0;
  SourceParams opt;
  opt.mpp = 0.001;
  return workspace_from_gray(gray, 1000, 1000, robot, opt);
}

TEST(ThinArm, OnePixelBlocksTheStraightMotionThroughIt) {
  auto thin = planar(0.25, 0.20, 0.0005);
  const Workspace ws = dotted_image(*thin, {{940, 499}});
  const CollisionChecker checker(thin, ws);
  const test::ReferenceCheck reference(thin, ws);
  const Config a = Eigen::Vector2d(0.3, 0), b = Eigen::Vector2d(-0.3, 0), zero = Eigen::Vector2d(0, 0);
  ASSERT_TRUE(reference.in_collision(zero));
  ASSERT_FALSE(reference.segment_free(a, b));
  EXPECT_TRUE(checker.in_collision(zero));
  EXPECT_FALSE(checker.segment_free(a, b));
  EXPECT_GE(checker.first_invalid_segment({a, b}), 0);
}

// Random segments of a thin arm among one-voxel obstacles: never free where the reference collides; and free often
// enough that the check is not simply refusing everything.
void expect_never_free_through_a_collision(std::shared_ptr<RobotModel> robot, const Workspace& ws, std::uint64_t seed,
                                           int segments, double min_free_share = 0.1) {
  const CollisionChecker checker(robot, ws);
  const test::ReferenceCheck reference(robot, ws);
  std::mt19937_64 rng(seed);
  int free = 0, colliding = 0, wrong = 0;
  for (int k = 0; k < segments; ++k) {
    Config a = random_config(*robot, rng);
    for (int tries = 0; tries < 50 && reference.in_collision(a); ++tries) a = random_config(*robot, rng);
    if (reference.in_collision(a)) continue;
    Config b = a + (random_config(*robot, rng) - a) * 0.3;
    const bool truth = reference.segment_free(a, b);
    const bool said = checker.segment_free(a, b);
    free += said;
    colliding += !truth;
    if (said && !truth) {
      ++wrong;
      ADD_FAILURE() << robot->kind() << ": segment " << a.transpose() << " -> " << b.transpose()
                    << " called free; the reference finds a collision";
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(colliding, segments / 10) << "too few segments meet an obstacle to test anything";
  EXPECT_GT(free, min_free_share * segments) << "the checker refuses almost everything";
  if (std::getenv("C2G_SHOW"))
    std::printf("%s: %d segments, %d free, %d colliding, %zu exact queries\n", robot->kind().c_str(), segments, free,
                colliding, checker.exact_queries());
}

TEST(ThinArm, PlanarNeverFreeThroughAOneVoxelObstacle) {
  auto thin = planar(0.25, 0.20, 0.0005);
  std::mt19937_64 rng(41);
  std::uniform_int_distribution<int> px(60, 940);
  std::vector<std::pair<int, int>> dots;
  for (int k = 0; k < 40; ++k) dots.push_back({px(rng), px(rng)});
  expect_never_free_through_a_collision(thin, dotted_image(*thin, dots), 42, 300);
}

TEST(ThinArm, Arm3NeverFreeThroughAOneVoxelObstacle) {
  auto thin = arm3(0.1, 0.25, 0.20, 0.0005);
  Workspace ws;
  ws.origin = Eigen::Vector3d(0, 0, 0);
  ws.voxel = Eigen::Vector3d::Constant(0.005);
  ws.size = Eigen::Vector3i(200, 200, 110);
  ws.occupied.assign(static_cast<std::size_t>(ws.size.prod()), 0);
  std::mt19937_64 rng(43);
  std::uniform_int_distribution<int> xy(20, 180), z(1, 100);
  for (int k = 0; k < 150; ++k) ws.occupied[ws.index(xy(rng), xy(rng), z(rng))] = 1;
  expect_never_free_through_a_collision(thin, ws, 44, 300);
}

TEST(ThinArm, RandomSerialChainsNeverFreeThroughAOneVoxelObstacle) {
  const std::string dir = test::temp_dir();
  std::mt19937_64 rng(45);
  for (int k = 0; k < 4; ++k) {
    const int layout = k % 3;
    // Radii of 0.5 mm and less (radius_scale shrinks the 5-25 mm of the generator).
    auto thin = load_robot(test::random_chain_robot(rng, dir, 2 + k % 2, 1, layout, layout != 0, 0.02));
    Workspace ws;
    // One-voxel dots (1 cm): in the arm's plane (a layer through z = 0) for the planar layout, else in 3D.
    ws.origin = Eigen::Vector3d(-0.4, -0.4, layout == 0 ? -0.305 : 0.0);
    ws.voxel = Eigen::Vector3d::Constant(0.01);
    ws.size = Eigen::Vector3i(180, 180, 80);
    ws.occupied.assign(static_cast<std::size_t>(ws.size.prod()), 0);
    std::uniform_int_distribution<int> xy(0, 179), z(0, 79);
    for (int d = 0; d < (layout == 0 ? 300 : 4000); ++d)
      ws.occupied[ws.index(xy(rng), xy(rng), layout == 0 ? 30 : z(rng))] = 1;
    // Most random motions of these chains hit the table or a dot: at least 3% must still be proven free.
    expect_never_free_through_a_collision(thin, ws, 46 + k, 80, 0.03);
  }
}

}  // namespace
}  // namespace c2g
