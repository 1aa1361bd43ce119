// Along the segment p(t) = a + t (b - a), each axis contributes (lo - p)^2 below the box, (p - hi)^2 above it and 0
// within: the squared distance is a convex piecewise quadratic of t whose pieces end where p crosses a face plane (at
// most six breakpoints). Its minimum is the smallest of the pieces' minima, each in closed form. Rounding moves the
// minimiser by a few ulps, so the result exceeds the exact value by at most about 1e-15 of the coordinates' size
// (1e-9 m at the 1e6 m coordinate limit), far below the checker's contact tolerance.
#include "c2g/cmap/segment_box.hpp"

#include <algorithm>
#include <limits>

namespace c2g {

namespace {

double point_box_distance2(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (p - p.cwiseMax(lo).cwiseMin(hi)).squaredNorm();
}

}  // namespace

double segment_box_distance2(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& lo,
                             const Eigen::Vector3d& hi) {
  const Eigen::Vector3d d = b - a;
  double ts[8];
  int n = 0;
  ts[n++] = 0;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) continue;
    for (double plane : {lo[k], hi[k]}) {
      const double t = (plane - a[k]) / d[k];
      if (!(t > 0 && t < 1)) continue;
      int i = n++;  // insertion keeps ts sorted (GCC 12 warns falsely on std::sort over 8 elements)
      for (; i > 0 && ts[i - 1] > t; --i) ts[i] = ts[i - 1];
      ts[i] = t;
    }
  }
  ts[n++] = 1;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i + 1 < n; ++i) {
    const double t0 = ts[i], t1 = ts[i + 1], tm = 0.5 * (t0 + t1);
    // The piece's quadratic A t^2 + B t + C from the axes that lie outside the box in its middle.
    double A = 0, B = 0;
    for (int k = 0; k < 3; ++k) {
      const double p = a[k] + tm * d[k];
      const double face = p < lo[k] ? lo[k] : (p > hi[k] ? hi[k] : p);
      if (face == p) continue;
      A += d[k] * d[k];
      B += 2 * (a[k] - face) * d[k];
    }
    const double t = A > 0 ? std::clamp(-B / (2 * A), t0, t1) : tm;
    best = std::min(best, point_box_distance2(a + t * d, lo, hi));
    if (best == 0) break;
  }
  return std::min(best, point_box_distance2(a, lo, hi));
}

}  // namespace c2g
