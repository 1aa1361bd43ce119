#include "c2g/trajectory/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace c2g {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Limits are shrunk by this much inside the solver, so that they hold between grid points too.
constexpr double kMargin = 2e-4;
// Largest turn of an arc between two grid points (radians), and largest grid step on straight pieces (radians).
constexpr double kArcStep = 0.005;
constexpr double kLineStep = 5e-4;

// The path's derivatives at one grid point.
struct Point {
  double s;
  Config d1, d2;  // q'(s), q''(s)
  bool stop;      // speed must be 0 here
};

class Limits {
 public:
  explicit Limits(const JointRates& r) : v_(r.velocity), a_(r.acceleration) {
    for (auto& v : v_) v *= 1 - kMargin;
    for (auto& a : a_) a *= 1 - kMargin;
  }
  // Largest x = sdot^2 the velocity limits allow at p.
  double velocity_cap(const Point& p) const {
    double x = kInf;
    for (int j = 0; j < p.d1.size(); ++j) {
      const double d = std::abs(p.d1[j]);
      if (d > 1e-12) x = std::min(x, (v_[static_cast<std::size_t>(j)] / d) * (v_[static_cast<std::size_t>(j)] / d));
    }
    return x;
  }
  // The interval of path accelerations u allowed at p with speed^2 x (lo > hi when none).
  void accel_range(const Point& p, double x, double* lo, double* hi) const {
    *lo = -kInf;
    *hi = kInf;
    for (int j = 0; j < p.d1.size(); ++j) {
      const double a = a_[static_cast<std::size_t>(j)], d1 = p.d1[j], c = p.d2[j] * x;
      if (std::abs(d1) < 1e-12) {
        if (std::abs(c) > a) {
          *lo = kInf;
          *hi = -kInf;
        }
        continue;
      }
      double u0 = (-a - c) / d1, u1 = (a - c) / d1;
      if (u0 > u1) std::swap(u0, u1);
      *lo = std::max(*lo, u0);
      *hi = std::min(*hi, u1);
    }
  }

  // Narrows [lo, hi] to the u allowed at the interval's end p, where the speed^2 is x + 2 u ds.
  void accel_range_next(const Point& p, double x, double ds, double* lo, double* hi) const {
    for (int j = 0; j < p.d1.size(); ++j) {
      const double a = a_[static_cast<std::size_t>(j)], c = p.d1[j] + 2 * ds * p.d2[j];
      const double b0 = -a - p.d2[j] * x, b1 = a - p.d2[j] * x;  // c u in [b0, b1]
      if (std::abs(c) < 1e-15) {
        if (b0 > 0 || b1 < 0) {
          *lo = kInf;
          *hi = -kInf;
        }
        continue;
      }
      double u0 = b0 / c, u1 = b1 / c;
      if (u0 > u1) std::swap(u0, u1);
      *lo = std::max(*lo, u0);
      *hi = std::min(*hi, u1);
    }
  }

 private:
  std::vector<double> v_, a_;
};

// Largest x in [0, cap] with pred(x) true, for a pred that holds on an interval [0, x*].
template <typename Pred>
double largest(double cap, Pred pred) {
  if (pred(cap)) return cap;
  double lo = 0, hi = cap;
  for (int i = 0; i < 36; ++i) {  // 2^-36 of the cap: far below the margin
    const double mid = 0.5 * (lo + hi);
    (pred(mid) ? lo : hi) = mid;
  }
  return lo;
}

std::vector<Point> grid(const BlendedPath& path) {
  std::vector<Point> g;
  std::vector<double> stops = path.stops();
  for (const auto& piece : path.pieces()) {
    const int n = std::max(8, static_cast<int>(std::ceil(piece.arc ? piece.length / (kArcStep * piece.radius)
                                                                   : piece.length / kLineStep)));
    for (int k = 0; k < n; ++k) {
      const double s = piece.s0 + piece.length * k / n;
      // At a boundary the path reads the piece that starts there.
      Point p{s, path.dq(s), path.ddq(s), false};
      for (double st : stops) p.stop = p.stop || std::abs(st - s) < 1e-12;
      g.push_back(p);
    }
  }
  g.push_back({path.length(), path.dq(path.length()), path.ddq(path.length()), true});
  g.front().stop = true;
  return g;
}

}  // namespace

double rest_to_rest_time(double length, const Config& u, const JointRates& rates) {
  double v = kInf, a = kInf;
  for (int j = 0; j < u.size(); ++j) {
    const double d = std::abs(u[j]);
    if (d < 1e-12) continue;
    v = std::min(v, rates.velocity[static_cast<std::size_t>(j)] / d);
    a = std::min(a, rates.acceleration[static_cast<std::size_t>(j)] / d);
  }
  if (length <= 0 || !std::isfinite(a)) return 0;
  return length >= v * v / a ? length / v + v / a : 2 * std::sqrt(length / a);
}

TimedTrajectory time_optimal(const BlendedPath& path, const JointRates& rates, double period) {
  TimedTrajectory out;
  if (path.length() <= 0) {
    const Config q0 = path.q(0), zero = Config::Zero(path.dof());
    out.t = {0.0};
    out.q = {q0};
    out.qd = {zero};
    out.qdd = {zero};
    return out;
  }
  const Limits lim(rates);
  const std::vector<Point> g = grid(path);
  const std::size_t n = g.size();
  // Largest admissible speed^2 at each point (velocity limits; and where no acceleration is admissible at all).
  std::vector<double> cap(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double c = std::min(g[k].stop ? 0.0 : lim.velocity_cap(g[k]), 1e12);
    cap[k] = largest(c, [&](double x) {
      double lo, hi;
      lim.accel_range(g[k], x, &lo, &hi);
      return lo <= hi;
    });
  }
  // The path accelerations u admissible over interval k from speed^2 x at its start: allowed at the start, next
  // speed^2 x + 2 u ds within [0, next_cap], and allowed at the end with that speed. Every condition is linear in u,
  // so this is an interval, exact.
  auto interval = [&](std::size_t k, double x, double next_cap, double* lo, double* hi) {
    const double ds = g[k + 1].s - g[k].s;
    lim.accel_range(g[k], x, lo, hi);
    *lo = std::max(*lo, -x / (2 * ds));
    *hi = std::min(*hi, (next_cap - x) / (2 * ds));
    lim.accel_range_next(g[k + 1], x, ds, lo, hi);
  };
  // Backward pass: beta[k], the largest speed^2 at k from which the end is still reachable. The admissible (x, u)
  // form a convex set containing (0, 0), so the admissible x are an interval from 0.
  std::vector<double> beta(n);
  beta[n - 1] = 0;
  for (std::size_t k = n - 1; k-- > 0;) {
    beta[k] = largest(cap[k], [&](double x) {
      double lo, hi;
      interval(k, x, beta[k + 1], &lo, &hi);
      return lo <= hi;
    });
  }
  // Forward pass: as fast as the limits and beta allow (the largest admissible u).
  std::vector<double> x(n, 0.0), u(n - 1, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double ds = g[k + 1].s - g[k].s;
    double lo, hi;
    interval(k, x[k], beta[k + 1], &lo, &hi);
    u[k] = hi >= lo ? hi : lo;  // empty only by rounding at beta's edge: the closest
    x[k + 1] = std::clamp(x[k] + 2 * u[k] * ds, 0.0, beta[k + 1]);
    u[k] = (x[k + 1] - x[k]) / (2 * ds);
  }
  // Times of the grid points: constant path acceleration over each interval.
  std::vector<double> T(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double ds = g[k + 1].s - g[k].s, v0 = std::sqrt(x[k]), v1 = std::sqrt(x[k + 1]);
    T[k + 1] = T[k] + (v0 + v1 > 0 ? 2 * ds / (v0 + v1) : 0.0);
  }
  // Samples at t (seconds) of the timing stretched by f >= 1 (f = 1: the optimum).
  auto sample = [&](TimedTrajectory* tr, double t, double f) {
    const double tt = t / f;
    std::size_t k = static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), tt) - T.begin());
    k = std::clamp<std::size_t>(k, 1, n - 1) - 1;
    const double tau = std::clamp(tt - T[k], 0.0, T[k + 1] - T[k]), v0 = std::sqrt(x[k]);
    const double ds = g[k + 1].s - g[k].s;
    // With constant u, s(tau) = s_k + v0 tau + u tau^2 / 2 (clamped to the interval against rounding).
    const double s = g[k].s + std::clamp(v0 * tau + 0.5 * u[k] * tau * tau, 0.0, ds);
    const double sd = std::max(0.0, v0 + u[k] * tau);
    const Config d1 = path.dq(s), d2 = path.ddq(s);
    tr->t.push_back(t);
    tr->q.push_back(path.q(s));
    tr->qd.push_back(d1 * sd / f);
    tr->qdd.push_back((d2 * sd * sd + d1 * u[k]) / (f * f));
  };
  auto sampled = [&](double f) {
    TimedTrajectory tr;
    tr.duration = T[n - 1] * f;
    const long steps = static_cast<long>(std::floor(tr.duration / period));
    for (long i = 0; i <= steps; ++i) sample(&tr, static_cast<double>(i) * period, f);
    if (tr.t.back() < tr.duration - 1e-12) sample(&tr, tr.duration, f);
    // The ends exactly: the path's first and last points, at rest.
    tr.q.front() = path.q(0);
    tr.q.back() = path.q(path.length());
    tr.qd.front().setZero();
    tr.qd.back().setZero();
    return tr;
  };
  out = sampled(1.0);
  // A guard, not the method: should a sample exceed a limit (the margin covers the grid's interpolation), the whole
  // timing is stretched until none does.
  double worst_v = 0, worst_a = 0;
  for (std::size_t i = 0; i < out.t.size(); ++i)
    for (int j = 0; j < path.dof(); ++j) {
      worst_v = std::max(worst_v, std::abs(out.qd[i][j]) / rates.velocity[static_cast<std::size_t>(j)]);
      worst_a = std::max(worst_a, std::abs(out.qdd[i][j]) / rates.acceleration[static_cast<std::size_t>(j)]);
    }
  const double f = std::max({1.0, worst_v, std::sqrt(worst_a)});
  if (f > 1) out = sampled(f * (1 + 1e-9));
  return out;
}

}  // namespace c2g
