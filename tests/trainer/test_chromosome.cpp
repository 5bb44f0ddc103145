#include <gtest/gtest.h>

#include "brain/rule_text.hpp"
#include "ga/chromosome.hpp"
#include "ga/operators.hpp"
#include "support/source_path.hpp"

namespace {

using namespace brain;
using ga::Chromosome;

Premise P(Object o, bool negated, Term t, Connector c) { return {o, negated, t, c}; }
Consequent C(Action a, std::optional<Direction> d, std::optional<Power> p) { return {a, d, p}; }

TEST(Chromosome, DecodesThesisFigure27) {
  const Chromosome c{
      P(Object::Ball, false, Term::Left, Connector::And), P(Object::Ball, false, Term::At, Connector::Or),
      P(Object::Goal, true, Term::Far, Connector::Or), C(Action::Dribble, std::nullopt, Power::Low)};
  EXPECT_EQ(to_text(ga::decode(c)),
            "if (Ball is Left and Ball is At) or\n   Goal is not Far\nthen Dribble Low\n");
}

TEST(Chromosome, DecodesThesisFigure28) {
  const Chromosome c{P(Object::Ball, false, Term::Near, Connector::Or),
                     P(Object::Ball, true, Term::Far, Connector::And),
                     P(Object::Goal, false, Term::Near, Connector::And),
                     C(Action::RunTowardBall, std::nullopt, Power::Low),
                     P(Object::Ball, false, Term::At, Connector::And),
                     P(Object::Goal, false, Term::VeryNear, Connector::Or),
                     C(Action::KickTowardGoal, std::nullopt, Power::MediumPower),
                     P(Object::Ball, false, Term::Left, Connector::And),
                     C(Action::Turn, Direction::Left, std::nullopt)};
  const RuleSet expected = parse_rules(
      "if Ball is Near or Ball is not Far and Goal is Near then RunTowardBall Low\n"
      "if Ball is At and Goal is VeryNear then KickTowardGoal MediumPower\n"
      "if Ball is Left then Turn Left\n",
      "figure 28");
  EXPECT_EQ(ga::decode(c), expected);
}

TEST(Chromosome, EncodingARuleSetDecodesToItAgain) {
  for (const char* name : {"thesis-robocup.rules", "thesis-simplesoccer.rules"}) {
    const RuleSet rs = load_rules(test_support::source_path("rulesets/") + name);
    EXPECT_EQ(ga::decode(ga::encode(rs)), rs) << name;
  }
}

TEST(Chromosome, RulesWithoutPremisesAndTrailingPremisesAreDropped) {
  // Thesis Figure 79: p p c p c c p p p c p p c gives 5 rules, 4 valid.
  const Premise p = P(Object::Ball, false, Term::Near, Connector::And);
  const Consequent c = C(Action::Dash, std::nullopt, Power::Low);
  const Chromosome fig79{p, p, c, p, c, c, p, p, p, c, p, p, c};
  EXPECT_EQ(ga::decode(fig79).rules.size(), 4u);
  EXPECT_EQ(ga::shape(fig79).rules, 5);
  EXPECT_EQ(ga::shape(fig79).valid_rules, 4);
  EXPECT_TRUE(ga::decode(Chromosome{c, c}).rules.empty());
  EXPECT_EQ(ga::decode(Chromosome{p, c, p, p}).rules.size(), 1u);
}

TEST(Chromosome, RandomInitialisationFollowsThesis73) {
  const ga::Alphabet alphabet(SkillSet::chapter4());
  ga::Rng rng(3);
  int premises = 0, genes = 0, min_len = 1000, max_len = 0;
  for (int i = 0; i < 2000; ++i) {
    const Chromosome c = ga::random_chromosome(rng, alphabet, 64);
    ASSERT_TRUE(ga::is_consequent(c.back()));
    min_len = std::min<int>(min_len, static_cast<int>(c.size()));
    max_len = std::max<int>(max_len, static_cast<int>(c.size()));
    for (std::size_t k = 0; k + 1 < c.size(); ++k) premises += !ga::is_consequent(c[k]);
    genes += static_cast<int>(c.size()) - 1;
  }
  EXPECT_EQ(min_len, 2);
  EXPECT_EQ(max_len, 64);
  EXPECT_NEAR(static_cast<double>(premises) / genes, 0.95, 0.01);
}

TEST(Chromosome, AlphabetsFollowTheSkillSet) {
  // Thesis 7.3: 136 premises without VISIBLE, 140 with it; Table 18: 209 consequents for every
  // skill with the added directions and Hunt in native mode, 135 for Turn, Dash and Kick alone.
  EXPECT_EQ(ga::Alphabet(SkillSet::chapter4()).premises.size(), 68u);  // connectors drawn apart: 136 / 2
  SkillSet all = SkillSet::full(Mode::Native);
  EXPECT_EQ(ga::Alphabet(all).premises.size(), 70u + 34u);  // and the Opponent's 17 sets, negated or not
  all.opponent_premise = false;
  EXPECT_EQ(ga::Alphabet(all).premises.size(), 70u);
  EXPECT_EQ(ga::Alphabet(all).consequents.size(), 209u + 7u);  // and Shoot at seven powers
  all.actions[static_cast<std::size_t>(Action::Shoot)] = false;
  EXPECT_EQ(ga::Alphabet(all).consequents.size(), 209u);
  SkillSet base;
  base.mode = Mode::Native;
  for (Action a : {Action::Turn, Action::Dash, Action::Kick})
    base.actions[static_cast<std::size_t>(a)] = true;
  EXPECT_EQ(ga::Alphabet(base).consequents.size(), 135u);
  // Emulation mode, the ten actions of Table 2: 9 turns, 8 x 7 powered actions, DoNothing.
  EXPECT_EQ(ga::Alphabet(SkillSet::chapter4()).consequents.size(), 9u + 8u * 7u + 1u);
}

TEST(Chromosome, GenesRoundTripThroughText) {
  const ga::Alphabet alphabet(SkillSet::full(Mode::Native));
  ga::Rng rng(5);
  for (int i = 0; i < 200; ++i)
    for (const ga::Gene& g : ga::random_chromosome(rng, alphabet, 64))
      EXPECT_EQ(ga::parse_gene(ga::gene_text(g), "here"), g);
  EXPECT_THROW(ga::parse_gene("P Ball maybe Near and", "file:3"), std::runtime_error);
  EXPECT_THROW(ga::parse_gene("C Fly - Low", "file:4"), std::runtime_error);
}

// Distinct genes: the object tells the parent, term and qualifier the position.
Chromosome numbered(int n, int from, Object o = Object::Ball) {
  Chromosome c;
  for (int i = from; i < from + n; ++i)
    c.push_back(P(o, i >= kTermCount, static_cast<Term>(i % kTermCount), Connector::And));
  return c;
}

TEST(Operators, CutAndSpliceSwapsTailsCutAtEachParentsOwnPoint) {
  const Chromosome a = numbered(7, 0), b = numbered(9, 7);
  ga::Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    auto [x, y] = ga::crossover(rng, a, b, ga::CrossoverMethod::OnePoint, 64);
    EXPECT_EQ(x.size() + y.size(), a.size() + b.size());  // nothing lost or invented (Figure 4)
    // x = head of a + tail of b: its prefix comes from a, then it continues in b.
    std::size_t k = 0;
    while (k < x.size() && k < a.size() && x[k] == a[k]) ++k;
    for (std::size_t j = k; j < x.size(); ++j) EXPECT_EQ(x[j], b[b.size() - (x.size() - j)]);
  }
}

TEST(Operators, ChildrenAreTruncatedToTheMaximumLength) {
  const Chromosome a = numbered(60, 0), b = numbered(60, 3);
  ga::Rng rng(2);
  for (auto method : {ga::CrossoverMethod::OnePoint, ga::CrossoverMethod::TwoPoint})
    for (int i = 0; i < 200; ++i) {
      auto [x, y] = ga::crossover(rng, a, b, method, 64);
      EXPECT_LE(x.size(), 64u);
      EXPECT_LE(y.size(), 64u);
    }
}

TEST(Operators, TwoPointExchangesMiddleSegments) {
  const Chromosome a = numbered(10, 0, Object::Ball), b = numbered(12, 0, Object::Goal);
  ga::Rng rng(4);
  for (int i = 0; i < 200; ++i) {
    auto [x, y] = ga::crossover(rng, a, b, ga::CrossoverMethod::TwoPoint, 64);
    EXPECT_EQ(x.size() + y.size(), a.size() + b.size());
    // x = a[..a1) + b[b1..b2) + a[a2..): the genes of a keep their order, those of b are contiguous.
    std::vector<std::size_t> from_a, from_b;
    for (std::size_t k = 0; k < x.size(); ++k) {
      const auto& p = std::get<Premise>(x[k]);
      (p.object == Object::Ball ? from_a : from_b).push_back(k);
    }
    if (from_b.empty()) continue;  // an empty middle segment of b
    for (std::size_t k = 1; k < from_b.size(); ++k) EXPECT_EQ(from_b[k], from_b[k - 1] + 1);
    const std::size_t prefix = from_b.front();
    for (std::size_t k = 0; k < prefix; ++k) EXPECT_EQ(x[k], a[k]);
    for (std::size_t k = prefix + from_b.size(), j = a.size() - (x.size() - k); k < x.size(); ++k, ++j)
      EXPECT_EQ(x[k], a[j]);
  }
}

TEST(Operators, MutationChangesGenesButNeverTheirKind) {
  const ga::Alphabet alphabet(SkillSet::chapter4());
  ga::Rng rng(9);
  for (int i = 0; i < 200; ++i) {
    const Chromosome original = ga::random_chromosome(rng, alphabet, 64);
    Chromosome m = original;
    ga::mutate(rng, m, alphabet, 3);
    ASSERT_EQ(m.size(), original.size());
    int changed = 0;
    for (std::size_t k = 0; k < m.size(); ++k) {
      EXPECT_EQ(ga::is_consequent(m[k]), ga::is_consequent(original[k]));
      changed += !(m[k] == original[k]);
    }
    EXPECT_LE(changed, 3);
  }
}

TEST(Operators, MutationRateAndProbability) {
  const ga::Alphabet alphabet(SkillSet::chapter4());
  ga::Rng rng(10);
  int mutated = 0;
  for (int i = 0; i < 4000; ++i) {
    const Chromosome original = numbered(40, 0);
    Chromosome m = original;
    ga::maybe_mutate(rng, m, alphabet, {0.10, 0.35});
    mutated += !(m == original);
  }
  EXPECT_NEAR(mutated / 4000.0, 0.35, 0.03);  // a few mutations may redraw the same gene
}

}  // namespace
