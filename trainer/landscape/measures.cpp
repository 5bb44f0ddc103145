#include "landscape/measures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace landscape {

double mean(const std::vector<Series>& walks) {
  double sum = 0;
  std::size_t n = 0;
  for (const Series& w : walks) {
    for (double y : w) sum += y;
    n += w.size();
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double variance(const std::vector<Series>& walks) {
  const double m = mean(walks);
  double sum = 0;
  std::size_t n = 0;
  for (const Series& w : walks) {
    for (double y : w) sum += (y - m) * (y - m);
    n += w.size();
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

std::vector<double> autocorrelation(const std::vector<Series>& walks, int max_lag) {
  const double m = mean(walks);
  double denominator = 0;
  for (const Series& w : walks)
    for (double y : w) denominator += (y - m) * (y - m);
  std::vector<double> r(static_cast<std::size_t>(std::max(0, max_lag)), 0.0);
  if (denominator == 0) return r;  // a flat walk: no correlation structure to measure
  for (int k = 1; k <= max_lag; ++k) {
    double numerator = 0;
    for (const Series& w : walks)
      for (std::size_t i = 0; i + static_cast<std::size_t>(k) < w.size(); ++i)
        numerator += (w[i] - m) * (w[i + static_cast<std::size_t>(k)] - m);
    r[static_cast<std::size_t>(k - 1)] = numerator / denominator;
  }
  return r;
}

double correlation_bound(std::size_t walk_length) {
  return walk_length ? 2.0 / std::sqrt(static_cast<double>(walk_length)) : 1.0;
}

int correlation_length(const std::vector<double>& r, std::size_t walk_length) {
  const double bound = correlation_bound(walk_length);
  for (std::size_t k = 0; k < r.size(); ++k)
    if (std::abs(r[k]) < bound) return static_cast<int>(k);  // lag k+1 is the first inside
  return static_cast<int>(r.size());                         // significant at every lag computed
}

std::vector<int> symbols(const Series& walk, double eps) {
  std::vector<int> s;
  for (std::size_t i = 1; i < walk.size(); ++i) {
    const double d = walk[i] - walk[i - 1];
    s.push_back(d < -eps ? -1 : (d > eps ? 1 : 0));
  }
  return s;
}

double information_content(const Series& walk, double eps) {
  const std::vector<int> s = symbols(walk, eps);
  if (s.size() < 2) return 0.0;
  std::array<std::array<double, 3>, 3> count{};
  for (std::size_t i = 1; i < s.size(); ++i)
    count[static_cast<std::size_t>(s[i - 1] + 1)][static_cast<std::size_t>(s[i] + 1)] += 1;
  const double n = static_cast<double>(s.size());
  double h = 0;
  for (std::size_t p = 0; p < 3; ++p)
    for (std::size_t q = 0; q < 3; ++q) {
      if (p == q || count[p][q] == 0) continue;
      const double prob = count[p][q] / n;
      h -= prob * std::log(prob) / std::log(6.0);
    }
  return h;
}

double partial_information_content(const Series& walk, double eps) {
  const std::vector<int> s = symbols(walk, eps);
  if (s.empty()) return 0.0;
  std::size_t mu = 0;
  int last = 0;
  for (int x : s) {
    if (x == 0 || x == last) continue;
    ++mu;
    last = x;
  }
  return static_cast<double>(mu) / static_cast<double>(s.size());
}

double information_stability(const Series& walk) {
  double largest = 0;
  for (std::size_t i = 1; i < walk.size(); ++i) largest = std::max(largest, std::abs(walk[i] - walk[i - 1]));
  return largest;
}

double neutral_share(const Series& walk) {
  const std::vector<int> s = symbols(walk, 0.0);
  if (s.empty()) return 1.0;
  return static_cast<double>(std::count(s.begin(), s.end(), 0)) / static_cast<double>(s.size());
}

}  // namespace landscape
