#pragma once
// Order statistics of the benchmarks' samples (NaN for an empty sample).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace c2g::tool {

// Linear interpolation between closest ranks; p in [0, 1].
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}
inline double median(const std::vector<double>& v) { return percentile(v, 0.5); }
inline double mean(const std::vector<double>& v) {
  return v.empty() ? NAN : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
inline double stddev(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// Three significant digits for tables; "n/a" for NaN.
inline std::string num(double v, int prec = 3) {
  if (std::isnan(v)) return "n/a";
  std::ostringstream o;
  o.precision(prec);
  o << v;
  return o.str();
}

}  // namespace c2g::tool
