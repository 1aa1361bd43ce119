// The certified checker against brute force and FCL: the distance field is exact at voxel centres and a lower bound
// elsewhere; the certified checks never call a colliding configuration or segment free (the reference is
// test::ReferenceCheck, FCL alone at states 2 mm apart, far finer than the 7.8 mm voxels and 15 mm radii); planted
// collisions are caught; `collides_throughout` only claims cells where FCL finds collisions
// everywhere it looks. Both robots, on the training generator's random workspaces.
#include <gtest/gtest.h>

#include <random>

#include "c2g/cmap/collision_checker.hpp"
#include "c2g/cmap/distance_field.hpp"
#include "c2g/learning/dataset.hpp"
#include "reference_check.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

// Distance from p to the axis-aligned box [lo, hi].
double box_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
}

Workspace random_grid(std::mt19937_64& rng, double fill) {
  Workspace ws;
  ws.origin = Eigen::Vector3d(0.1, -0.2, 0.05);
  ws.voxel = Eigen::Vector3d(0.02, 0.03, 0.05);  // anisotropic on purpose
  ws.size = Eigen::Vector3i(13, 9, 5);
  std::uniform_real_distribution<double> uni(0, 1);
  ws.occupied.resize(static_cast<std::size_t>(ws.size.prod()));
  for (auto& o : ws.occupied) o = uni(rng) < fill;
  return ws;
}

TEST(DistanceField, ExactAtCentresAndBoundsElsewhere) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(0, 1);
  for (double fill : {0.02, 0.2}) {
    const Workspace ws = random_grid(rng, fill);
    const DistanceField field(ws);
    // Brute force: distance to every occupied box, and depth = distance to the free boxes or the grid's outside.
    auto truth = [&](const Eigen::Vector3d& p, bool* inside) {
      double out = 1e9, in = 1e9;
      *inside = false;
      Eigen::Vector3d glo = ws.origin, ghi = ws.origin + ws.voxel.cwiseProduct(ws.size.cast<double>());
      const bool in_grid = (p.array() >= glo.array()).all() && (p.array() <= ghi.array()).all();
      for (int z = 0; z < ws.size.z(); ++z)
        for (int y = 0; y < ws.size.y(); ++y)
          for (int x = 0; x < ws.size.x(); ++x) {
            Eigen::Vector3d lo, hi;
            ws.box(x, y, z, &lo, &hi);
            const double d = box_distance(p, lo, hi);
            if (ws.occ(x, y, z)) {
              out = std::min(out, d);
              if (d == 0) *inside = true;
            } else {
              in = std::min(in, d);
            }
          }
      if (in_grid) in = std::min(in, std::min((p - glo).minCoeff(), (ghi - p).minCoeff()));
      return *inside ? -in : out;
    };
    int centres = 0;
    for (int z = 0; z < ws.size.z(); ++z)
      for (int y = 0; y < ws.size.y(); ++y)
        for (int x = 0; x < ws.size.x(); ++x) {
          const Eigen::Vector3d c = ws.origin + ws.voxel.cwiseProduct(Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5));
          bool inside;
          const double sd = truth(c, &inside);
          if (!ws.occ(x, y, z)) {
            EXPECT_NEAR(field.clearance(c), sd, 1e-5);
            ++centres;
          }
          EXPECT_NEAR(field.signed_upper(c), ws.occ(x, y, z) ? sd : std::max(sd, 0.0), 1e-5);
        }
    EXPECT_GT(centres, 100);
    for (int k = 0; k < 3000; ++k) {
      const Eigen::Vector3d p(0.05 + 0.36 * uni(rng), -0.25 + 0.37 * uni(rng), 0.3 * uni(rng));
      bool inside;
      const double sd = truth(p, &inside);
      EXPECT_LE(field.clearance(p), std::max(sd, 0.0) + 1e-6);
      EXPECT_GE(field.signed_upper(p), sd - 1e-6);
    }
  }
}

struct Case {
  const char* robot;
  std::uint64_t seed;
};

class CertifiedChecker : public ::testing::TestWithParam<Case> {};

TEST_P(CertifiedChecker, NeverCallsACollisionFreeAndCatchesPlantedOnes) {
  auto robot = test::shipped_robot(GetParam().robot);
  std::mt19937_64 rng(GetParam().seed);
  DatasetOptions data;
  int certified_states = 0, certified_segments = 0, free_segments = 0, exact_free = 0, caught = 0, planted = 0;
  for (int w = 0; w < 4; ++w) {
    const Workspace ws = random_workspace(*robot, data, rng);
    const CollisionChecker fast(robot, ws), exact(robot, ws, CollisionChecker::Mode::kExactOnly);
    const test::ReferenceCheck reference(robot, ws, 2e-3);
    auto random_q = [&] { return test::random_config(*robot, rng); };
    for (int k = 0; k < 300; ++k) {
      const Config a = random_q();
      // Short and long segments, many of them grazing obstacles.
      const Config b = a + (random_q() - a) * (k % 2 ? 0.05 : 0.4);
      Config bc = b;
      for (int j = 0; j < bc.size(); ++j)
        bc[j] = std::clamp(bc[j], robot->limits()[static_cast<std::size_t>(j)].min,
                           robot->limits()[static_cast<std::size_t>(j)].max);
      const bool a_collides = reference.in_collision(a);
      EXPECT_EQ(fast.in_collision(a), a_collides);
      if (fast.clearance(a) > 0) {
        ++certified_states;
        EXPECT_FALSE(a_collides);
      }
      const bool truth = reference.segment_free(a, bc);
      if (fast.certified_fraction(a, bc) >= 1) {
        ++certified_segments;
        EXPECT_TRUE(truth) << "the field certified a colliding segment";
      }
      const bool said = fast.segment_free(a, bc);
      // Both modes are sound; they may differ only where a segment comes within the contact tolerance.
      if (exact.segment_free(a, bc)) {
        ++exact_free;
        EXPECT_TRUE(truth) << "exact distances called a colliding segment free";
      }
      if (said) {
        ++free_segments;
        EXPECT_TRUE(truth) << "called a colliding segment free";
      }
      if (!truth) {
        ++planted;
        caught += !said;
      }
    }
  }
  EXPECT_EQ(caught, planted);
  EXPECT_GT(planted, 50);
  EXPECT_GT(certified_states, 100);  // the bound does certify in open space
  EXPECT_GT(certified_segments, 50);
  EXPECT_GT(free_segments, certified_segments);  // near contact the exact distances prove more
  EXPECT_GT(exact_free, certified_segments);     // the exact-only mode is not refusing everything
}

TEST_P(CertifiedChecker, CollidesThroughoutOnlyWhereEverySampleCollides) {
  auto robot = test::shipped_robot(GetParam().robot);
  std::mt19937_64 rng(GetParam().seed + 1);
  DatasetOptions data;
  int proven = 0;
  for (int w = 0; w < 3; ++w) {
    const Workspace ws = random_workspace(*robot, data, rng);
    const CollisionChecker checker(robot, ws);
    proven += test::expect_proofs_hold(checker, test::ReferenceCheck(robot, ws), rng, 600, 18);
  }
  EXPECT_GT(proven, 20);
}

// Configurations are decided by the exact distance of each body's axis to the nearest box; FCL's capsule-box test (the
// reference) must agree right at contact: on both sides of the first contact along random motions, found by bisection
// on the reference, a few hundredths of a millimetre either way.
void expect_agreement_at_contact(const std::shared_ptr<const RobotModel>& robot, const Workspace& ws,
                                 std::mt19937_64& rng, int motions, int* contacts) {
  const CollisionChecker checker(robot, ws);
  const test::ReferenceCheck reference(robot, ws);
  auto random_q = [&] { return test::random_config(*robot, rng); };
  for (int k = 0; k < motions; ++k) {
    const Config a = random_q(), b = random_q();
    EXPECT_EQ(checker.in_collision(a), reference.in_collision(a));
    if (reference.in_collision(a) || !reference.in_collision(b)) continue;
    double lo = 0, hi = 1;  // free at lo, colliding at hi
    for (int i = 0; i < 40; ++i) (reference.in_collision(a + 0.5 * (lo + hi) * (b - a)) ? hi : lo) = 0.5 * (lo + hi);
    // Joint offsets of 1e-4 rad move a body point by about 0.05 mm at these reaches.
    const double off = 1e-4 / (b - a).norm();
    const Config before = a + (lo - off) * (b - a), after = a + (hi + off) * (b - a);
    if (lo - off < 0 || reference.in_collision(before) || !reference.in_collision(after)) continue;
    EXPECT_FALSE(checker.in_collision(before)) << "called a configuration just short of contact colliding";
    EXPECT_TRUE(checker.in_collision(after)) << "called a configuration just past contact free";
    ++*contacts;
  }
}

TEST(CheckerConfigurations, AgreeWithFclAtContact) {
  std::mt19937_64 rng(21);
  DatasetOptions data;
  int contacts = 0;
  for (const char* name : {"planar2", "arm3"}) {
    auto robot = test::shipped_robot(name);
    for (int w = 0; w < 2; ++w)
      expect_agreement_at_contact(robot, random_workspace(*robot, data, rng), rng, 150, &contacts);
  }
  // Thin and thick random chains of every axis layout on the same random workspaces.
  const std::string dir = test::temp_dir();
  for (int k = 0; k < 6; ++k) {
    const int layout = k % 3;
    auto chain = load_robot(test::random_chain_robot(rng, dir, 2 + k % 2, 1, layout, layout != 0, k < 3 ? 0.05 : 1.0));
    expect_agreement_at_contact(chain, random_workspace(*chain, data, rng), rng, 100, &contacts);
  }
  EXPECT_GT(contacts, 200);
}

INSTANTIATE_TEST_SUITE_P(Robots, CertifiedChecker, ::testing::Values(Case{"planar2", 11}, Case{"arm3", 12}),
                         [](const auto& info) { return std::string(info.param.robot); });

}  // namespace
}  // namespace c2g
