// Fitness-landscape measures of a random walk's fitness series (thesis 2.4.1).
//
// Autocorrelation (Weinberger, Equation 1): r(k) = sum_{i<=N-k} (Y_i - m)(Y_{i+k} - m) /
// sum_i (Y_i - m)^2. Several walks are pooled around one grand mean m (sums over all walks):
// centring each walk on its own mean would bias r toward 0.
//
// Correlation length (Hordijk, as the thesis's prose says): one less than the first lag k at
// which |r(k)| falls inside the two-standard-error band 2 / sqrt(N), N the length of one walk;
// that is, the largest lag at which the correlation is still significant.
//
// Information content (Vassilev, Equations 3-4): S(eps) has one symbol per step, -1, 0 or 1 as
// the step's fitness difference is below -eps, within [-eps, eps] (neutral: "at most eps"),
// or above eps. H(eps) = -sum_{p != q} P[pq] log6 P[pq], P[pq] = n[pq] / n, n[pq] the number of
// adjacent symbol pairs pq and n the length of S. M(eps) = mu / n, mu the length of S'(eps):
// S without zeros and without repeats. The information stability eps* is the smallest eps
// for which S' is empty; with neutral meaning "at most eps" it is the largest |difference|.
#pragma once

#include <vector>

namespace landscape {

using Series = std::vector<double>;

// r(1..max_lag) of the pooled walks (all of the same length).
std::vector<double> autocorrelation(const std::vector<Series>& walks, int max_lag);
double correlation_bound(std::size_t walk_length);  // 2 / sqrt(N)
int correlation_length(const std::vector<double>& r, std::size_t walk_length);

// The symbol string S(eps) of one walk.
std::vector<int> symbols(const Series& walk, double eps);

double information_content(const Series& walk, double eps);          // H(eps)
double partial_information_content(const Series& walk, double eps);  // M(eps)
double information_stability(const Series& walk);                    // eps*
double neutral_share(const Series& walk);  // the share of steps with no fitness change

double mean(const std::vector<Series>& walks);
double variance(const std::vector<Series>& walks);  // population variance about the grand mean

}  // namespace landscape
