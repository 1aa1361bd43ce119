#pragma once
// Reads robot-file keys with messages that name the key ("robot.yaml: key 'joints[1].max': not a number").
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>
#include <vector>

#include "c2g/common/status.hpp"
#include "c2g/common/types.hpp"

namespace c2g {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw InputError(source_ + ": key '" + key + "': " + why);
  }
  YAML::Node need(const YAML::Node& n, const std::string& key, const std::string& path) const {
    if (!n.IsMap() || !n[key]) fail(path, "missing");
    return n[key];
  }
  double number(const YAML::Node& n, const std::string& path) const {
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(path, "not a finite number");
      if (std::abs(v) > kMaxCoordinate)
        fail(path, "out of range: " + std::to_string(v) + " (at most 1e6 in magnitude)");
      return v;
    } catch (const YAML::Exception&) {
      fail(path, "not a number");
    }
  }
  double positive(const YAML::Node& n, const std::string& path) const {
    const double v = number(n, path);
    if (v <= 0) fail(path, "must be positive, got " + std::to_string(v));
    return v;
  }
  std::vector<double> vec(const YAML::Node& n, std::size_t size, const std::string& path) const {
    if (!n.IsSequence() || n.size() != size) fail(path, "must be a list of " + std::to_string(size) + " numbers");
    std::vector<double> v;
    for (std::size_t i = 0; i < size; ++i) v.push_back(number(n[i], path + "[" + std::to_string(i) + "]"));
    return v;
  }

 private:
  std::string source_;
};

}  // namespace c2g
