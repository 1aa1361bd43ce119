// Separable exact distance transform (Felzenszwalb and Huttenlocher, "Distance Transforms of Sampled Functions") to
// boxes rather than points: along each axis, the nearest point of a voxel's interval to another voxel's centre is that
// voxel's centre or one of its faces, so each line is transformed on a half-voxel grid whose samples are the voxel
// centres and faces (a face carries the smaller value of its two voxels) and read back at the centres. Squared
// per-axis distances to a box add up, so the passes compose into the exact distance from each centre to the nearest
// box.
#include "c2g/cmap/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace c2g {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The fields are stored as float, rounded toward zero so that a stored distance is a lower bound of the exact one
// (rounding to nearest puts about half of them above it). The exact value is then below the next float up.
float round_down(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, 0.0f);
  return f;
}

// One line: in[i] (squared distances so far, +inf for none) of n voxels of edge `step`; out[i] = min_j in[j] + (the
// squared distance along the line from centre i to voxel j's interval).
class LinePass {
 public:
  void run(const double* in, int n, double step, double* out) {
    const int m = 2 * n + 1;  // half-voxel samples: face 0, centre 0, face 1, ..., face n
    f_.assign(static_cast<std::size_t>(m), kInf);
    for (int i = 0; i < n; ++i) {
      f_[static_cast<std::size_t>(2 * i + 1)] = in[i];
      auto& lo = f_[static_cast<std::size_t>(2 * i)];
      auto& hi = f_[static_cast<std::size_t>(2 * i + 2)];
      lo = std::min(lo, in[i]);
      hi = std::min(hi, in[i]);
    }
    const double h = step / 2;
    v_.resize(static_cast<std::size_t>(m));
    z_.resize(static_cast<std::size_t>(m) + 1);
    int k = -1;
    for (int q = 0; q < m; ++q) {
      const double fq = f_[static_cast<std::size_t>(q)];
      if (!std::isfinite(fq)) continue;
      const double xq = q * h;
      while (true) {
        if (k < 0) {
          k = 0;
          v_[0] = q;
          z_[0] = -kInf;
          z_[1] = kInf;
          break;
        }
        const int p = v_[static_cast<std::size_t>(k)];
        const double xp = p * h;
        const double s = ((fq + xq * xq) - (f_[static_cast<std::size_t>(p)] + xp * xp)) / (2 * (xq - xp));
        if (s <= z_[static_cast<std::size_t>(k)]) {
          --k;
          continue;
        }
        ++k;
        v_[static_cast<std::size_t>(k)] = q;
        z_[static_cast<std::size_t>(k)] = s;
        z_[static_cast<std::size_t>(k) + 1] = kInf;
        break;
      }
    }
    int j = 0;
    for (int i = 0; i < n; ++i) {
      if (k < 0) {
        out[i] = kInf;
        continue;
      }
      const double x = (2 * i + 1) * h;
      while (z_[static_cast<std::size_t>(j) + 1] < x) ++j;
      const int p = v_[static_cast<std::size_t>(j)];
      out[i] = (x - p * h) * (x - p * h) + f_[static_cast<std::size_t>(p)];
    }
  }

 private:
  std::vector<double> f_, z_;
  std::vector<int> v_;
};

// Distance from every voxel centre to the nearest box of a voxel where `source` is set.
std::vector<float> box_distance(const Workspace& ws, const std::vector<uint8_t>& source) {
  const int nx = ws.size.x(), ny = ws.size.y(), nz = ws.size.z();
  std::vector<double> d(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) d[i] = source[i] ? 0.0 : kInf;
  LinePass pass;
  std::vector<double> line, out;
  auto sweep = [&](int axis, int n, double step) {
    if (n <= 1) return;  // one voxel across: a box spans the whole grid along this axis
    line.resize(static_cast<std::size_t>(n));
    out.resize(static_cast<std::size_t>(n));
    const int a = axis == 0 ? ny : nx, b = axis == 2 ? ny : nz;
    for (int u = 0; u < a; ++u)
      for (int w = 0; w < b; ++w) {
        auto at = [&](int i) -> double& {
          if (axis == 0) return d[ws.index(i, u, w)];
          if (axis == 1) return d[ws.index(u, i, w)];
          return d[ws.index(u, w, i)];
        };
        for (int i = 0; i < n; ++i) line[static_cast<std::size_t>(i)] = at(i);
        pass.run(line.data(), n, step, out.data());
        for (int i = 0; i < n; ++i) at(i) = out[static_cast<std::size_t>(i)];
      }
  };
  sweep(0, nx, ws.voxel.x());
  sweep(1, ny, ws.voxel.y());
  sweep(2, nz, ws.voxel.z());
  std::vector<float> r(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) r[i] = round_down(std::sqrt(d[i]));
  return r;
}

}  // namespace

DistanceField::DistanceField(const Workspace& ws)
    : origin_(ws.origin),
      voxel_(ws.voxel),
      hi_(ws.origin + ws.voxel.cwiseProduct(ws.size.cast<double>())),
      inv_voxel_(ws.voxel.cwiseInverse()),
      size_(ws.size) {
  grid_.origin = ws.origin;
  grid_.voxel = ws.voxel;
  grid_.size = ws.size;
  grid_.occupied = ws.occupied;
  // The field is computed on the ideal grid (origin + k voxel); box corners and query points in doubles sit up to a
  // few ulps of the coordinates' size away from it, so the bounds give that much away.
  slack_ =
      16 * std::numeric_limits<double>::epsilon() * std::max(origin_.cwiseAbs().maxCoeff(), hi_.cwiseAbs().maxCoeff());
  spacing_ = kInf;
  for (int a = 0; a < 3; ++a)
    if (size_[a] > 1) spacing_ = std::min(spacing_, voxel_[a]);
  if (!std::isfinite(spacing_)) spacing_ = voxel_.minCoeff();
  const auto& occ = grid_.occupied;
  has_obstacles_ = std::find(occ.begin(), occ.end(), 1) != occ.end();
  if (has_obstacles_) outside_ = box_distance(grid_, occ);
}

void DistanceField::build_inside() const {
  const auto& occ = grid_.occupied;
  std::vector<uint8_t> free(occ.size());
  for (std::size_t i = 0; i < free.size(); ++i) free[i] = occ[i] ? 0 : 1;
  inside_ = box_distance(grid_, free);
  // Outside the grid is free too: an occupied centre is no deeper than its distance to the grid's faces.
  for (int z = 0; z < size_.z(); ++z)
    for (int y = 0; y < size_.y(); ++y)
      for (int x = 0; x < size_.x(); ++x) {
        const std::size_t i = grid_.index(x, y, z);
        if (!occ[i]) continue;
        const Eigen::Vector3d c = origin_ + voxel_.cwiseProduct(Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5));
        const double face = std::min((c - origin_).minCoeff(), (hi_ - c).minCoeff());
        inside_[i] = std::min(inside_[i], round_down(face));
      }
  inside_bytes_.store(inside_.capacity() * sizeof(float), std::memory_order_release);
}

std::size_t DistanceField::voxel_of(const Eigen::Vector3d& p, Eigen::Vector3d* centre) const {
  int idx[3];
  for (int a = 0; a < 3; ++a) {
    idx[a] = std::clamp(static_cast<int>(std::floor((p[a] - origin_[a]) / voxel_[a])), 0, size_[a] - 1);
    (*centre)[a] = origin_[a] + (idx[a] + 0.5) * voxel_[a];
  }
  return static_cast<std::size_t>(idx[0]) +
         static_cast<std::size_t>(size_.x()) * (idx[1] + static_cast<std::size_t>(size_.y()) * idx[2]);
}

double DistanceField::clearance(const Eigen::Vector3d& x) const {
  if (!has_obstacles_) return kInf;
  // Every box lies in the grid's bounding box G, so |x - b|^2 >= |x - P(x)|^2 + |P(x) - b|^2 for the projection P
  // onto G; and within G the field is 1-Lipschitz from the voxel centre (along a one-voxel axis it is constant).
  double outside2 = 0, off2 = 0;
  std::size_t i = 0, stride = 1;
  for (int a = 0; a < 3; ++a) {
    double p = x[a];
    if (p < origin_[a]) {
      outside2 += (origin_[a] - p) * (origin_[a] - p);
      p = origin_[a];
    } else if (p > hi_[a]) {
      outside2 += (p - hi_[a]) * (p - hi_[a]);
      p = hi_[a];
    }
    const double u = (p - origin_[a]) * inv_voxel_[a];
    const int k = std::min(static_cast<int>(u), size_[a] - 1);  // u >= 0 here
    if (size_[a] > 1) off2 += (u - k - 0.5) * (u - k - 0.5) * voxel_[a] * voxel_[a];
    i += static_cast<std::size_t>(k) * stride;
    stride *= static_cast<std::size_t>(size_[a]);
  }
  const double inner = std::max(0.0, static_cast<double>(outside_[i]) - std::sqrt(off2) - slack_);
  return outside2 > 0 ? std::sqrt(outside2 + inner * inner) : inner;
}

double DistanceField::signed_upper(const Eigen::Vector3d& x) const {
  if (!has_obstacles_) return kInf;
  for (int a = 0; a < 3; ++a)
    if (x[a] < origin_[a] || x[a] > hi_[a]) return kInf;
  std::call_once(inside_once_, [this] { build_inside(); });
  Eigen::Vector3d c;
  const std::size_t i = voxel_of(x, &c);
  // Both fields are rounded down: minus the depth is then an upper bound, and the clearance one float up is.
  const double at_centre =
      grid_.occupied[i] ? -static_cast<double>(inside_[i]) : static_cast<double>(std::nextafter(outside_[i], INFINITY));
  return at_centre + (x - c).norm() + slack_;
}

}  // namespace c2g
