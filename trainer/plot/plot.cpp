#include "plot/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "brain/text_io.hpp"

namespace plot {
namespace {

constexpr double kWidth = 720, kHeight = 440;
constexpr double kLeft = 70, kRight = 170, kTop = 40, kBottom = 55;

std::string fmt(double v) { return brain::format_number(v, 4); }

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

// About five round tick values covering [lo, hi].
std::vector<double> ticks(double lo, double hi) {
  const double span = hi > lo ? hi - lo : 1;
  const double raw = span / 5;
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> out;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) out.push_back(v);
  return out;
}

}  // namespace

const std::string& colour(std::size_t i) {
  static const std::array<std::string, 10> palette{"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                                   "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  return palette[i % palette.size()];
}

std::string to_svg(const Chart& c) {
  double x_min = 0, x_max = 1;
  bool any = false;
  for (const Series& s : c.series)
    for (const auto& [x, y] : s.points) {
      x_min = any ? std::min(x_min, x) : x;
      x_max = any ? std::max(x_max, x) : x;
      any = true;
    }
  if (c.fixed_x) {
    x_min = c.x_min;
    x_max = c.x_max;
  }
  if (x_max <= x_min) x_max = x_min + 1;
  const double ph = kHeight - kTop - kBottom;
  const double pw = c.square ? ph : kWidth - kLeft - kRight;
  auto px = [&](double x) { return kLeft + (x - x_min) / (x_max - x_min) * pw; };
  auto py = [&](double y) {
    return kTop + (1 - (std::clamp(y, c.y_min, c.y_max) - c.y_min) / (c.y_max - c.y_min)) * ph;
  };

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << kLeft + pw / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
    << escape(c.title) << "</text>\n";
  for (double t : ticks(c.y_min, c.y_max)) {
    o << "<line x1=\"" << kLeft << "\" x2=\"" << kLeft + pw << "\" y1=\"" << py(t) << "\" y2=\"" << py(t)
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << kLeft - 6 << "\" y=\"" << py(t) + 4
      << "\" text-anchor=\"end\">" << fmt(t) << "</text>\n";
  }
  for (double t : ticks(x_min, x_max))
    o << "<text x=\"" << px(t) << "\" y=\"" << kTop + ph + 18 << "\" text-anchor=\"middle\">" << fmt(t)
      << "</text>\n";
  o << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << kLeft + pw / 2 << "\" y=\"" << kHeight - 12 << "\" text-anchor=\"middle\">"
    << escape(c.x_label) << "</text>\n";
  o << "<text transform=\"translate(18," << kTop + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << escape(c.y_label) << "</text>\n";
  int legend = 0;
  for (const Series& s : c.series) {
    if (s.points.empty()) continue;
    if (s.dots) {
      o << "<g fill=\"" << s.colour << "\">";
      for (const auto& [x, y] : s.points)
        o << "<circle cx=\"" << fmt(px(x)) << "\" cy=\"" << fmt(py(y)) << "\" r=\"" << s.width << "\"/>";
      o << "</g>\n";
    } else {
      o << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"" << s.width
        << "\" points=\"";
      for (const auto& [x, y] : s.points) o << fmt(px(x)) << ',' << fmt(py(y)) << ' ';
      o << "\"/>\n";
    }
    if (s.name.empty()) continue;
    const double ly = kTop + 10 + 18 * legend++;
    o << "<line x1=\"" << kLeft + pw + 12 << "\" x2=\"" << kLeft + pw + 32 << "\" y1=\"" << ly << "\" y2=\""
      << ly << "\" stroke=\"" << s.colour << "\" stroke-width=\"" << std::max(2.0, s.width)
      << "\"/>\n<text x=\"" << kLeft + pw + 38 << "\" y=\"" << ly + 4 << "\">" << escape(s.name)
      << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

Chart fitness_ring(const std::string& title, const std::vector<double>& fitness, unsigned long long seed) {
  std::mt19937_64 rng(seed);
  Series dots{"", {}, "#1f77b4", 1.2, true};
  for (double f : fitness) {
    const double t = 2 * 3.14159265358979323846 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
    dots.points.emplace_back(f * std::sin(t), f * std::cos(t));
  }
  Chart c{title, "f sin(theta)", "f cos(theta)", -1, 1, {std::move(dots)}};
  c.fixed_x = true;
  c.x_min = -1;
  c.x_max = 1;
  c.square = true;
  return c;
}

}  // namespace plot
