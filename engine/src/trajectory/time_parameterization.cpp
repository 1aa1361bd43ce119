#include "c2g/trajectory/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace c2g {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Limits are shrunk by this much inside the solver, so that they hold between grid points too.
constexpr double kMargin = 2e-4;
// Largest turn of an arc between two grid points (radians).
constexpr double kArcStep = 0.01;

// One grid point: the path's derivatives there (of the piece that starts at s), and whether the speed must be 0.
// The derivatives point into the grid's one array (dof numbers each): no allocation per point.
struct Point {
  double s;
  const double *d1, *d2;      // q'(s), q''(s) of the piece that starts here
  const double *end1, *end2;  // the same of the piece that ends here: q'' jumps where an arc meets a straight piece
  bool stop;
};

// A bound on the path acceleration u that is linear in x = sdot^2: u >= or <= c0 + c1 x.
struct Linear {
  double c0, c1;
};

// The constraints of one grid interval as bounds on u, linear in the speed^2 x at its start. Every constraint of the
// method is linear in (x, u), so the admissible set is a convex polygon, and x's admissible values form an interval
// from 0 (x = 0, u = 0 is always admissible): its upper end is the smallest x at which a lower bound crosses an upper
// one. Solved exactly, pair by pair (a handful of joints: at most (2 dof + 1)^2 pairs).
class Interval {
 public:
  void clear() {
    lower_.clear();
    upper_.clear();
    x_max_ = kInf;
  }
  // lo <= c u + e x <= hi.
  void add(double c, double e, double lo, double hi) {
    if (std::abs(c) < 1e-15) {  // no u in it: a bound on x alone (x >= 0 is admissible whenever x = 0 is)
      if (e > 0) x_max_ = std::min(x_max_, hi / e);
      if (e < 0) x_max_ = std::min(x_max_, lo / e);
      return;
    }
    Linear a{lo / c, -e / c}, b{hi / c, -e / c};
    if (c < 0) std::swap(a, b);
    lower_.push_back(a);
    upper_.push_back(b);
  }
  // The largest admissible x in [0, cap].
  double largest_x(double cap) const {
    double x = std::min(cap, x_max_);
    for (const Linear& l : lower_)
      for (const Linear& h : upper_) {
        const double slope = l.c1 - h.c1;  // l(x) <= h(x) <=> (l.c0 - h.c0) + slope x <= 0
        if (slope > 0) x = std::min(x, (h.c0 - l.c0) / slope);
      }
    return std::max(x, 0.0);
  }
  // The admissible u at speed^2 x (lo > hi when none).
  void u_range(double x, double* lo, double* hi) const {
    *lo = -kInf;
    *hi = kInf;
    for (const Linear& l : lower_) *lo = std::max(*lo, l.c0 + l.c1 * x);
    for (const Linear& h : upper_) *hi = std::min(*hi, h.c0 + h.c1 * x);
  }

 private:
  std::vector<Linear> lower_, upper_;
  double x_max_ = kInf;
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
    for (std::size_t j = 0; j < v_.size(); ++j) {
      const double d = std::abs(p.d1[j]);
      if (d > 1e-12) x = std::min(x, (v_[j] / d) * (v_[j] / d));
    }
    return x;
  }
  // The largest path acceleration on a straight piece of direction d (the same at every speed there).
  double line_accel(const double* d) const {
    double u = kInf;
    for (std::size_t j = 0; j < a_.size(); ++j)
      if (std::abs(d[j]) > 1e-12) u = std::min(u, a_[j] / std::abs(d[j]));
    return u;
  }
  // Joint accelerations at p within the limits: q'' sdot^2 + q' u = d2 x + d1 u.
  void add_point(const Point& p, Interval* in) const {
    for (std::size_t j = 0; j < a_.size(); ++j) in->add(p.d1[j], p.d2[j], -a_[j], a_[j]);
  }
  // The same at the interval's end p (with the derivatives of the piece that ends there), where the speed^2 is
  // x + 2 u ds: d1 u + d2 (x + 2 u ds).
  void add_end(const Point& p, double ds, Interval* in) const {
    for (std::size_t j = 0; j < a_.size(); ++j) in->add(p.end1[j] + 2 * ds * p.end2[j], p.end2[j], -a_[j], a_[j]);
  }

 private:
  std::vector<double> v_, a_;
};

// The grid: every arc in steps that turn by at most kArcStep; a straight piece is one interval (solved exactly).
// The points' derivatives live in *store (4 dof numbers per point).
std::vector<Point> grid(const BlendedPath& path, std::vector<bool>* line, std::vector<double>* store) {
  const std::vector<double>& stops = path.stops();
  std::vector<double> at;  // the grid's arc lengths
  for (const auto& piece : path.pieces()) {
    const int n = piece.arc ? std::max(2, static_cast<int>(std::ceil(piece.length / (kArcStep * piece.radius)))) : 1;
    for (int k = 0; k < n; ++k) {
      at.push_back(piece.s0 + piece.length * k / n);
      line->push_back(!piece.arc);
    }
  }
  at.push_back(path.length());
  const auto dof = static_cast<std::size_t>(path.dof());
  store->assign(4 * dof * at.size(), 0.0);
  Config q(path.dof()), d1(path.dof()), d2(path.dof());
  std::vector<Point> g;
  g.reserve(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    const double s = at[i];
    double* mem = store->data() + 4 * dof * i;
    path.eval(s, &q, &d1, &d2);  // at a boundary the path reads the piece that starts there
    std::copy(d1.data(), d1.data() + dof, mem);
    std::copy(d2.data(), d2.data() + dof, mem + dof);
    // Just below s the path reads the piece that ends at s (its limit at s: the pieces are smooth inside).
    path.eval(s > 0 ? std::nextafter(s, -1.0) : s, &q, &d1, &d2);
    std::copy(d1.data(), d1.data() + dof, mem + 2 * dof);
    std::copy(d2.data(), d2.data() + dof, mem + 3 * dof);
    bool stop = false;
    for (double st : stops) stop = stop || std::abs(st - s) < 1e-12;
    g.push_back(Point{s, mem, mem + dof, mem + 2 * dof, mem + 3 * dof, stop});
  }
  g.front().stop = g.back().stop = true;
  return g;
}

// The speed^2 profile x(s) = min(x0 + 2 a s, vmax, x1 + 2 a (L - s)) of a straight piece of length L, as the points
// where its path acceleration changes (+a, 0, -a): from (0, x0) to (L, x1), both excluded.
void line_profile(double L, double x0, double x1, double a, double vmax, std::vector<std::pair<double, double>>* out) {
  const double s_peak = std::clamp((x1 - x0) / (4 * a) + L / 2, 0.0, L), x_peak = x0 + 2 * a * s_peak;
  if (x_peak <= vmax) {
    out->push_back({s_peak, x_peak});
    return;
  }
  out->push_back({std::clamp((vmax - x0) / (2 * a), 0.0, L), vmax});
  out->push_back({std::clamp(L - (vmax - x1) / (2 * a), 0.0, L), vmax});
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
    out.t = {0.0};
    out.q = path.q(0).transpose();
    out.qd = SampleRows::Zero(1, path.dof());
    out.qdd = SampleRows::Zero(1, path.dof());
    return out;
  }
  if (rates.velocity.size() != static_cast<std::size_t>(path.dof()) ||
      rates.acceleration.size() != static_cast<std::size_t>(path.dof()))
    throw std::invalid_argument("time_optimal: one velocity and one acceleration limit per joint of the path");
  const Limits lim(rates);
  std::vector<bool> line;
  std::vector<double> store;
  const std::vector<Point> g = grid(path, &line, &store);
  const std::size_t n = g.size();
  // Largest admissible speed^2 at each point (velocity limits; and where no acceleration is admissible at all).
  std::vector<double> cap(n);
  Interval in;
  for (std::size_t k = 0; k < n; ++k) {
    in.clear();
    lim.add_point(g[k], &in);
    cap[k] = g[k].stop ? 0.0 : in.largest_x(std::min(lim.velocity_cap(g[k]), 1e12));
  }
  // The u admissible over arc interval k from speed^2 x at its start: allowed at the start, next speed^2 x + 2 u ds
  // within [0, next_cap], and allowed at the end with that speed.
  auto arc_interval = [&](std::size_t k, double next_cap) {
    const double ds = g[k + 1].s - g[k].s;
    in.clear();
    lim.add_point(g[k], &in);
    in.add(2 * ds, 1, 0, next_cap);
    lim.add_end(g[k + 1], ds, &in);
  };
  // On a straight piece |u| <= accel at every speed, and the speed^2 stays within its velocity cap.
  std::vector<double> accel(n, 0.0), cruise(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (line[k]) {
      accel[k] = lim.line_accel(g[k].d1);
      cruise[k] = std::min(lim.velocity_cap(g[k]), 1e12);
    }
  // Backward pass: beta[k], the largest speed^2 at k from which the end is still reachable.
  std::vector<double> beta(n);
  beta[n - 1] = 0;
  for (std::size_t k = n - 1; k-- > 0;) {
    if (line[k]) {
      beta[k] = std::min(cap[k], beta[k + 1] + 2 * accel[k] * (g[k + 1].s - g[k].s));
    } else {
      arc_interval(k, beta[k + 1]);
      beta[k] = in.largest_x(cap[k]);
    }
  }
  // Forward pass: as fast as the limits and beta allow. A straight piece accelerates, cruises at its cap and brakes:
  // its profile's corners become grid points of constant u, like the arcs' intervals.
  std::vector<double> S{g[0].s}, x{0.0}, u;
  std::vector<std::pair<double, double>> corners;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double ds = g[k + 1].s - g[k].s, x0 = x.back();
    double x1;
    if (line[k]) {
      x1 = std::min({x0 + 2 * accel[k] * ds, beta[k + 1], cruise[k]});
      corners.clear();
      if (ds > 0 && std::isfinite(accel[k])) line_profile(ds, x0, x1, accel[k], cruise[k], &corners);
      for (const auto& [sc, xc] : corners) {
        if (sc - (S.back() - g[k].s) < 1e-12 || ds - sc < 1e-12) continue;
        S.push_back(g[k].s + sc);
        x.push_back(xc);
      }
    } else {
      double lo, hi;
      arc_interval(k, beta[k + 1]);
      in.u_range(x0, &lo, &hi);
      const double uk = hi >= lo ? hi : lo;  // empty only by rounding at beta's edge: the closest
      x1 = std::clamp(x0 + 2 * uk * ds, 0.0, beta[k + 1]);
    }
    S.push_back(g[k + 1].s);
    x.push_back(x1);
  }
  const std::size_t m = S.size();
  u.assign(m - 1, 0.0);
  for (std::size_t k = 0; k + 1 < m; ++k) u[k] = S[k + 1] > S[k] ? (x[k + 1] - x[k]) / (2 * (S[k + 1] - S[k])) : 0.0;
  // Times of the grid points: constant path acceleration over each interval.
  std::vector<double> T(m, 0.0);
  for (std::size_t k = 0; k + 1 < m; ++k) {
    const double ds = S[k + 1] - S[k], v0 = std::sqrt(x[k]), v1 = std::sqrt(x[k + 1]);
    T[k + 1] = T[k] + (v0 + v1 > 0 ? 2 * ds / (v0 + v1) : 0.0);
  }
  // Samples at t (seconds) of the timing stretched by f >= 1 (f = 1: the optimum).
  Config q(path.dof()), d1(path.dof()), d2(path.dof());
  std::size_t k = 0;  // the interval of the last sample: samples come in time order
  auto sample = [&](TimedTrajectory* tr, double t, double f) {
    const double tt = t / f;
    while (k + 2 < m && T[k + 1] <= tt) ++k;
    const double tau = std::clamp(tt - T[k], 0.0, T[k + 1] - T[k]), v0 = std::sqrt(x[k]);
    const double ds = S[k + 1] - S[k];
    // With constant u, s(tau) = s_k + v0 tau + u tau^2 / 2 (clamped to the interval against rounding).
    const double s = S[k] + std::clamp(v0 * tau + 0.5 * u[k] * tau * tau, 0.0, ds);
    const double sd = std::max(0.0, v0 + u[k] * tau);
    path.eval(s, &q, &d1, &d2);
    const auto row = static_cast<Eigen::Index>(tr->t.size());
    tr->t.push_back(t);
    tr->q.row(row) = q.transpose();
    tr->qd.row(row) = (d1 * (sd / f)).transpose();
    tr->qdd.row(row) = (d2 * (sd * sd / (f * f)) + d1 * (u[k] / (f * f))).transpose();
  };
  auto sampled = [&](double f) {
    TimedTrajectory tr;
    k = 0;
    tr.duration = T[m - 1] * f;
    const long steps = static_cast<long>(std::floor(tr.duration / period));
    for (auto* rows : {&tr.q, &tr.qd, &tr.qdd}) rows->resize(steps + 2, path.dof());
    tr.t.reserve(static_cast<std::size_t>(steps) + 2);
    for (long i = 0; i <= steps; ++i) sample(&tr, static_cast<double>(i) * period, f);
    if (tr.t.back() < tr.duration - 1e-12) sample(&tr, tr.duration, f);
    const auto n_rows = static_cast<Eigen::Index>(tr.t.size());
    for (auto* rows : {&tr.q, &tr.qd, &tr.qdd}) rows->conservativeResize(n_rows, path.dof());
    // The ends exactly: the path's first and last points, at rest.
    tr.q.row(0) = path.q(0).transpose();
    tr.q.row(n_rows - 1) = path.q(path.length()).transpose();
    tr.qd.row(0).setZero();
    tr.qd.row(n_rows - 1).setZero();
    return tr;
  };
  out = sampled(1.0);
  // A guard, not the method: should a sample exceed a limit (the margin covers the grid's interpolation), the whole
  // timing is stretched until none does.
  double worst_v = 0, worst_a = 0;
  for (Eigen::Index i = 0; i < out.q.rows(); ++i)
    for (int j = 0; j < path.dof(); ++j) {
      worst_v = std::max(worst_v, std::abs(out.qd(i, j)) / rates.velocity[static_cast<std::size_t>(j)]);
      worst_a = std::max(worst_a, std::abs(out.qdd(i, j)) / rates.acceleration[static_cast<std::size_t>(j)]);
    }
  const double f = std::max({1.0, worst_v, std::sqrt(worst_a)});
  if (f > 1) out = sampled(f * (1 + 1e-9));
  return out;
}

}  // namespace c2g
