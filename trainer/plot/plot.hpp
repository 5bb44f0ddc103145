// Line charts as self-contained SVG, in the style of the thesis's fitness-per-generation figures.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace plot {

struct Series {
  std::string name;  // shown in the legend when not empty
  std::vector<std::pair<double, double>> points;
  std::string colour = "#1f77b4";
  double width = 1.0;
  bool dots = false;  // a scatter of points instead of a line
};

struct Chart {
  std::string title, x_label, y_label;
  double y_min = 0, y_max = 1;  // fixed so that charts of different runs compare
  std::vector<Series> series;
  bool fixed_x = false;  // use x_min, x_max instead of the data's extent
  double x_min = 0, x_max = 1;
  bool square = false;  // equal scales on both axes (the fitness ring graph)
};

std::string to_svg(const Chart& chart);

// The fitness ring graph of thesis 7.6.1: each fitness f at (f sin t, f cos t), t a random angle
// (seeded), so equal fitness values form rings about the centre.
Chart fitness_ring(const std::string& title, const std::vector<double>& fitness, unsigned long long seed);

// A qualitative palette, cycled.
const std::string& colour(std::size_t i);

}  // namespace plot
