#pragma once
// Small charts rendered with OpenCV to PNG: line plots (loss curves), histograms and bar charts (benchmarks).
#include <string>
#include <vector>

namespace c2g {

struct Series {
  std::string name;
  std::vector<double> x, y;
};

void write_line_plot(const std::string& path, const std::string& title, const std::vector<Series>& series,
                     bool log_y = false);
// One histogram per series, overlaid, over shared bins (values taken from Series::y).
void write_histogram(const std::string& path, const std::string& title, const std::vector<Series>& series, int bins,
                     bool log_x = false);
// Bars with error bars: one bar per label, height = mean, whisker = standard deviation.
void write_bar_chart(const std::string& path, const std::string& title, const std::vector<std::string>& labels,
                     const std::vector<double>& mean, const std::vector<double>& stddev, bool log_y = false);

}  // namespace c2g
