// The task against a goalkeeper and defenders in SimpleSoccer (evaluation/opposed_game.hpp,
// simplesoccer/opponents.hpp): the starts of rcssserver's episodes, the controllers, the ends.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "brain/rule_text.hpp"
#include "evaluation/opposed_game.hpp"
#include "evaluation/simplesoccer_body.hpp"
#include "evaluation/simplesoccer_evaluator.hpp"
#include "experiment/experiment.hpp"
#include "ga/chromosome.hpp"
#include "support/shell.hpp"
#include "support/source_path.hpp"

namespace {

using evaluation::EpisodeEnd;
namespace ss = simplesoccer;

experiment::Experiment task(const std::string& name = "simplesoccer-keeper-defender") {
  return experiment::load_experiment(
      test_support::source_path("trainer/configs/opponents/" + name + ".yaml"));
}

brain::RuleSet rules(const experiment::Experiment& e, const std::string& text) {
  return brain::parse_rules(text, "test rules", e.skills);
}

// Ends of `n` episodes of `text` (the Table 5 champion's Goto Ball default) with these controllers.
std::map<EpisodeEnd, int> ends(const experiment::Experiment& e, const brain::RuleSet& r,
                               const ss::OpponentParams& params, int n, int* goals = nullptr,
                               int* shots = nullptr) {
  const brain::Engine engine(r, e.setup.player.membership, e.setup.player.engine);
  skills::Player player(engine, e.setup.player.default_action, 1);
  ss::Game game(e.setup.simulator, 1, e.setup.opposition.count(), 0);
  std::map<EpisodeEnd, int> out;
  for (int k = 0; k < n; ++k) {
    const evaluation::OpposedOutcome o =
        evaluation::play_opposed(game, player, evaluation::game_seed(3, k), e.setup.opposition, params);
    ++out[o.end];
    if (goals) *goals += o.game.goals;
    if (shots) *shots += o.game.shots;
    EXPECT_LE(o.game.min_ball_goal_distance, o.game.start_ball_goal_distance);
    EXPECT_EQ(o.game.lost, o.end == EpisodeEnd::Caught || o.end == EpisodeEnd::Lost);
  }
  return out;
}

const char* kChampion = "rulesets/table5-champion.rules";

// One seed, one attack, in both worlds: the grid holds rcssserver's start, cell by metre.
TEST(OpposedGame, TheSameSeedStartsTheSameAttackAsOnRcssserver) {
  const experiment::Experiment e = task();
  ss::Game game(e.setup.simulator, 1, 2, 0);
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    evaluation::start_opposed(game, seed, e.setup.opposition);
    const evaluation::Placement at = evaluation::start_placement(seed, e.setup.opposition.start, 2);
    EXPECT_EQ(game.player_cell(0), evaluation::grid_cell(e.setup.simulator, at.x, at.y));
    EXPECT_EQ(game.ball(), (ss::Cell{game.player_cell(0).x + 1, game.player_cell(0).y}));
    EXPECT_TRUE(game.kickable(0));
    EXPECT_EQ(game.player_cell(1),
              evaluation::grid_cell(e.setup.simulator, at.opponents[0].first, at.opponents[0].second));
    EXPECT_GE(game.player_cell(1).x, 102);  // on the goal line's middle
    EXPECT_GT(game.player_cell(2).x, game.ball().x);
  }
  EXPECT_EQ(evaluation::grid_cell(e.setup.simulator, 0, 0), (ss::Cell{52, 34}));
  EXPECT_EQ(evaluation::grid_cell(e.setup.simulator, 52.5, -34), (ss::Cell{104, 0}));
}

// A player that never touches the ball: a defender that runs at the ball (gap 0) takes it and
// keeps it (lost), or clears it upfield (back in our half, or into touch), as its clear
// probability says.
TEST(OpposedGame, TheDefenderWinsTheBallAndHoldsOrClearsIt) {
  const experiment::Experiment e = task();
  const brain::RuleSet idle = rules(e, "if Ball is VeryFar then DoNothing\n");
  experiment::Experiment still = e;
  still.setup.player.default_action = skills::DefaultAction::None;
  ss::OpponentParams holds = e.setup.opponents;
  holds.defender_gap = 0;
  ss::OpponentParams clears = holds;
  holds.clear_probability = 0;
  clears.clear_probability = 1;
  const auto held = ends(still, idle, holds, 30);
  EXPECT_EQ(held.count(EpisodeEnd::Lost) ? held.at(EpisodeEnd::Lost) : 0, 30);
  const auto cleared = ends(still, idle, clears, 30);
  EXPECT_EQ(cleared.count(EpisodeEnd::Lost), 0u);
  const auto n = [&](EpisodeEnd end) { return cleared.count(end) ? cleared.at(end) : 0; };
  EXPECT_GE(n(EpisodeEnd::OutOfHalf) + n(EpisodeEnd::BallOut), 25);  // cleared upfield or into touch
  EXPECT_GT(n(EpisodeEnd::OutOfHalf), 10);
}

// helios-base's defender waits goal side of a ball at the attacker's feet, `defender_gap` cells
// off on its way to goal, and goes for it when it can get there within `defender_reach` ticks of
// the attacker: a ball left alone 2 cells ahead of the defender is taken.
TEST(OpposedGame, TheDefenderWaitsGoalSideOfAHeldBallAndGoesForOneInReach) {
  const experiment::Experiment e = task();
  const ss::OpponentParams& params = e.setup.opponents;
  ASSERT_GT(params.defender_gap, 3);
  ss::Game game(e.setup.simulator, 1, 2, 0);
  const ss::Cell goal = e.setup.simulator.goal_cell(ss::Side::East);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    evaluation::start_opposed(game, seed, e.setup.opposition);
    for (int t = 0; t < 60; ++t) {
      game.command(2, ss::defender_command(game, 2, false, params));
      game.tick();
    }
    const ss::Cell d = game.player_cell(2), ball = game.ball();
    EXPECT_FALSE(game.kickable(2)) << seed;
    if (ss::distance(ball, goal) > params.defender_depth + params.defender_gap + 2) {
      EXPECT_NEAR(ss::distance(d, ball), params.defender_gap, 2.0) << seed;
      EXPECT_LT(ss::distance(d, goal), ss::distance(ball, goal) - params.defender_gap + 2) << seed;
    }
    // The attacker's ball, left 2 cells from the defender and 10 from the attacker.
    game.place_ball({d.x - 2, d.y});
    game.place_player(0, {d.x - 12, d.y}, 0);
    for (int t = 0; t < 4 && !game.kickable(2); ++t) {
      game.command(2, ss::defender_command(game, 2, false, params));
      game.tick();
    }
    EXPECT_TRUE(game.kickable(2)) << seed;
  }
}

// The Opponent premises read the nearest opponent the attacker sees: here the defender ahead,
// not the goalkeeper beyond it.
TEST(OpposedGame, TheAttackerSensesItsNearestOpponent) {
  const experiment::Experiment e = task();
  ss::Game game(e.setup.simulator, 1, 2, 0);
  evaluation::start_opposed(game, 1, e.setup.opposition);
  const ss::Cell goal = e.setup.simulator.goal_cell(ss::Side::East);
  game.place_player(0, {goal.x - 30, goal.y}, 0);
  game.place_player(2, {goal.x - 25, goal.y + 3}, 180);
  game.place_player(1, {goal.x - 1, goal.y}, 180);
  const brain::Percept p = evaluation::senses(game, 0).percept;
  ASSERT_TRUE(p.opponent_visible);
  EXPECT_NEAR(p.opponent_distance, std::hypot(5, 3), 1e-9);
  EXPECT_NEAR(p.opponent_direction, std::atan2(3, 5) * ss::kRadToDeg, 1e-9);  // to the right
  game.place_player(0, {goal.x - 30, goal.y}, 180);                           // facing away, it sees neither
  EXPECT_FALSE(evaluation::senses(game, 0).percept.opponent_visible);
}

// A controller key given as [low, high] is drawn afresh for each episode, the same for the same
// seed, and written back as the range; a bad range names its key.
TEST(OpposedGame, ARangedControllerKeyIsDrawnForEachEpisode) {
  const std::string base =
      test_support::source_path("trainer/configs/opponents/simplesoccer-keeper-defender.yaml");
  const std::string text = "base: " + base +
                           "\nname: varied\nopposition:\n  simplesoccer:\n"
                           "    defender_gap: [5, 9]\n    defender_reach: [2, 4]\n";
  const experiment::Experiment e = experiment::parse_experiment(text, "varied.yaml");
  ASSERT_EQ(e.setup.opponent_ranges.size(), 2u);
  std::set<int> reaches;
  std::set<double> gaps;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const ss::OpponentParams p =
        evaluation::episode_controllers(e.setup.opponents, e.setup.opponent_ranges, seed);
    EXPECT_EQ(p, evaluation::episode_controllers(e.setup.opponents, e.setup.opponent_ranges, seed));
    EXPECT_GE(p.defender_gap, 5);
    EXPECT_LE(p.defender_gap, 9);
    EXPECT_EQ(p.keeper_reaction, e.setup.opponents.keeper_reaction);
    reaches.insert(p.defender_reach);
    gaps.insert(p.defender_gap);
  }
  EXPECT_EQ(reaches, (std::set<int>{2, 3, 4}));
  EXPECT_GT(gaps.size(), 40u);
  const std::string written = experiment::to_yaml(e, "default", "default", "default");
  EXPECT_NE(written.find("defender_gap: [5, 9]"), std::string::npos) << written;
  EXPECT_EQ(experiment::parse_experiment(written, "again.yaml").setup.opponent_ranges,
            e.setup.opponent_ranges);
  for (const char* bad : {"[9, 5]", "[1, 2, 3]", "[a, 2]"}) try {
      experiment::parse_experiment(
          "base: " + base + "\nopposition:\n  simplesoccer:\n    defender_gap: " + bad + "\n", "bad.yaml");
      ADD_FAILURE() << bad;
    } catch (const std::exception& x) {
      EXPECT_NE(std::string(x.what()).find("defender_gap"), std::string::npos) << x.what();
    }
}

// An experiment built on another one that asks for Opponent premises alone keeps the base's skills.
TEST(OpposedGame, AnExperimentCanAddOpponentPremisesToItsBasesSkills) {
  const experiment::Experiment e = task("simplesoccer-keeper-defender-opponent");
  EXPECT_TRUE(e.skills.opponent_premise);
  EXPECT_TRUE(e.skills.allows(brain::Action::Shoot));
  EXPECT_EQ(e.skills.actions, task().skills.actions);
  EXPECT_FALSE(task().skills.opponent_premise);
}

// A kick that passes within a defender's kicking distance between two ticks stops at it, as
// rcssserver's ball cannot slip past an intercepting player; one that passes wider rolls on.
TEST(OpposedGame, ADefenderStopsABallThatPassesWithinItsReach) {
  const experiment::Experiment e = task();
  ss::Game game(e.setup.simulator, 1, 2, 0);
  const auto stopped_at = [&](ss::Cell defender) -> std::optional<ss::Cell> {
    evaluation::start_opposed(game, 0, e.setup.opposition);
    game.place_player(0, {60, 20}, 0);
    game.place_ball({61, 20});
    game.place_player(2, defender, 180);
    game.command(0, ss::Command::kick(0, 100));
    for (int t = 0; t < 12; ++t) {
      const ss::Cell before = game.ball();
      game.tick();
      if (const auto at = ss::defender_stops(game, 2, before)) return at;
      if (game.kickable(2)) return game.ball();  // it ended the tick at the defender's feet
    }
    return std::nullopt;
  };
  for (int x = 66; x <= 80; ++x) {  // wherever the defender stands along the ball's way
    const auto near = stopped_at({x, 21});
    ASSERT_TRUE(near.has_value()) << x;
    EXPECT_LE(ss::distance(*near, {x, 21}), e.setup.simulator.kickable_distance + 1e-9) << x;
    EXPECT_FALSE(stopped_at({x, 23}).has_value()) << x;
  }
}

// helios-base's goalie goes for a loose ball in its area that it reaches first; keeper_chase 0
// leaves it to the ball's way and reach.
TEST(OpposedGame, TheKeeperChasesALooseBallInItsAreaWhenToldTo) {
  const experiment::Experiment e = task("simplesoccer-keeper");
  ss::Game game(e.setup.simulator, 1, 1, 0);
  const auto gap_after = [&](int chase) {
    ss::OpponentParams params = e.setup.opponents;
    params.keeper_chase = chase;
    evaluation::start_opposed(game, 0, e.setup.opposition);
    game.place_player(1, {103, 34}, 180);
    game.place_ball({96, 30});
    game.place_player(0, {80, 30}, 0);
    for (int t = 0; t < 8; ++t) {
      game.command(1, ss::keeper_command(game, 1, params));
      game.tick();
    }
    return ss::distance(game.player_cell(1), game.ball());
  };
  EXPECT_LE(gap_after(2), e.setup.simulator.kickable_distance);
  EXPECT_GT(gap_after(0), 3);
}

// The goalkeeper catches what comes within its reach in its area, as often as it is told to; a
// keeper that never catches lets more goals in. Every goal was a shot on target first.
TEST(OpposedGame, TheKeeperCatchesAsOftenAsItIsToldTo) {
  const experiment::Experiment e = task("simplesoccer-keeper");
  const brain::RuleSet champion = brain::load_rules(test_support::source_path(kChampion));
  ss::OpponentParams never = e.setup.opponents, always = e.setup.opponents;
  never.catch_probability = 0;
  always.catch_probability = 1;
  int goals_never = 0, goals_always = 0, shots = 0;
  const auto a = ends(e, champion, never, 100, &goals_never, &shots);
  const auto b = ends(e, champion, always, 100, &goals_always);
  EXPECT_EQ(a.count(EpisodeEnd::Caught), 0u);
  EXPECT_GT(b.count(EpisodeEnd::Caught) ? b.at(EpisodeEnd::Caught) : 0, 50);
  EXPECT_GT(goals_never, goals_always);
  EXPECT_GE(shots, goals_never);
}

// Shoot aims where the goalkeeper is furthest from the ball's way: against a keeper of short reach
// it scores from where KickTowardGoal, at the middle of the goal, is caught every time.
TEST(OpposedGame, ShootScoresPastAKeeperThatCatchesWhatIsKickedAtTheMiddle) {
  const experiment::Experiment e = task("simplesoccer-keeper");
  const auto attack = [&](const std::string& shot) {
    return rules(e, "if Goal is not Far and Goal is not VeryFar and Goal is not SlightlyFar then " + shot +
                        " VeryHigh\nif Ball is not At then GoToBall VeryHigh\n"
                        "if Ball is At then DribbleTowardGoal VeryLow\n");
  };
  ss::OpponentParams short_reach = e.setup.opponents;  // quick and sure, but with a short reach
  short_reach.keeper_reaction = 0;
  short_reach.catch_probability = 1;
  short_reach.catch_reach = 1.5;
  int shoot = 0, kick = 0;
  ends(e, attack("Shoot"), short_reach, 100, &shoot);
  const auto kicked = ends(e, attack("KickTowardGoal"), short_reach, 100, &kick);
  EXPECT_GT(shoot, 20);
  EXPECT_LT(kick, shoot / 4);
  EXPECT_GT(kicked.count(EpisodeEnd::Caught) ? kicked.at(EpisodeEnd::Caught) : 0, 75);
}

// The evaluator plays the task when the experiment names opponents: the same rule sets score the
// same on one thread as on two, and a champion of the empty goal scores less against a keeper.
TEST(OpposedGame, TheEvaluatorPlaysTheTaskTheSameOnAnyThreads) {
  experiment::Experiment e = task();
  e.setup.games = 5;
  std::vector<ga::Chromosome> chromosomes;
  ga::Rng rng(5);
  const ga::Alphabet alphabet(e.skills);
  for (int i = 0; i < 12; ++i)
    chromosomes.push_back(ga::random_chromosome(rng, alphabet, e.ga.max_length, 0.5));
  chromosomes.push_back(ga::encode(brain::load_rules(test_support::source_path(kChampion))));
  std::vector<ga::Candidate> batch;
  for (std::size_t i = 0; i < chromosomes.size(); ++i) batch.push_back({&chromosomes[i], i});
  std::vector<ga::Evaluation> one(batch.size()), two(batch.size());
  evaluation::SimpleSoccerEvaluator(e.setup, 1).evaluate(batch, one);
  evaluation::SimpleSoccerEvaluator(e.setup, 2).evaluate(batch, two);
  for (std::size_t i = 0; i < batch.size(); ++i) {
    EXPECT_EQ(one[i].fitness, two[i].fitness) << i;
    EXPECT_EQ(one[i].goals, two[i].goals) << i;
    if (one[i].valid) {
      EXPECT_GT(one[i].fitness, 0.25);
    }
  }
  experiment::Experiment alone = e;
  alone.setup.opposition.defenders = -1;
  std::vector<ga::Evaluation> empty_goal(batch.size());
  evaluation::SimpleSoccerEvaluator(alone.setup, 1).evaluate(batch, empty_goal);
  EXPECT_GT(empty_goal.back().goals, one.back().goals);
}

TEST(OpposedGame, TheControllersAreAnExperimentsKeysAndWriteBack) {
  const experiment::Experiment e = task();
  EXPECT_EQ(e.environment, brain::Environment::SimpleSoccer);
  EXPECT_EQ(e.setup.opposition.count(), 2);
  EXPECT_EQ(e.setup.fitness, evaluation::FitnessFunction::Opposition);
  EXPECT_EQ(e.setup.simulator.length, 105);
  EXPECT_EQ(e.setup.simulator.goal_target, 1);
  experiment::Experiment changed = e;
  changed.setup.opponents.catch_probability = 0.25;
  changed.setup.opponents.defender_gap = 4.5;
  const std::string text = experiment::to_yaml(changed, "default", "default", "default");
  EXPECT_NE(text.find("catch_probability: 0.25"), std::string::npos) << text;
  EXPECT_NE(text.find("defender_gap: 4.5"), std::string::npos) << text;
}

// tools/calibrate-opponents tries every grid point on one SimpleSoccer game before it measures
// rcssserver for minutes: a bad key or value is refused at once, with the trainer's message.
TEST(OpposedGame, CalibrationRefusesABadGridBeforeItPlaysOnRcssserver) {
  const std::string tool = "RCSSSERVER=/nonexistent TRAINER='" + std::string(FS_TRAINER_BINARY) + "' " +
                           test_support::source_path("tools/calibrate-opponents");
  const std::string probe = " " + test_support::source_path(kChampion) + " 2>&1";
  const auto [key, key_code] = test_support::run_shell(tool + " --grid 'defender_gap=5 bogus_key=1'" + probe);
  EXPECT_EQ(key_code, 1) << key;
  EXPECT_NE(key.find("bogus_key': unknown key"), std::string::npos) << key;
  EXPECT_EQ(key.find("measuring rcssserver"), std::string::npos) << key;
  const auto [value, value_code] = test_support::run_shell(tool + " --grid 'keeper_reaction=1,1.5'" + probe);
  EXPECT_EQ(value_code, 1) << value;
  EXPECT_NE(value.find("expected a whole number, got '1.5'"), std::string::npos) << value;
  const auto [axis, axis_code] = test_support::run_shell(tool + " --grid 'defender_gap'" + probe);
  EXPECT_EQ(axis_code, 2) << axis;
  EXPECT_NE(axis.find("is not NAME=VALUE,VALUE"), std::string::npos) << axis;
}

}  // namespace
