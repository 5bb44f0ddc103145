// Statistics the landscape and model studies report beside the walk measures: per-walk
// summaries, the isotropy test of thesis 7.6.3 and rank correlation (thesis 4.7.3).
#pragma once

#include <vector>

#include "landscape/measures.hpp"

namespace landscape {

// The measures of one walk on its own (the per-walk rows of a walk summary).
struct WalkMeasures {
  double mean = 0, variance = 0, r1 = 0, eps_star = 0, h0 = 0, m0 = 0, neutral = 0;
  int cl = 0;
};
WalkMeasures measure_walk(const Series& walk, int max_lag);

// The standard error of a walk's r(1) by batch means: the walk is cut into 10 blocks and the
// spread of their r(1) values estimates it, which accounts for the correlation along the walk
// (1/sqrt(N) would not). 0 for walks shorter than 30 points.
double batch_standard_error(const Series& walk);

// Isotropy (thesis 7.6.3): each walk's r(1) against the pooled r(1), in its standard errors.
// A walk 3 or more standard errors away makes the landscape look anisotropic from there.
struct IsotropyRow {
  double r1 = 0, standard_error = 0, difference = 0;
};
struct Isotropy {
  std::vector<IsotropyRow> walks;
  bool isotropic = true;
};
Isotropy isotropy(const std::vector<Series>& walks, const std::vector<WalkMeasures>& per_walk,
                  double pooled_r1);

// Spearman's rho with average ranks for ties; 0 when a column is constant or shorter than 2.
double spearman(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace landscape
