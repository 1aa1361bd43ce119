#include "c2g/robot/robot_model.hpp"

#include <cmath>
#include <sstream>

namespace c2g {

std::vector<std::vector<double>> RobotModel::body_lever_arms() const {
  const Config mid = Config::Zero(dof());
  return std::vector<std::vector<double>>(bodies(mid).size(), lever_arms());
}

std::vector<Capsule> RobotModel::motion_bound(const Config& q, const Eigen::VectorXd& dq, double* linear,
                                              double* quadratic) const {
  const auto arms = body_lever_arms();
  for (std::size_t i = 0; i < arms.size(); ++i) {
    linear[i] = quadratic[i] = 0;
    for (int j = 0; j < dq.size(); ++j) linear[i] += arms[i][static_cast<std::size_t>(j)] * std::abs(dq[j]);
  }
  return bodies(q);
}

void RobotModel::internal_clearances(const std::vector<Capsule>& bodies, double* out) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) out[i] = 0.0;
}

std::string RobotModel::limits_definition() const {
  std::ostringstream s;
  s.precision(17);
  s << "limits";
  for (const auto& l : limits_) s << ' ' << l.min << ' ' << l.max;
  s << " cells";
  for (int n : cells_) s << ' ' << n;
  return s.str();
}

}  // namespace c2g
