// The landscape measures on series with known answers, and the random walk's guarantees.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/experiment.hpp"
#include "ga/random.hpp"
#include "landscape/measures.hpp"
#include "landscape/walk.hpp"
#include "support/source_path.hpp"

namespace {

using landscape::Series;

TEST(Measures, AConstantSeriesIsFlat) {
  const Series flat(1000, 0.75);
  EXPECT_EQ(landscape::information_content(flat, 0), 0.0);
  EXPECT_EQ(landscape::partial_information_content(flat, 0), 0.0);
  EXPECT_EQ(landscape::information_stability(flat), 0.0);
  EXPECT_EQ(landscape::neutral_share(flat), 1.0);
  EXPECT_EQ(landscape::variance({flat}), 0.0);
  for (double r : landscape::autocorrelation({flat}, 10)) EXPECT_EQ(r, 0.0);
}

TEST(Measures, AStrictlyAlternatingSeriesIsMaximallyMultimodal) {
  Series zigzag;
  for (int i = 0; i < 1000; ++i) zigzag.push_back(i % 2 ? 0.5 : 1.0);
  EXPECT_DOUBLE_EQ(landscape::partial_information_content(zigzag, 0), 1.0);
  // Only the blocks (1,-1) and (-1,1) occur, each in half the places: H = log6 2.
  EXPECT_NEAR(landscape::information_content(zigzag, 0), std::log(2.0) / std::log(6.0), 1e-3);
  EXPECT_NEAR(landscape::autocorrelation({zigzag}, 1)[0], -1.0, 1e-2);
  EXPECT_DOUBLE_EQ(landscape::information_stability(zigzag), 0.5);
  // Neutral means "at most eps": at eps = eps* the walk is flat.
  EXPECT_EQ(landscape::partial_information_content(zigzag, 0.5), 0.0);
  EXPECT_EQ(landscape::partial_information_content(zigzag, 0.49), 1.0);
}

TEST(Measures, AnAr1SeriesHasItsKnownAutocorrelation) {
  ga::Rng rng(3);
  const double phi = 0.7;
  std::vector<Series> walks(4);
  for (Series& s : walks) {
    double y = 0;
    for (int i = 0; i < 50000; ++i) {
      // Standard normal by Box-Muller from the portable uniform.
      const double u1 = 1 - ga::uniform01(rng), u2 = ga::uniform01(rng);
      y = phi * y + std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
      s.push_back(y);
    }
  }
  const auto r = landscape::autocorrelation(walks, 20);
  EXPECT_NEAR(r[0], phi, 0.01);
  EXPECT_NEAR(r[1], phi * phi, 0.015);
  // r(k) = 0.7^k falls below 2/sqrt(50000) = 0.0089 first at k = 14: correlation length 13.
  EXPECT_NEAR(landscape::correlation_length(r, 50000), 13, 1);
}

TEST(Measures, PoolingUsesOneGrandMean) {
  // Two flat walks at different levels: each alone has no variance, but pooled around the
  // grand mean they are perfectly correlated within each walk.
  const std::vector<Series> walks{Series(100, 0.5), Series(100, 1.0)};
  EXPECT_NEAR(landscape::autocorrelation(walks, 1)[0], 0.99, 1e-9);
}

TEST(Measures, InformationContentCountsBlocksOverTheStringLength) {
  // Differences +, 0, -, +: S = 1 0 -1 1, blocks (1,0), (0,-1), (-1,1), n = 4.
  const Series s{0.5, 0.6, 0.6, 0.5, 0.9};
  EXPECT_NEAR(landscape::information_content(s, 0), -3 * 0.25 * std::log(0.25) / std::log(6.0), 1e-12);
  EXPECT_DOUBLE_EQ(landscape::partial_information_content(s, 0), 3.0 / 4.0);  // S' = 1 -1 1
  EXPECT_DOUBLE_EQ(landscape::neutral_share(s), 0.25);
}

TEST(Walk, IsReproducibleAndIndependentOfThreads) {
  experiment::Experiment e =
      experiment::load_experiment(test_support::source_path("trainer/configs/chapter7/exp01.yaml"));
  const landscape::WalkSettings w{3, 300, 9};
  evaluation::SimpleSoccerEvaluator threads1(e.setup, 1), threads2(e.setup, 2);
  const auto one = landscape::random_walks(e.ga, e.skills, threads1, w, 1);
  const auto two = landscape::random_walks(e.ga, e.skills, threads2, w, 2);
  ASSERT_EQ(one.size(), 3u);
  for (std::size_t k = 0; k < one.size(); ++k) {
    ASSERT_EQ(one[k].size(), 300u);
    for (std::size_t i = 0; i < one[k].size(); ++i) EXPECT_EQ(one[k][i].fitness, two[k][i].fitness);
  }
  // Different walks go different ways.
  std::vector<double> a, b;
  for (const auto& s : one[0]) a.push_back(s.fitness);
  for (const auto& s : one[1]) b.push_back(s.fitness);
  EXPECT_NE(a, b);
}

}  // namespace
