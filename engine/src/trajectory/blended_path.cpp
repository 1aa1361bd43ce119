#include "c2g/trajectory/blended_path.hpp"

#include <algorithm>
#include <cmath>

namespace c2g {

BlendedPath::BlendedPath(const Path& w, const std::vector<double>& tol) {
  // Drop repeated waypoints: they have no direction. original[k]: the caller's index of kept waypoint k.
  Path p;
  std::vector<double> t;
  std::vector<std::size_t> original;
  for (std::size_t i = 0; i < w.size(); ++i)
    if (p.empty() || (w[i] - p.back()).norm() > 1e-12) {
      p.push_back(w[i]);
      t.push_back(i < tol.size() ? tol[i] : 0.0);
      original.push_back(i);
    }
  dof_ = w.empty() ? 0 : static_cast<int>(w[0].size());
  corner_arcs_.assign(w.size(), -1);
  if (p.size() < 2) {
    Piece only;
    only.start = w.empty() ? Config() : w[0];
    only.direction = Config::Zero(dof_);
    pieces_.push_back(only);
    return;
  }
  const std::size_t n = p.size();
  // Blend length l_i along each neighbouring segment (0: no blend) at each inner corner.
  std::vector<double> l(n, 0.0), alpha(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Config a = p[i] - p[i - 1], b = p[i + 1] - p[i];
    const double c = std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0);
    alpha[i] = std::acos(c);
    if (alpha[i] < 1e-9 || t[i] <= 0) continue;
    const double h = alpha[i] / 2;
    l[i] = std::min({a.norm() / 2, b.norm() / 2, t[i] * std::sin(h) / (1 - std::cos(h))});
    if (alpha[i] > M_PI - 1e-6) l[i] = 0;  // a reversal cannot be blended
  }
  double s = 0;
  Config from = p[0];
  for (std::size_t i = 1; i < n; ++i) {
    const Config dir = (p[i] - p[i - 1]).normalized();
    const Config to = i + 1 < n && l[i] > 0 ? Config(p[i] - l[i] * dir) : p[i];
    Piece line;
    line.s0 = s;
    line.length = (to - from).norm();
    line.start = from;
    line.direction = dir;
    pieces_.push_back(line);
    s += line.length;
    if (i + 1 == n) break;
    if (l[i] <= 0) {
      if (alpha[i] >= 1e-9) stops_.push_back(s);
      from = p[i];
      continue;
    }
    const Config out = (p[i + 1] - p[i]).normalized();
    const double h = alpha[i] / 2, r = l[i] / std::tan(h);
    Piece arc;
    arc.arc = true;
    arc.s0 = s;
    arc.radius = r;
    arc.length = r * alpha[i];
    arc.y = dir;
    arc.centre = p[i] + (out - dir).normalized() * (r / std::cos(h));
    arc.x = (to - arc.centre) / r;
    arc.start = to;
    corner_arcs_[original[i]] = static_cast<int>(pieces_.size());
    pieces_.push_back(arc);
    s += arc.length;
    from = p[i] + l[i] * out;
  }
  length_ = s;
  end_ = p.back();
}

const BlendedPath::Piece& BlendedPath::piece_at(double s) const {
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s, [](double v, const Piece& p) { return v < p.s0; });
  return it == pieces_.begin() ? pieces_.front() : *(it - 1);
}

Config BlendedPath::q(double s) const {
  if (s >= length_ && length_ > 0) return end_;
  const Piece& p = piece_at(s);
  const double u = std::clamp(s - p.s0, 0.0, p.length);
  if (!p.arc) return p.start + u * p.direction;
  const double th = u / p.radius;
  return p.centre + p.radius * (p.x * std::cos(th) + p.y * std::sin(th));
}

void BlendedPath::eval(double s, Config* q, Config* dq, Config* ddq) const {
  const Piece& p = piece_at(s);
  const double u = std::clamp(s - p.s0, 0.0, p.length);
  if (!p.arc) {
    q->noalias() = p.start + u * p.direction;
    *dq = p.direction;
    ddq->setZero(dof_);
  } else {
    const double th = u / p.radius, c = std::cos(th), sn = std::sin(th);
    q->noalias() = p.centre + (p.radius * c) * p.x + (p.radius * sn) * p.y;
    dq->noalias() = -sn * p.x + c * p.y;
    ddq->noalias() = -(c / p.radius) * p.x - (sn / p.radius) * p.y;
  }
  if (s >= length_ && length_ > 0) *q = end_;
}

Config BlendedPath::dq(double s) const {
  const Piece& p = piece_at(s);
  if (!p.arc) return p.direction;
  const double th = std::clamp(s - p.s0, 0.0, p.length) / p.radius;
  return -p.x * std::sin(th) + p.y * std::cos(th);
}

Config BlendedPath::ddq(double s) const {
  const Piece& p = piece_at(s);
  if (!p.arc) return Config::Zero(dof_);
  const double th = std::clamp(s - p.s0, 0.0, p.length) / p.radius;
  return -(p.x * std::cos(th) + p.y * std::sin(th)) / p.radius;
}

}  // namespace c2g
