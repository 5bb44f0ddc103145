// Line charts as self-contained SVG, in the style of the thesis's fitness-per-generation figures.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace run {

struct Series {
  std::string name;  // shown in the legend when not empty
  std::vector<std::pair<double, double>> points;
  std::string colour = "#1f77b4";
  double width = 1.0;
};

struct Chart {
  std::string title, x_label, y_label;
  double y_min = 0, y_max = 1;  // fixed so that charts of different runs compare
  std::vector<Series> series;
};

std::string to_svg(const Chart& chart);

// A qualitative palette, cycled.
const std::string& colour(std::size_t i);

}  // namespace run
