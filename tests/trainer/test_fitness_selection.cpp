#include <gtest/gtest.h>

#include <cmath>

#include <vector>

#include "brain/skillset.hpp"
#include "evaluation/fitness.hpp"
#include "ga/evolution.hpp"
#include "ga/random.hpp"
#include "ga/selection.hpp"
#include "simplesoccer/config.hpp"

namespace {

using evaluation::FitnessFunction;
using evaluation::GameOutcome;

TEST(Fitness, GoalsScoreOneOverTwiceTheGoalsInEveryFunction) {
  // Thesis Table 4.
  for (FitnessFunction f :
       {FitnessFunction::Goals, FitnessFunction::RoboCup, FitnessFunction::SimpleSoccer}) {
    EXPECT_DOUBLE_EQ(evaluation::fitness(f, {1, 3, 500, 0}, 64), 0.5);
    EXPECT_DOUBLE_EQ(evaluation::fitness(f, {3, 9, 500, 0}, 64), 1.0 / 6);
    EXPECT_DOUBLE_EQ(evaluation::fitness(f, {10, 20, 500, 0}, 64), 0.05);
    EXPECT_DOUBLE_EQ(evaluation::fitness(f, {0, 0, 1000, 30}, 64), 1.0);  // no ball movement
  }
}

TEST(Fitness, CompositesRewardMovingTheBall) {
  EXPECT_DOUBLE_EQ(evaluation::fitness(FitnessFunction::Goals, {0, 5, 1000, 10}, 64), 1.0);
  EXPECT_DOUBLE_EQ(evaluation::fitness(FitnessFunction::RoboCup, {0, 100, 1000, 10}, 64), 0.95);     // Eq 6
  EXPECT_DOUBLE_EQ(evaluation::fitness(FitnessFunction::SimpleSoccer, {0, 1, 1000, 32}, 64), 0.75);  // Eq 7
}

TEST(Fitness, SimpleSoccerBandMatchesThesis761) {
  // On the 31 x 61 field the ball-movement band runs from the ball next to the goal (1 cell)
  // to the ball left at the far end of the centre line (15 across, 31 along): 0.508 .. 0.769.
  const double d = simplesoccer::default_config().distance_normaliser();
  EXPECT_NEAR(d, std::sqrt(16.0 * 16 + 62 * 62), 1e-12);
  EXPECT_NEAR(evaluation::fitness(FitnessFunction::SimpleSoccer, {0, 1, 10, 1.0}, d), 0.508, 0.0005);
  EXPECT_NEAR(evaluation::fitness(FitnessFunction::SimpleSoccer, {0, 1, 10, std::hypot(15.0, 31.0)}, d),
              0.769, 0.0005);
}

TEST(Selection, RouletteSlicesAreProportionalToOneOverFitness) {
  const std::vector<double> f{1.0, 0.5, 0.05};  // weights 1 : 2 : 20
  const ga::Selector s(f, {});
  ga::Rng rng(1);
  std::array<int, 3> n{};
  for (int i = 0; i < 23000; ++i) ++n[s.pick(rng)];
  EXPECT_NEAR(n[0], 1000, 150);
  EXPECT_NEAR(n[1], 2000, 200);
  EXPECT_NEAR(n[2], 20000, 300);
}

TEST(Selection, TournamentFitterWinsWithTheSelectorProbability) {
  const std::vector<double> f{0.2, 0.9};
  ga::SelectionPolicy p;
  p.method = ga::SelectionMethod::Tournament;
  const ga::Selector s(f, p);
  ga::Rng rng(2);
  int fitter = 0;
  for (int i = 0; i < 20000; ++i) fitter += s.pick(rng) == 0;
  // Both entrants are the fitter one a quarter of the time; otherwise it wins 75%.
  EXPECT_NEAR(fitter / 20000.0, 0.25 + 0.5 * 0.75, 0.02);
}

TEST(Selection, ElitesAreTheFittestShareBestFirst) {
  std::vector<double> f(40, 1.0);
  f[7] = 0.1;
  f[3] = 0.25;
  f[30] = 0.25;
  ga::SelectionPolicy p;
  p.method = ga::SelectionMethod::Elitist;
  p.elite_retention = 0.05;  // 2 of 40
  EXPECT_EQ(ga::elites(f, p), (std::vector<std::size_t>{7, 3}));
  p.method = ga::SelectionMethod::Roulette;
  EXPECT_TRUE(ga::elites(f, p).empty());
}

// A noisy evaluator: a rule set's true fitness (from its length) plus noise from the seed, as
// episodes from random starts give; it counts the evaluations it is asked for.
class NoisyEvaluator : public ga::Evaluator {
 public:
  static double truth(const ga::Chromosome& c) { return 0.4 + 0.005 * static_cast<double>(c.size() % 40); }
  void evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) override {
    for (std::size_t i = 0; i < batch.size(); ++i) {
      ga::Rng rng(batch[i].seed);
      out[i].fitness = truth(*batch[i].chromosome) + 0.4 * (ga::uniform01(rng) - 0.5);
      out[i].valid = true;
      out[i].goals = static_cast<double>(batch[i].seed % 7);
    }
    asked += batch.size();
  }
  std::size_t asked = 0;
};

// With leaders, the run's best is the mean of its evaluations: a noisy first evaluation no longer
// crowns the luckiest rule set (the winner's curse), at leaders x (evaluations - 1) more a generation.
TEST(Leaders, TheRunsBestIsTheMeanOfItsEvaluationsNotItsLuckiestOne) {
  const auto run = [](int leaders, NoisyEvaluator& evaluator) {
    ga::GaConfig g;
    g.population = 100;
    g.generations = 3;
    g.target_fitness = 0;
    g.leaders = leaders;
    g.leader_evaluations = 25;
    ga::Evolution evo(g, brain::SkillSet::chapter4(), 9);
    for (evo.evaluate(evaluator); !evo.finished(); evo.evaluate(evaluator)) evo.breed();
    return evo;
  };
  NoisyEvaluator plain, judged;
  const ga::Evolution lucky = run(0, plain), fair = run(5, judged);
  EXPECT_EQ(plain.asked, 300u);
  EXPECT_EQ(judged.asked, 300u + 3u * 5u * 24u);
  // one evaluation: the best's fitness is far below its truth; the mean of 25: near it
  EXPECT_LT(lucky.best().evaluation.fitness, NoisyEvaluator::truth(lucky.best().chromosome) - 0.12);
  EXPECT_NEAR(fair.best().evaluation.fitness, NoisyEvaluator::truth(fair.best().chromosome), 0.06);
  // and it is what those 25 evaluations give, from the seeds the run names
  ASSERT_TRUE(fair.best_seed().has_value());
  std::vector<ga::Candidate> again;
  for (int k = 0; k < 25; ++k)
    again.push_back(
        {&fair.best().chromosome, k == 0 ? *fair.best_seed() : ga::leader_seed(*fair.best_seed(), k)});
  std::vector<ga::Evaluation> each(again.size());
  NoisyEvaluator check;
  check.evaluate(again, each);
  EXPECT_EQ(ga::mean_evaluation(each).fitness, fair.best().evaluation.fitness);
  EXPECT_EQ(ga::mean_evaluation(each).goals, fair.best().evaluation.goals);
}

}  // namespace
