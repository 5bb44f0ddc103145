#include "landscape/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace landscape {
namespace {

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k)
      r[order[k]] = (static_cast<double>(i + j) / 2.0) + 1;  // ties share the mean rank
    i = j + 1;
  }
  return r;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n,
               mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

}  // namespace

WalkMeasures measure_walk(const Series& s, int max_lag) {
  const std::vector<Series> one{s};
  WalkMeasures m;
  m.mean = mean(one);
  m.variance = variance(one);
  const auto r = autocorrelation(one, max_lag);
  m.r1 = r.empty() ? 0 : r[0];
  m.cl = correlation_length(r, s.size());
  m.eps_star = information_stability(s);
  m.h0 = information_content(s, 0);
  m.m0 = partial_information_content(s, 0);
  m.neutral = neutral_share(s);
  return m;
}

double batch_standard_error(const Series& walk) {
  constexpr std::size_t kBlocks = 10;
  const std::size_t len = walk.size() / kBlocks;
  if (len < 3) return 0;
  std::vector<double> r1;
  for (std::size_t b = 0; b < kBlocks; ++b) {
    const Series block(walk.begin() + static_cast<long>(b * len),
                       walk.begin() + static_cast<long>((b + 1) * len));
    r1.push_back(autocorrelation({block}, 1)[0]);
  }
  double m = 0, v = 0;
  for (double x : r1) m += x / kBlocks;
  for (double x : r1) v += (x - m) * (x - m) / (kBlocks - 1);
  return std::sqrt(v / kBlocks);
}

Isotropy isotropy(const std::vector<Series>& walks, const std::vector<WalkMeasures>& per_walk,
                  double pooled_r1) {
  Isotropy out;
  double worst = 0;
  for (std::size_t w = 0; w < walks.size(); ++w) {
    const double se = batch_standard_error(walks[w]);
    const double z = se > 0 ? std::abs(per_walk[w].r1 - pooled_r1) / se : 0;
    worst = std::max(worst, z);
    out.walks.push_back({per_walk[w].r1, se, z});
  }
  out.isotropic = worst < 3;
  return out;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 2) return 0;
  return pearson(ranks(a), ranks(b));
}

}  // namespace landscape
