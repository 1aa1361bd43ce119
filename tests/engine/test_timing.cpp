// Timing of paths (issue 21): a straight one-joint move takes the analytic trapezoidal or triangular time; random
// blended paths (150) are within 1% of an independent numeric reference (explicit integration of the phase plane on a
// grid ten times finer, Bobrow-style) and never slower than stopping at every waypoint; every sample, and the finite
// differences of the samples, respect the limits; the ends are the path's ends, at rest; the timed curve of a
// verified plan is collision-free by the independent reference check; a robot without limits is refused by joint.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/trajectory/time_parameterization.hpp"
#include "c2g/trajectory/verified_timing.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "reference_check.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

// The fastest traversal by explicit integration: the speed limit curve, a backward pass braking as hard as allowed
// from the end and from each stop, a forward pass accelerating as hard as allowed, limits taken at the grid points.
// Where the limits force braking in the forward pass (the largest admissible u is negative, near the speed limit
// curve of an arc) it brakes, and where they force accelerating in the backward pass it does: an earlier version
// held the speed there instead, which breaks the limits and made the reference up to 2.2% too fast.
double reference_duration(const BlendedPath& path, const JointRates& rates, int n) {
  const double h = path.length() / n;
  std::vector<double> cap(static_cast<std::size_t>(n) + 1), xb(cap.size()), xf(cap.size());
  auto range = [&](double s, double x, double* lo, double* hi) {
    const Config d1 = path.dq(s), d2 = path.ddq(s);
    *lo = -1e18;
    *hi = 1e18;
    for (int j = 0; j < d1.size(); ++j) {
      const double a = rates.acceleration[static_cast<std::size_t>(j)];
      if (std::abs(d1[j]) < 1e-12) {
        if (std::abs(d2[j] * x) > a) *lo = 1e18;
        continue;
      }
      double u0 = (-a - d2[j] * x) / d1[j], u1 = (a - d2[j] * x) / d1[j];
      if (u0 > u1) std::swap(u0, u1);
      *lo = std::max(*lo, u0);
      *hi = std::min(*hi, u1);
    }
  };
  for (int i = 0; i <= n; ++i) {
    const double s = i * h;
    const Config d1 = path.dq(s);
    double c = 1e12;
    for (int j = 0; j < d1.size(); ++j)
      if (std::abs(d1[j]) > 1e-12) c = std::min(c, std::pow(rates.velocity[static_cast<std::size_t>(j)] / d1[j], 2));
    double lo = 0, hi = c;
    for (int k = 0; k < 60; ++k) {
      const double m = 0.5 * (lo + hi);
      double a, b;
      range(s, m, &a, &b);
      (a <= b ? lo : hi) = m;
    }
    cap[static_cast<std::size_t>(i)] = lo;
    for (double st : path.stops())
      if (std::abs(st - s) < h / 2) cap[static_cast<std::size_t>(i)] = 0;
  }
  cap.front() = cap.back() = 0;
  xb.back() = 0;
  for (int i = n; i > 0; --i) {
    double lo, hi;
    range(i * h, xb[static_cast<std::size_t>(i)], &lo, &hi);
    xb[static_cast<std::size_t>(i) - 1] =
        std::min(cap[static_cast<std::size_t>(i) - 1], std::max(0.0, xb[static_cast<std::size_t>(i)] - 2 * h * lo));
  }
  double t = 0;
  xf[0] = 0;
  for (int i = 0; i < n; ++i) {
    double lo, hi;
    range(i * h, xf[static_cast<std::size_t>(i)], &lo, &hi);
    xf[static_cast<std::size_t>(i) + 1] =
        std::min(xb[static_cast<std::size_t>(i) + 1], std::max(0.0, xf[static_cast<std::size_t>(i)] + 2 * h * hi));
    t += 2 * h / (std::sqrt(xf[static_cast<std::size_t>(i)]) + std::sqrt(xf[static_cast<std::size_t>(i) + 1]) + 1e-300);
  }
  return t;
}

void expect_within_limits(const TimedTrajectory& tr, const JointRates& r, const Path& path) {
  ASSERT_GE(tr.t.size(), 1u);
  ASSERT_EQ(tr.q.rows(), static_cast<Eigen::Index>(tr.t.size()));
  ASSERT_EQ(tr.qd.rows(), tr.q.rows());
  ASSERT_EQ(tr.qdd.rows(), tr.q.rows());
  EXPECT_EQ(Config(tr.q.row(0).transpose()), path.front());
  EXPECT_EQ(Config(tr.q.row(tr.q.rows() - 1).transpose()), path.back());
  EXPECT_EQ(tr.qd.row(0).norm(), 0.0);
  EXPECT_EQ(tr.qd.row(tr.qd.rows() - 1).norm(), 0.0);
  EXPECT_DOUBLE_EQ(tr.t.back(), tr.duration);
  const auto n = static_cast<Eigen::Index>(tr.t.size());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < tr.q.cols(); ++j) {
      const double v = r.velocity[static_cast<std::size_t>(j)], a = r.acceleration[static_cast<std::size_t>(j)];
      const auto k = static_cast<std::size_t>(i);
      EXPECT_LE(std::abs(tr.qd(i, j)), v * (1 + 1e-9)) << "sample " << i << " joint " << j;
      EXPECT_LE(std::abs(tr.qdd(i, j)), a * (1 + 1e-9)) << "sample " << i << " joint " << j;
      if (i + 1 < n) {
        const double dt = tr.t[k + 1] - tr.t[k];
        EXPECT_LE(std::abs(tr.q(i + 1, j) - tr.q(i, j)) / dt, v * (1 + 1e-6)) << "finite difference, sample " << i;
      }
      if (i + 2 < n) {
        // Second difference on a possibly uneven last step: 2 (slope1 - slope0) / (dt0 + dt1).
        const double d0 = tr.t[k + 1] - tr.t[k], d1 = tr.t[k + 2] - tr.t[k + 1];
        const double acc =
            2 * ((tr.q(i + 2, j) - tr.q(i + 1, j)) / d1 - (tr.q(i + 1, j) - tr.q(i, j)) / d0) / (d0 + d1);
        EXPECT_LE(std::abs(acc), a * (1 + 1e-4) + 1e-9) << "second difference, sample " << i;
      }
    }
}

TEST(Timing, AStraightOneJointMoveTakesTheAnalyticTime) {
  const JointRates r{{2.0, 1.0}, {4.0, 3.0}};
  for (double d : {2.0, 0.5, 1.0, 0.01}) {
    const Path p = {Eigen::Vector2d(0.3, -1), Eigen::Vector2d(0.3 + d, -1)};
    const BlendedPath path(p, {0, 0});
    const TimedTrajectory tr = time_optimal(path, r, 0.01);
    // v^2 / a = 1 rad: trapezoidal above, triangular below.
    const double analytic = d >= 1.0 ? d / 2.0 + 2.0 / 4.0 : 2 * std::sqrt(d / 4.0);
    // Exact but for the solver's margin (the limits shrunk by 2e-4): a straight piece is solved in closed form.
    EXPECT_NEAR(tr.duration, analytic, 3e-4 * analytic) << "distance " << d;
    expect_within_limits(tr, r, p);
  }
}

TEST(Timing, OnePointTakesNoTime) {
  const Path p = {Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0.1, 0.2, 0.3)};
  const TimedTrajectory tr = time_optimal(BlendedPath(p, {0.01, 0.01}), JointRates{{1, 1, 1}, {1, 1, 1}}, 0.01);
  EXPECT_EQ(tr.duration, 0.0);
  ASSERT_EQ(tr.t.size(), 1u);
  EXPECT_EQ(Config(tr.q.row(0).transpose()), p[0]);
}

TEST(Timing, RandomPathsAreNearTheReferenceAndNeverSlowerThanStopping) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-1, 1);
  for (int k = 0; k < 150; ++k) {
    const int dof = 2 + k % 2, points = 2 + k % 5;
    Path p;
    for (int i = 0; i < points; ++i) {
      Config q(dof);
      for (int j = 0; j < dof; ++j) q[j] = 1.5 * uni(rng);
      p.push_back(q);
    }
    JointRates r;
    for (int j = 0; j < dof; ++j) {
      r.velocity.push_back(0.5 + 2 * std::abs(uni(rng)));
      r.acceleration.push_back(0.5 + 5 * std::abs(uni(rng)));
    }
    const double tolerance = k % 3 == 0 ? 0.0 : (k % 3 == 1 ? 0.01 : 0.1);
    const BlendedPath path(p, std::vector<double>(p.size(), tolerance));
    // eval() (one lookup, used by the sampler) gives what q(), dq() and ddq() give.
    for (int i = 0; i <= 50; ++i) {
      const double s = path.length() * i / 50.0;
      Config q(dof), d1(dof), d2(dof);
      path.eval(s, &q, &d1, &d2);
      EXPECT_LE((q - path.q(s)).norm(), 1e-12) << "path " << k << " s " << s;
      EXPECT_LE((d1 - path.dq(s)).norm(), 1e-12);
      EXPECT_LE((d2 - path.ddq(s)).norm(), 1e-9);
    }
    const TimedTrajectory tr = time_optimal(path, r, 0.01);
    expect_within_limits(tr, r, p);
    const double ref = reference_duration(path, r, 40000);
    EXPECT_NEAR(tr.duration, ref, 0.01 * ref) << "path " << k;
    double stopping = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
      stopping += rest_to_rest_time((p[i + 1] - p[i]).norm(), (p[i + 1] - p[i]).normalized(), r);
    EXPECT_LE(tr.duration, stopping * (1 + 2e-3)) << "path " << k;
    // The blended curve stays within the tolerance of the polyline's corners: its samples are near the path.
    for (Eigen::Index row = 0; row < tr.q.rows(); ++row) {
      const Config q = tr.q.row(row).transpose();
      double best = 1e9;
      for (std::size_t i = 0; i + 1 < p.size(); ++i) {
        const Config d = p[i + 1] - p[i];
        const double t = std::clamp((q - p[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (q - (p[i] + t * d)).norm());
      }
      EXPECT_LE(best, tolerance + 1e-9);
    }
  }
}

std::shared_ptr<PlanningScene> block_scene(std::shared_ptr<RobotModel> robot) {
  std::vector<uint8_t> gray(256 * 256, 255);
  for (int r = 100; r < 140; ++r)
    for (int c = 200; c < 230; ++c) gray[static_cast<std::size_t>(r) * 256 + static_cast<std::size_t>(c)] = 0;
  for (int r = 30; r < 60; ++r)
    for (int c = 60; c < 200; ++c) gray[static_cast<std::size_t>(r) * 256 + static_cast<std::size_t>(c)] = 0;
  return std::make_shared<PlanningScene>(robot, workspace_from_gray(gray, 256, 256, *robot, SourceParams()),
                                         std::make_shared<CMapTables>());
}

TEST(Timing, TheTimedCurveOfAVerifiedPlanIsCollisionFree) {
  auto robot = test::shipped_robot("planar2");
  auto scene = block_scene(robot);
  const test::ReferenceCheck reference(robot, scene->workspace());
  std::mt19937_64 rng(4);
  int timed = 0;
  for (int k = 0; k < 8; ++k) {
    PlanRequest req;
    req.start = test::random_free_config(*scene, rng);
    req.goal = test::random_free_config(*scene, rng, req.start);
    req.planner = k % 2 ? "rrtconnect" : "astar";
    req.options.timing = true;
    req.options.timing_options.path_tolerance = 0.1;  // wide blends, so that some come near the blocks
    const PlanResult r = scene->plan(req);
    if (r.status != Status::kOk) continue;
    ASSERT_TRUE(r.timed.has_value());
    ++timed;
    const JointRates rates = timing_rates(*robot, req.options.timing_options);
    expect_within_limits(*r.timed, rates, r.trajectory);
    // The samples and the chords between them (0.01 s apart, they stay within about 0.2 mm of the blends' arcs),
    // by the reference at its 0.25 mm spacing.
    for (Eigen::Index i = 0; i + 1 < r.timed->q.rows(); ++i)
      EXPECT_TRUE(reference.segment_free(r.timed->q.row(i).transpose(), r.timed->q.row(i + 1).transpose()))
          << "query " << k << " sample " << i;
  }
  EXPECT_GE(timed, 6);
}

TEST(Timing, ARobotWithoutLimitsIsRefusedByJoint) {
  auto robot = parse_robot_yaml(
      "kind: planar\nbase: [0.5, 0.5]\nlinks:\n  - {length: 0.25, radius: 0.015}\n  - {length: 0.2, radius: 0.015}\n"
      "joints:\n  - {min: -3.1, max: 3.1, max_velocity: 1.0, max_acceleration: 2.0}\n  - {min: -3.1, max: 3.1, "
      "max_velocity: 1.0}\ncmap: {cells: [64, 64]}\n",
      "no_limits.yaml");
  auto scene = block_scene(robot);
  PlanRequest req;
  req.start = Eigen::Vector2d(0.5, 0.3);
  req.goal = Eigen::Vector2d(-2.0, 1.0);
  req.options.timing = true;
  const PlanResult r = scene->plan(req);
  EXPECT_EQ(r.status, Status::kBadRequest);
  EXPECT_NE(r.message.find("joints[1] (elbow) has no max_acceleration"), std::string::npos) << r.message;
  req.options.timing_options.velocity_scaling = 1.5;
  EXPECT_NE(scene->plan(req).message.find("velocity scaling must be in (0, 1]"), std::string::npos);
}

}  // namespace
}  // namespace c2g
