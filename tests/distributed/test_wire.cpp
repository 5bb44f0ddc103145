// The messages between ranks: what is sent is what arrives, and a damaged message is an error
// that says what was wrong, never a wild read.
#include <gtest/gtest.h>

#include "distributed/wire.hpp"
#include "experiment/experiment.hpp"
#include "ga/chromosome.hpp"
#include "support/error_of.hpp"
#include "support/source_path.hpp"

namespace {

using distributed::Bytes;

std::vector<ga::Chromosome> random_population(int n, std::uint64_t seed) {
  ga::Rng rng(seed);
  const ga::Alphabet alphabet(brain::SkillSet::chapter4());
  std::vector<ga::Chromosome> out;
  for (int i = 0; i < n; ++i) out.push_back(ga::random_chromosome(rng, alphabet, 64));
  out.push_back({});  // an empty chromosome travels too
  return out;
}

TEST(Wire, ChunksArriveAsSent) {
  const auto population = random_population(50, 3);
  std::vector<ga::Candidate> batch;
  for (std::size_t i = 0; i < population.size(); ++i) batch.push_back({&population[i], 1000 + i});
  const distributed::Chunk c = distributed::decode_chunk(distributed::encode_chunk(7, 40, batch));
  EXPECT_EQ(c.setup, 7u);
  EXPECT_EQ(c.first, 40u);
  EXPECT_EQ(c.chromosomes, population);
  ASSERT_EQ(c.seeds.size(), population.size());
  EXPECT_EQ(c.seeds.back(), 1000 + population.size() - 1);
}

TEST(Wire, RecordsArriveAsSent) {
  distributed::Records r;
  r.first = 12;
  r.evaluations = {{0.25, true, 2, 7, 1000, 0.5}, {1.0, false, 0, 0, 0, 0}};
  robocup::EpisodeLog log;
  log.seed = 99;
  log.result = {3, 11, 400, robocup::EpisodeEnd::Lost, -12.5, 3.25, 2, 30.5, 8.25};
  log.fitness = 0.125;
  r.episodes = {{log, log}, {}};
  const distributed::Records back = distributed::decode_records(distributed::encode(r));
  EXPECT_EQ(back.first, 12u);
  ASSERT_EQ(back.evaluations.size(), 2u);
  EXPECT_EQ(back.evaluations[0].fitness, 0.25);
  EXPECT_TRUE(back.evaluations[0].valid);
  EXPECT_EQ(back.evaluations[0].kicks, 7);
  EXPECT_EQ(back.evaluations[0].min_ball_goal_distance, 0.5);
  EXPECT_FALSE(back.evaluations[1].valid);
  ASSERT_EQ(back.episodes.size(), 2u);
  ASSERT_EQ(back.episodes[0].size(), 2u);
  EXPECT_EQ(back.episodes[0][1].result.end, robocup::EpisodeEnd::Lost);
  EXPECT_EQ(back.episodes[0][1].result.start_x, -12.5);
  EXPECT_EQ(back.episodes[0][1].result.shots, 2);
  EXPECT_EQ(back.episodes[0][1].result.start_to_goal, 30.5);
  EXPECT_EQ(back.episodes[0][1].result.closest_to_goal, 8.25);
  EXPECT_EQ(back.episodes[0][1].fitness, 0.125);
  EXPECT_TRUE(back.episodes[1].empty());
}

// A worker rebuilds the experiment from its texts: the same settings, to the last key.
TEST(Wire, ExperimentsTravelWhole) {
  for (const char* file :
       {"trainer/configs/chapter4/table5.yaml", "trainer/configs/chapter6/skills/exp03.yaml",
        "trainer/configs/chapter5/table7.yaml", "trainer/configs/opponents/keeper-defender.yaml"}) {
    const experiment::Experiment e = experiment::load_experiment(test_support::source_path(file));
    const distributed::Setup s = distributed::decode_setup(
        distributed::encode(distributed::setup_of(e, 5, 3, rcss::Isolation::Required)));
    EXPECT_EQ(s.id, 5u);
    EXPECT_EQ(s.threads, 3);
    EXPECT_EQ(s.isolation, rcss::Isolation::Required);  // the worker keeps the command's choice
    const experiment::Experiment back = distributed::experiment_of(s);
    EXPECT_EQ(experiment::to_yaml(back, "m", "s"), experiment::to_yaml(e, "m", "s")) << file;
    EXPECT_EQ(back.membership_text, e.membership_text) << file;
    EXPECT_EQ(back.simulator_text, e.simulator_text) << file;
    EXPECT_EQ(back.robocup.options_text, e.robocup.options_text) << file;
  }
}

// A worker's ready message says where its servers listen, so rank 0 can warn about it.
TEST(Wire, AReadyMessageCarriesItsIsolation) {
  const distributed::Ready r =
      distributed::decode_ready(distributed::encode(distributed::Ready{4, "none (EPERM)"}));
  EXPECT_EQ(r.threads, 4);
  EXPECT_EQ(r.isolation, "none (EPERM)");
}

TEST(Wire, DamagedMessagesAreNamedErrors) {
  const auto population = random_population(3, 4);
  std::vector<ga::Candidate> batch;
  for (const auto& c : population) batch.push_back({&c, 1});
  const Bytes chunk = distributed::encode_chunk(1, 0, batch);
  // Cut anywhere, it ends early.
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, chunk.size() / 2, chunk.size() - 1}) {
    const Bytes part(chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(cut));
    const std::string e = test_support::error_of([&] { distributed::decode_chunk(part); });
    EXPECT_NE(e.find("damaged chunk message"), std::string::npos) << e;
    EXPECT_NE(e.find("it ends early"), std::string::npos) << e;
  }
  // One byte too many.
  Bytes longer = chunk;
  longer.push_back(0);
  EXPECT_NE(test_support::error_of([&] { distributed::decode_chunk(longer); }).find("1 bytes left over"),
            std::string::npos);
  // An allele out of range: the first gene's kind byte follows setup, first, count, seed, genes.
  Bytes bad = chunk;
  bad[5 * 8] = 9;
  EXPECT_NE(test_support::error_of([&] { distributed::decode_chunk(bad); }).find("value 9 out of range"),
            std::string::npos);
  // A count no honest message has fails before anything is allocated.
  Bytes huge(24, 0xff);
  EXPECT_NE(test_support::error_of([&] { distributed::decode_chunk(huge); }).find("count"),
            std::string::npos);
  EXPECT_NE(test_support::error_of([&] { distributed::decode_records(Bytes(8, 0)); }).find("damaged records"),
            std::string::npos);
  EXPECT_NE(test_support::error_of([&] { distributed::decode_setup(Bytes(3, 0)); }).find("damaged setup"),
            std::string::npos);
}

}  // namespace
