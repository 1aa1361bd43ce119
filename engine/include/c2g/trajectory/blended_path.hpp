#pragma once
// A joint-space path through waypoints whose corners are blended by circular arcs (Kunz and Stilman, "Time-Optimal
// Trajectory Generation for Path Following with Bounded Acceleration and Velocity", RSS 2012): straight pieces joined
// by arcs tangent to both, each arc passing at most its corner's tolerance from the corner. Parameterised by arc
// length s (radians of joint-space Euclidean length), so |q'(s)| = 1. A corner with tolerance 0 is not blended: the
// path stops there (its direction jumps).
#include <vector>

#include "c2g/common/types.hpp"

namespace c2g {

class BlendedPath {
 public:
  struct Piece {
    bool arc = false;
    double s0 = 0, length = 0;
    Config start, direction;  // a straight piece: start + (s - s0) direction
    Config centre, x, y;      // an arc: centre + r (x cos th + y sin th), th = (s - s0) / r
    double radius = 0;
  };
  // corner_tolerance[i] for waypoint i (the first and last are ignored): how far the blend may pass from it.
  BlendedPath(const Path& waypoints, const std::vector<double>& corner_tolerance);

  double length() const { return length_; }
  int dof() const { return dof_; }
  Config q(double s) const;
  Config dq(double s) const;   // unit tangent
  Config ddq(double s) const;  // curvature vector (0 on straight pieces)
  // q, dq and ddq at s at once, into vectors of dof() entries (one piece lookup; no allocation when sized).
  void eval(double s, Config* q, Config* dq, Config* ddq) const;
  const std::vector<Piece>& pieces() const { return pieces_; }
  // Arc lengths where the path must stop: unblended corners (the two ends are stops too, not listed).
  const std::vector<double>& stops() const { return stops_; }
  // For each blended corner (waypoint index), its arc piece's index; -1 where not blended.
  const std::vector<int>& corner_arcs() const { return corner_arcs_; }

 private:
  const Piece& piece_at(double s) const;
  std::vector<Piece> pieces_;
  std::vector<double> stops_;
  std::vector<int> corner_arcs_;
  double length_ = 0;
  int dof_ = 0;
  Config end_;  // the last waypoint, exactly
};

}  // namespace c2g
