// A team player's formation and roles, offline: the session is fed server messages as
// rcssserver 19 sends them and the commands it answers with are checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "brain/config_reader.hpp"
#include "brain/rule_text.hpp"
#include "rcss/say.hpp"
#include "rcss/session.hpp"
#include "support/source_path.hpp"
#include "team/formation.hpp"
#include "team/planner.hpp"
#include "team/situation.hpp"
#include "team/support.hpp"
#include "team/tactics.hpp"

namespace {

const brain::Engine& engine() {
  static const brain::RuleSet rules =
      brain::load_rules(test_support::source_path("rulesets/table5-champion.rules"));
  static const brain::Engine e(rules, brain::default_membership(brain::Environment::RoboCup));
  return e;
}

std::string sense_body(int time, int moves, int stamina = 8000, int capacity = 130600,
                       const std::string& width = "normal", const std::string& speed = "0 0", int turns = 0,
                       int head = 0, int frozen = 0, const std::string& card = "none") {
  return "(sense_body " + std::to_string(time) + " (view_mode high " + width + ") (stamina " +
         std::to_string(stamina) + " 1 " + std::to_string(capacity) + ") (speed " + speed + ") (head_angle " +
         std::to_string(head) + ") (kick 0) (dash 0) (turn " + std::to_string(turns) +
         ") (say 0) (turn_neck 0) (catch 0) (move " + std::to_string(moves) +
         ") (change_view 0) (tackle (expires " + std::to_string(frozen) +
         ") (count 0)) (foul (charged 0) (card " + card + ")))";
}

// One team player on side `side` with uniform number `unum`, driven message by message.
struct Player {
  team::Tactics tactics;
  rcss::Session session;
  std::vector<std::string> out;
  int time = 0, moves = 0, turns = 0, stamina = 8000, capacity = 130600;
  std::string width = "normal";  // the view width the sense_body reports
  std::string speed = "0 0";     // and the speed: metres a cycle, direction off the head
  int head = 0;                  // and the head's angle off the body
  int frozen = 0;                // and the cycles its tackle still holds it
  std::string card = "none";     // and its card

  Player(char side, int unum, const std::string& mode = "before_kick_off",
         const team::Formation& formation = team::default_formation(), bool rules_shoot = false)
      : tactics(formation, false, rules_shoot), session(engine(), config(unum), &tactics) {
    session.handle("(init " + std::string(1, side) + " " + std::to_string(unum) + " " + mode + ")", out);
    session.handle("(server_param (half_time 300) (simulator_step 100) (catchable_area_l 1.2))", out);
  }
  static rcss::SessionConfig config(int unum) {
    rcss::SessionConfig c;
    c.goalie = unum == 1;
    c.default_action = skills::DefaultAction::None;
    return c;
  }
  std::string neck, view, said,
      attention;  // the last cycle's turn_neck, change_view, say and attentionto, or ""
  // A cycle: sense_body, the extra messages, think; the body command sent, or "".
  std::string cycle(const std::vector<std::string>& messages = {}) {
    std::string body;
    neck.clear();
    view.clear();
    said.clear();
    attention.clear();
    const auto take = [&] {
      for (const std::string& c : out)
        if (c.rfind("(turn_neck", 0) == 0)
          neck = c;
        else if (c.rfind("(change_view", 0) == 0)
          view = c;
        else if (c.rfind("(say ", 0) == 0)
          said = c;
        else if (c.rfind("(attentionto ", 0) == 0)
          attention = c;
        else if (c != "(done)")
          body = c;
    };
    session.handle(sense_body(time, moves, stamina, capacity, width, speed, turns, head, frozen, card), out);
    for (const std::string& m : messages) {
      session.handle(m, out);
      take();
    }
    session.handle("(think)", out);
    take();
    if (body.rfind("(move", 0) == 0) ++moves;  // the server carries out every command sent
    if (body.rfind("(turn ", 0) == 0) ++turns;
    return body;
  }
};

TEST(Formation, TheDefault442PlacesElevenInOurHalf) {
  const team::Formation& f = team::default_formation();
  EXPECT_EQ(f.name, "4-4-2");
  EXPECT_EQ(f.goalkeeper, 1);
  for (int u = 1; u <= team::kTeamSize; ++u) {
    EXPECT_LT(f.home[static_cast<std::size_t>(u)].x, 0) << u;
    EXPECT_LE(std::abs(f.home[static_cast<std::size_t>(u)].y), 34) << u;
  }
  EXPECT_EQ(f.kick_off_taker(), 10);
  // shifted toward the ball, but never behind the back line while the ball is upfield of it
  const rcss::Spot forward = f.spot(7, {30, 10}), back = f.spot(3, {-20, 0});
  EXPECT_GT(forward.x, f.home[7].x);
  EXPECT_GT(forward.y, f.home[7].y);
  EXPECT_DOUBLE_EQ(back.x, f.back_line);
}

// A ball past the back line: the back four drop goal side of it and close in toward the goal
// (never behind the goal area's edge); the midfield holds the line to meet a ball played back.
// server-configs/formation-442-shapes.yaml gives its shapes at sample ball positions, and they
// are interpolated between them: its defence shape is the follow rule at every sample, exact
// between samples where the rule is linear; its offence shape stands further upfield. The
// default 4-4-2 has none.
TEST(Formation, ShapesInterpolateBetweenTheirSamples) {
  EXPECT_FALSE(team::default_formation().offence || team::default_formation().defence);
  const team::Formation f =
      team::load_formation(test_support::source_path("server-configs/formation-442-shapes.yaml"));
  ASSERT_TRUE(f.offence && f.defence);
  for (const rcss::Spot ball : {rcss::Spot{-30, 0}, rcss::Spot{-7.5, 12.5}, rcss::Spot{22.5, -20}})
    for (int u = 2; u <= team::kTeamSize; ++u) {
      const rcss::Spot rule = f.spot(u, ball), defence = f.place(u, ball, false),
                       offence = f.place(u, ball, true);
      EXPECT_NEAR(defence.x, rule.x, 0.1) << u << " at " << ball.x << ", " << ball.y;
      EXPECT_NEAR(defence.y, rule.y, 0.1) << u << " at " << ball.x << ", " << ball.y;
      EXPECT_GT(offence.x, defence.x + 4) << u;
    }
  // a ball beyond the grid counts as on its edge
  EXPECT_NEAR(f.place(7, {52, 0}, true).x, f.place(7, {45, 0}, true).x, 1e-9);
}

TEST(Formation, AShapesSamplesMustMakeAGridAndPlaceEveryFieldPlayer) {
  std::string base = "spots:\n", field;
  for (int u = 1; u <= 11; ++u) base += "  " + std::to_string(u) + ": [-10, " + std::to_string(u) + "]\n";
  base +=
      "roles: {2: defender, 3: defender, 4: defender, 5: defender, 6: midfielder, 7: midfielder, "
      "8: midfielder, 9: midfielder, 10: forward, 11: forward}\n";
  for (int u = 2; u <= 11; ++u) field += (u > 2 ? ", " : "") + std::to_string(u) + ": [0, 0]";
  const auto sample = [&](const std::string& ball) {
    return "    - {ball: " + ball + ", spots: {" + field + "}}\n";
  };
  const auto error = [&](const std::string& offence) {
    try {
      team::parse_formation(base + "shapes:\n  offence:\n" + offence + "  defence:\n" + sample("[0, 0]"),
                            "my.yaml");
    } catch (const brain::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(sample("[0, 0]") + sample("[10, 0]") + sample("[0, 10]") + sample("[10, 10]")), "no error");
  const std::string three = error(sample("[0, 0]") + sample("[10, 0]") + sample("[0, 10]"));
  EXPECT_NE(three.find("must make a grid"), std::string::npos) << three;
  EXPECT_NE(three.find("my.yaml"), std::string::npos) << three;
  EXPECT_NE(error(sample("[0, 0]") + sample("[0, 0]")).find("a second sample"), std::string::npos);
  EXPECT_NE(error("    - {ball: [0, 0], spots: {2: [0, 0]}}\n").find("uniform number 3 has no spot"),
            std::string::npos);
  try {
    team::parse_formation(base + "shapes:\n  offence:\n" + sample("[0, 0]"), "my.yaml");
    ADD_FAILURE() << "one shape alone";
  } catch (const brain::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("both shapes"), std::string::npos) << e.what();
  }
}

TEST(Formation, TheBackFourDropGoalSideOfABallPastTheirLine) {
  const team::Formation& f = team::default_formation();
  const rcss::Spot ball{-42, 0};
  for (int u : {2, 3, 4, 5}) {
    const rcss::Spot at = f.spot(u, ball);
    EXPECT_LT(at.x, ball.x) << u;
    EXPECT_LT(std::abs(at.y), std::abs(f.home[static_cast<std::size_t>(u)].y)) << u;
  }
  EXPECT_DOUBLE_EQ(f.spot(3, {-52, 0}).x, -47);
  EXPECT_DOUBLE_EQ(f.spot(7, ball).x, f.back_line);
}

// The coach's choice: the back four get the four fastest types, centre backs first, then the
// midfield and the forwards; the goalkeeper the slowest of the eleven picked; each type once.
TEST(Formation, TheFastestPlayerTypesGoToTheBackLine) {
  std::vector<rcss::PlayerPhysics> types(18);
  for (std::size_t t = 0; t < types.size(); ++t)
    types[t].dash_power_rate = 0.004 + 0.0001 * static_cast<double>((t * 7) % 18);
  std::vector<int> by_speed;  // type ids, fastest first
  for (int t = 0; t < 18; ++t) by_speed.push_back(t);
  std::stable_sort(by_speed.begin(), by_speed.end(), [&](int a, int b) {
    return types[static_cast<std::size_t>(a)].top_speed() > types[static_cast<std::size_t>(b)].top_speed();
  });
  ASSERT_GT(types[static_cast<std::size_t>(by_speed[0])].top_speed(),
            types[static_cast<std::size_t>(by_speed[1])].top_speed());
  const std::vector<int> all{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  std::map<int, int> chosen;
  for (const auto& [unum, type] : team::choose_types(team::default_formation(), all, types)) {
    EXPECT_TRUE(chosen.emplace(unum, type).second) << "number " << unum << " twice";
  }
  ASSERT_EQ(chosen.size(), 11u);
  std::set<int> distinct;
  for (const auto& [unum, type] : chosen) distinct.insert(type);
  EXPECT_EQ(distinct.size(), 11u) << "a type used twice";
  // the centre backs (3, 4 at y = -7, 7), then the full backs (2, 5) at x = -35
  EXPECT_EQ(chosen[3], by_speed[0]);
  EXPECT_EQ(chosen[4], by_speed[1]);
  EXPECT_EQ((std::set<int>{chosen[2], chosen[5]}), (std::set<int>{by_speed[2], by_speed[3]}));
  EXPECT_EQ(chosen[1], by_speed[10]);  // the keeper
  for (int u = 2; u <= 11; ++u)
    EXPECT_GE(types[static_cast<std::size_t>(chosen[u])].top_speed(),
              types[static_cast<std::size_t>(chosen[1])].top_speed());
  // a partial team is given types for its own numbers only
  const auto part = team::choose_types(team::default_formation(), {10, 11}, types);
  ASSERT_EQ(part.size(), 2u);
  EXPECT_EQ(part[0].second, by_speed[0]);
}

TEST(Formation, ErrorsNameTheFileLineAndKey) {
  const auto error = [](const std::string& text) {
    try {
      team::parse_formation(text, "my.yaml");
    } catch (const brain::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string ten, roles =
                       "roles: {2: defender, 3: defender, 4: midfielder, 5: midfielder, 6: midfielder, "
                       "7: midfielder, 8: midfielder, 9: forward, 10: forward";
  for (int u = 1; u <= 10; ++u) ten += "  " + std::to_string(u) + ": [-10, " + std::to_string(u) + "]\n";
  EXPECT_NE(error("spots:\n" + ten).find("uniform number 11 has no spot"), std::string::npos)
      << error("spots:\n" + ten);
  EXPECT_NE(error("spots:\n" + ten + "  11: [5, 0]\n").find("my.yaml:12"), std::string::npos)
      << "a spot in their half: " << error("spots:\n" + ten + "  11: [5, 0]\n");
  EXPECT_NE(error("spots:\n" + ten + "  11: [-5]\n").find("expected [x, y]"), std::string::npos);
  EXPECT_NE(error("folow: {x: 1}\nspots:\n" + ten).find("unknown key"), std::string::npos);
  EXPECT_NE(error("spots:\n" + ten + "  12: [-5, 0]\n").find("unknown key"), std::string::npos);
  const std::string eleven = "spots:\n" + ten + "  11: [-5, 0]\n";
  EXPECT_NE(error(eleven).find("no roles"), std::string::npos) << error(eleven);
  EXPECT_NE(error(eleven + roles + "}").find("uniform number 11 has no role"), std::string::npos);
  EXPECT_NE(error(eleven + roles + ", 11: striker}").find("expected defender, midfielder or forward"),
            std::string::npos);
  EXPECT_NE(error(eleven + roles + ", 11: forward, 1: forward}").find("its role is goalkeeper"),
            std::string::npos);
  EXPECT_EQ(error(eleven + roles + ", 11: forward}"), "no error");
  EXPECT_EQ(team::parse_formation(eleven + roles + ", 11: forward}", "my.yaml").role(9), team::Role::Forward);
}

// Before kick-off and after goals each player moves to its own spot; the kick-off taker to the
// centre when the kick-off is its team's (left in the first half, right in the second, and the
// team that conceded after a goal).
TEST(Tactics, KickOffSpots) {
  EXPECT_EQ(Player('l', 10).cycle(), "(move -0.7 0)");
  EXPECT_EQ(Player('l', 9).cycle(), "(move -22 22)");
  EXPECT_EQ(Player('l', 1).cycle(), "(move -50 0)");
  Player right('r', 10);
  EXPECT_EQ(right.cycle(), "(move -1 -10.5)");
  right.time = 100;
  EXPECT_EQ(right.cycle({"(hear 100 referee goal_l_1)"}), "(move -0.7 0)");
  Player second('r', 10);
  second.cycle();
  second.time = 3000;
  second.cycle({"(hear 3000 referee half_time)"});
  EXPECT_EQ(second.cycle({"(hear 3000 referee before_kick_off)"}), "(move -0.7 0)");
}

// The goalkeeper, placed at (-50, 0) facing their goal.
Player keeper() {
  Player k('l', 1);
  k.cycle();
  k.time = 1;
  return k;
}

TEST(Tactics, TheGoalkeeperCatchesACatchableBallInItsArea) {
  Player k = keeper();
  EXPECT_EQ(k.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 0.8 10))"}), "(catch 10)");
  // and does not try again within the server's catch ban
  k.time = 2;
  EXPECT_EQ(k.cycle({"(see 2 ((b) 0.7 10))"}).rfind("(catch", 0), std::string::npos);
  EXPECT_EQ(k.tactics.stats().catch_tries, 1);
}

// rcssserver 19 clamps a catch to 90 degrees either side of the body: a catchable ball behind
// is turned to first; one just behind the side is still within the catch area (1 m wide) there.
TEST(Tactics, TheGoalkeeperTurnsToACatchableBallBehindIt) {
  Player k = keeper();
  EXPECT_EQ(k.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 0.8 150))"}), "(turn 150)");
  EXPECT_EQ(k.tactics.stats().catch_tries, 0);
  Player side = keeper();
  EXPECT_EQ(side.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 0.8 -100))"}), "(catch -90)");
}

// The back-pass rule: a ball a teammate played last is not caught (the referee would give the
// opponents an indirect free kick in our area); the keeper kicks it clear.
TEST(Tactics, TheGoalkeeperDoesNotCatchATeammatesPass) {
  Player k = keeper();
  const std::string c =
      k.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 0.8 10) ((p \"FuzzySoccer\" 3) 1.6 12))"});
  EXPECT_EQ(c.rfind("(kick ", 0), 0u) << c;
  EXPECT_EQ(k.tactics.stats().catch_tries, 0);
  k.time = 2;  // an opponent then plays it: the keeper may catch again
  k.cycle({"(see 2 ((b) 3 10) ((p \"HELIOS\" 9) 3.5 12))"});
  k.time = 3;
  EXPECT_EQ(k.cycle({"(see 3 ((b) 0.8 10))"}), "(catch 10)");
}

// Our set plays wait for the team to reach its spots, but no longer than 30 cycles (a longer
// wait took playing time from the opponent) and no less than 10: the keeper's restart (taken at
// once, its pass found defenders still at the edge of our area) and a field player's kick-in.
TEST(Tactics, OurSetPlaysWaitForTheTeamUpTo30Cycles) {
  Player k = keeper();
  const std::string early = k.cycle({"(hear 1 referee free_kick_l)", "(see 1 ((b) 0.5 0))"});
  EXPECT_EQ(early.rfind("(kick", 0), std::string::npos) << early;
  EXPECT_EQ(k.tactics.duty(), team::Duty::Taker);
  k.time = 20;  // number 2 seen 17 m short of its spot (-35, -22): the team is not in place
  const std::string before = k.cycle({"(see 20 ((b) 0.5 0) ((p \"FuzzySoccer\" 2) 22 -40))"});
  EXPECT_EQ(before.rfind("(kick", 0), std::string::npos) << before;
  k.time = 31;  // 30 cycles after the call: no longer
  const std::string late = k.cycle({"(see 31 ((b) 0.5 0) ((p \"FuzzySoccer\" 2) 22 -40))"});
  EXPECT_EQ(late.rfind("(kick ", 0), 0u) << late;

  Player seven('l', 7);  // at (-23, -7) facing their goal, the ball at its feet, a little aside
  seven.cycle();
  seven.time = 1;
  EXPECT_EQ(seven.cycle({"(hear 1 referee kick_in_l)", "(see 1 ((b) 0.5 30))"}),
            "(turn 30)");  // kicks best ahead
  EXPECT_EQ(seven.tactics.duty(), team::Duty::Taker);
  seven.time = 10;  // nobody it sees is out of place, but the team gets 10 cycles at least
  const std::string soon = seven.cycle({"(see 10 ((b) 0.5 0))"});
  EXPECT_EQ(soon.rfind("(kick", 0), std::string::npos) << soon;
  seven.time = 11;
  const std::string kick = seven.cycle({"(see 11 ((b) 0.5 0))"});
  EXPECT_EQ(kick.rfind("(kick ", 0), 0u) << kick;
}

// A free kick or kick-in in our half goes to the nearest open teammate 5-20 m away, slowing to
// reach it, rather than to the one furthest forward: helios-base, kept 9.15 m off, reaches a
// long pass first (it had the ball next after 37% of our set plays, 12% with the short pass).
TEST(Tactics, OurSetPlayInOurHalfIsPassedShortToTheNearestOpenTeammate) {
  Player seven('l', 7);  // at (-23, -7), the ball at its feet
  seven.cycle();
  seven.time = 1;
  seven.cycle({"(hear 1 referee free_kick_l)", "(see 1 ((b) 0.5 0))"});
  seven.time = 81;
  const std::string kick =
      seven.cycle({"(see 81 ((b) 0.5 0) ((p \"FuzzySoccer\" 8) 8 60) ((p \"FuzzySoccer\" 10) 20 -10))"});
  double power = 0, dir = 0;
  ASSERT_EQ(std::sscanf(kick.c_str(), "(kick %lf %lf)", &power, &dir), 2) << kick;
  EXPECT_LT(std::abs(dir - 63), 10) << kick;  // toward number 8, from the ball
  EXPECT_LT(power, 70) << kick;               // arriving at about 0.8 m a cycle
}

// Beliefs can disagree so that nobody thinks it is nearest; after 25 cycles any field player
// within 30 m goes to the ball (twice as far after twice as long), and so does one further off
// that has seen no teammate nearer, but not while it sees a teammate waiting there to take it.
TEST(Tactics, ALateTakerLeavesTheBallToATeammateWaitingThere) {
  const auto at = [](int time, const std::string& ball, const std::string& mate) {
    Player seven('l', 7);  // at (-23, -7); player 9, or the forwards by their spots, nearer the ball
    seven.cycle();
    seven.time = 1;
    seven.cycle({"(hear 1 referee kick_in_l)", "(see 1 " + ball + mate + ")"});
    seven.time = time;
    seven.cycle({"(see " + std::to_string(time) + " " + ball + mate + ")"});
    return seven.tactics.duty();
  };
  const std::string near = "((b) 12 0)", far = "((b) 40 0)";
  EXPECT_EQ(at(30, near, " ((p \"FuzzySoccer\" 9) 4 0)"), team::Duty::Taker);     // 8 m short of it
  EXPECT_NE(at(30, near, " ((p \"FuzzySoccer\" 9) 12.5 2)"), team::Duty::Taker);  // at it
  const std::string nearer = " ((p \"FuzzySoccer\" 9) 30 0)";                     // 10 m from the ball
  EXPECT_NE(at(30, far, nearer), team::Duty::Taker);                              // 40 m off: not yet
  EXPECT_EQ(at(45, far, nearer), team::Duty::Taker);
  EXPECT_EQ(at(30, far, ""), team::Duty::Taker);  // no teammate seen nearer
  EXPECT_NE(at(20, far, ""), team::Duty::Taker);  // before 25 cycles
}

// Two players at the ball of our set play would both kick it, and the kicks add up: the one
// that sees a lower number at the ball, or a player without a number nearer it, leaves it.
TEST(Tactics, OfTwoTakersAtTheBallTheLowerNumberKicks) {
  const auto kicks = [](int unum, const std::string& mate) {
    Player p('l', unum);
    p.cycle();
    p.time = 1;
    p.cycle({"(hear 1 referee free_kick_l)", "(see 1 ((b) 0.5 0) " + mate + ")"});
    p.time = 81;
    const std::string c = p.cycle({"(see 81 ((b) 0.5 0) " + mate + ")"});
    return c.rfind("(kick ", 0) == 0;
  };
  EXPECT_FALSE(kicks(7, "((p \"FuzzySoccer\" 3) 0.9 40)"));  // 3 is at the ball too
  EXPECT_TRUE(kicks(3, "((p \"FuzzySoccer\" 7) 0.9 -40)"));
  EXPECT_TRUE(kicks(7, "((p \"FuzzySoccer\" 8) 0.9 40)"));
  EXPECT_TRUE(kicks(7, "((p \"FuzzySoccer\" 3) 4 40)"));  // 3 is 3.5 m from the ball
  // one seen without a number (close, outside the view cone) and nearer the ball takes it
  EXPECT_FALSE(kicks(7, "((P) 0.7 20)"));  // 0.3 m from the ball, against 0.5
  EXPECT_TRUE(kicks(7, "((P) 1.2 100)"));  // 1.2 m from the ball
}

// The taker runs to the ball at full power, whatever the half's stamina budget allows the
// others: it rests in the wait (a taker 30 m off walking there let the referee drop the ball).
TEST(Tactics, ASetPlaysTakerRunsToTheBall) {
  Player seven('l', 7);  // at (-23, -7), the ball 20 m ahead, the half's stamina capacity spent
  seven.capacity = 1000;
  seven.cycle();
  seven.time = 1;
  seven.cycle({"(hear 1 referee kick_in_l)", "(see 1 ((b) 20 0))"});
  seven.time = 30;  // nobody has come: it goes
  EXPECT_EQ(seven.cycle({"(see 30 ((b) 20 0))"}), "(dash 100)");
  EXPECT_EQ(seven.tactics.duty(), team::Duty::Taker);
}

// The taker of a set play may not play the ball again before another player has: a kick-off
// passed back rolls past its taker, who played it again and gave the opponents a free kick.
TEST(Tactics, AKickOffsTakerLeavesItsPassAlone) {
  Player ten('l', 10);
  EXPECT_EQ(ten.cycle(), "(move -0.7 0)");
  ten.time = 1;
  ten.cycle({"(hear 1 referee kick_off_l)", "(see 1 ((b) 0.7 0))"});
  ten.time = 81;
  const std::string kick = ten.cycle({"(see 81 ((b) 0.7 0))"});
  ASSERT_EQ(kick.rfind("(kick ", 0), 0u) << kick;
  ten.time = 82;
  const std::string next = ten.cycle({"(hear 82 referee play_on)", "(see 82 ((b) 0.6 170))"});
  EXPECT_EQ(next.rfind("(kick", 0), std::string::npos) << next;
  EXPECT_NE(ten.tactics.duty(), team::Duty::Chaser);
}

// A goal kick must leave our area before anyone plays it: the keeper does not pass to a
// teammate inside the area (such a pass, rolling slowly across the area, let the referee drop
// the ball at the 100th cycle), and clears upfield instead when nobody outside is in reach.
TEST(Tactics, AGoalKickIsNotPassedToATeammateInOurArea) {
  // player 2 inside our area, 12 m from the keeper; every other teammate beyond a pass's 30 m
  std::string spots = "spots:\n  1: [-50, 0]\n  2: [-40, -15]\n";
  for (int u = 3; u <= 11; ++u)
    spots += "  " + std::to_string(u) + ": [-3, " + std::to_string(3 * u - 3) + "]\n";
  spots +=
      "roles: {2: defender, 3: defender, 4: defender, 5: defender, 6: midfielder, 7: midfielder, "
      "8: midfielder, 9: midfielder, 10: forward, 11: forward}\n";
  static const team::Formation f = team::parse_formation("follow: {x: 0, y: 0}\n" + spots, "area.yaml");
  // the keeper's command at the end of the goal kick's wait, the ball at its feet
  const auto goal_kick = [](const team::Formation& formation) {
    Player k('l', 1, "before_kick_off", formation);
    k.cycle();
    k.time = 1;
    k.cycle({"(hear 1 referee goal_kick_l)", "(see 1 ((b) 0.5 0))"});
    k.time = 81;
    return k.cycle({"(see 81 ((b) 0.5 0))"});
  };
  const std::string c = goal_kick(f);
  ASSERT_EQ(c.rfind("(kick ", 0), 0u) << c;
  EXPECT_GT(std::stod(c.substr(c.rfind(' ') + 1)), -30) << c;  // upfield, not at player 2 (-58)
  // and a goal kick passed to a midfielder outside the area goes as fast as a kick can send it
  const std::string pass = goal_kick(team::default_formation());
  ASSERT_EQ(pass.rfind("(kick ", 0), 0u) << pass;
  EXPECT_EQ(std::stod(pass.substr(6)), 100) << pass;  // a pass slowing to 0.8 m a cycle: 94
}

TEST(Tactics, TheGoalkeeperStepsOutOnTheBallsLineWhenItIsFar) {
  Player k = keeper();
  // ball 20 m ahead at (-30, 0): the keeper's place is 4 m out, straight ahead
  EXPECT_EQ(k.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 20 0))"}), "(dash 100)");
  EXPECT_EQ(k.tactics.duty(), team::Duty::Keeper);
}

TEST(Tactics, TheGoalkeeperGoesForABallInItsAreaThatATeammateIsNearer) {
  Player k = keeper();
  // the ball 10 m ahead at (-40, 0), in the area; player 3 stands 3 m from it
  k.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 10 0) ((p \"FuzzySoccer\" 3) 7.6 -23))"});
  EXPECT_EQ(k.tactics.duty(), team::Duty::Keeper);
  k.time = 2;
  EXPECT_EQ(k.cycle({"(see 2 ((b) 10 0) ((p \"FuzzySoccer\" 3) 7.6 -23))"}), "(dash 100)");
}

// A player on the move needs more than one turn to face about (the server divides a turn by
// 1 + inertia_moment * speed): the keeper, running upfield, goes for a loose ball behind it by
// dashing back at once, where from rest one turn and a run are sooner.
TEST(Tactics, AMovingPlayerDashesBackRatherThanTurnAbout) {
  Player running = keeper();
  running.speed = "0.4 0";
  const std::string c = running.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 2.3 110))"});
  EXPECT_EQ(c.rfind("(dash 100 ", 0), 0u) << c;
  Player standing = keeper();
  const std::string d = standing.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 2.3 110))"});
  EXPECT_EQ(d.rfind("(turn ", 0), 0u) << d;
}

// A shot the keeper cannot reach before it crosses the goal line is gone by then: the keeper goes
// for the place on its way, short of the line, that it comes nearest to reaching (the old count
// ran on past the line, to where the ball would roll to rest inside the goal).
TEST(Tactics, TheGoalkeeperMeetsAShotShortOfTheGoalLine) {
  Player k = keeper();  // at (-50, 0); a shot from (-38, 0) at 2.7 m a cycle toward (-52.5, -6)
  const std::string c = k.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 12 0 -2.5 -4.9))"});
  ASSERT_EQ(c.rfind("(turn ", 0), 0u) << c;  // across the goal mouth, where the ball is 6 cycles on
  EXPECT_GT(std::stod(c.substr(6)), -108) << c;
  EXPECT_LT(std::stod(c.substr(6)), -90) << c;
}

// A dribbler's ball is loose between its kicks: the keeper runs at a loose ball in its area only
// when it gets there before every opponent, else it keeps to its line.
TEST(Tactics, TheGoalkeeperLeavesALooseBallAnOpponentReachesFirst) {
  Player k = keeper();
  // the ball 10 m ahead at (-40, 0), loose; a forward 2.5 m beyond it, at (-37.5, 0)
  k.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 10 0) ((p \"HELIOS\" 9) 12.5 0))"});
  k.time = 2;
  const std::string c = k.cycle({"(see 2 ((b) 10 0) ((p \"HELIOS\" 9) 12.5 0))"});
  EXPECT_EQ(k.tactics.duty(), team::Duty::Keeper);
  EXPECT_NE(c, "(dash 100)") << c;
}

// The player nearest the ball says where it sees it, in librcsc's ball part, in its team's frame
// (own goal at negative x): a right-side player's is turned round.
TEST(Tactics, TheNearestToTheBallSaysWhereItIs) {
  for (const char side : {'l', 'r'}) {
    Player back(side, 2);  // at its spot (-35, -22) of its team's frame, facing their goal
    back.cycle();
    back.time = 1;
    back.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 5 0))"});
    ASSERT_EQ(back.said.rfind("(say \"b", 0), 0u) << back.said;
    const std::string part = back.said.substr(6, 6);
    const rcss::say::Heard h = rcss::say::decode(part, 3.0);
    ASSERT_TRUE(h.ball) << back.said;
    EXPECT_NEAR(h.ball->pos.x, -30, 0.5) << side;  // 5 m ahead of it, toward their goal
    EXPECT_NEAR(h.ball->pos.y, -22, 0.5) << side;
    EXPECT_FALSE(h.offside_line);  // it has seen none of them
    // seeing two of them at x = 15 and 20, it says our offside line too: 15
    back.time = 2;
    back.cycle({"(see 2 ((b) 5 0) ((p \"HELIOS\" 4) 50.04 2.29) ((p \"HELIOS\" 5) 55.08 -3.12))"});
    const rcss::say::Heard line = rcss::say::decode(back.said.substr(6, 8), 3.0);
    ASSERT_TRUE(line.offside_line) << back.said;
    EXPECT_NEAR(*line.offside_line, 15, 0.6) << side;
  }
}

// Every team player keeps the ball in view: its head turns toward it, within the neck's range,
// from where this cycle's turn leaves the body.
TEST(Tactics, TheHeadTurnsTowardTheBall) {
  Player back('l', 2);  // at (-35, -22) facing their goal, on its spot: the body faces the ball
  back.cycle();
  back.time = 1;
  EXPECT_EQ(back.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 30 50))"}), "(turn 50)");
  EXPECT_EQ(back.neck, "");
  Player away('l', 7);  // their kick-in 5 m ahead: the body turns away, the head stays on the ball
  away.cycle();
  away.time = 1;
  const std::string c = away.cycle({"(hear 1 referee kick_in_r)", "(see 1 ((b) 5 0))"});
  ASSERT_EQ(c.rfind("(turn ", 0), 0u) << c;
  const double turn = std::stod(c.substr(6));
  EXPECT_EQ(away.neck, turn > 0 ? "(turn_neck -90)" : "(turn_neck 90)") << c;
}

// Near the ball, which the server shows within visible_distance whatever the head faces, the
// head looks round for opponents, first where it has never looked, then where it looked least
// lately; the ball itself is seen all the while.
TEST(Tactics, APlayerNearTheBallLooksWhereItHasNotLookedLately) {
  Player p('l', 7);  // on its spot, facing their goal
  p.cycle();
  p.time = 1;
  const std::string go = p.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 1.8 0))"});
  ASSERT_EQ(go.rfind("(dash", 0), 0u) << go;  // to the ball, not yet at its feet
  ASSERT_EQ(p.neck.rfind("(turn_neck ", 0), 0u);
  const int first = std::stoi(p.neck.substr(11));
  EXPECT_GE(std::abs(first), 60) << p.neck;  // clear of the cone it saw: -60 to 60
  p.head = first;
  p.time = 2;
  p.cycle({"(see 2 ((B) 1.8 " + std::to_string(-first) + "))"});
  ASSERT_EQ(p.neck.rfind("(turn_neck ", 0), 0u);
  const int second = first + std::stoi(p.neck.substr(11));
  EXPECT_GE(std::abs(second), 60) << p.neck;
  EXPECT_LT(first * second, 0) << "the other side: " << first << ", " << second;
  p.head = second;
  p.time = 3;  // about to come within kicking reach: the head goes back to the ball
  p.cycle({"(see 3 ((B) 1.2 " + std::to_string(-second) + "))"});
  ASSERT_EQ(p.neck.rfind("(turn_neck ", 0), 0u);
  EXPECT_NEAR(second + std::stod(p.neck.substr(11)), 0, 5) << p.neck;
  Player far('l', 7);  // 20 m from the ball the head stays on it
  far.cycle();
  far.time = 1;
  far.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 20 10))"});
  EXPECT_EQ(far.neck, "(turn_neck 10)");
}

// Stamina: a player low on stamina walks at the pace it recovers, and one away from the ball
// dashes no harder than the half's remaining stamina capacity allows on average.
// Far from the ball the view is wide (the players to mark and pass to), near it normal, and
// close to it narrow (a see every cycle: the ball at an opponent's feet moves every cycle).
TEST(Tactics, TheViewWidensFarFromTheBall) {
  Player p('l', 3);  // at (-35, -7)
  p.cycle();
  p.time = 1;
  p.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 40 0))"});
  EXPECT_EQ(p.view, "(change_view wide)");
  p.width = "wide";
  p.time = 2;  // 22 m: between the two distances it stays wide
  p.cycle({"(see 2 ((b) 22 0))"});
  EXPECT_EQ(p.view, "");
  p.time = 3;
  p.cycle({"(see 3 ((b) 10 0))"});
  EXPECT_EQ(p.view, "(change_view normal)");
  p.width = "normal";
  p.time = 4;
  p.cycle({"(see 4 ((b) 5 0))"});
  EXPECT_EQ(p.view, "(change_view narrow)");
  p.width = "narrow";
  p.time = 5;  // a little further out it stays narrow, so that it does not flip every cycle
  p.cycle({"(see 5 ((b) 9 0))"});
  EXPECT_EQ(p.view, "");
  p.time = 6;
  p.cycle({"(see 6 ((b) 11 0))"});
  EXPECT_EQ(p.view, "(change_view normal)");
}

TEST(Tactics, PlayersAwayFromTheBallSaveStamina) {
  const auto keeper_dash = [](int stamina, int capacity) {
    Player k = keeper();  // the ball 30 m ahead: its place is 4 m out, straight ahead
    k.stamina = stamina;
    k.capacity = capacity;
    return k.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 30 0))"});
  };
  EXPECT_EQ(keeper_dash(8000, 130600), "(dash 45.22)");  // (130,600 + 8,000 - 3,000) / 2,999 cycles left
  EXPECT_EQ(keeper_dash(2500, 130600), "(dash 40)");     // below the 3,000 reserve
  EXPECT_EQ(keeper_dash(8000, 2000), "(dash 40)");       // less than a walk
  EXPECT_EQ(keeper_dash(8000, 300000), "(dash 100)");    // more than enough
  Player near = keeper();  // the ball 10 m ahead: full power whatever the capacity
  near.capacity = 2000;
  EXPECT_EQ(near.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 10 0))"}), "(dash 100)");
}

// A field player marks the opponent nearest its spot: it goes to stand between it and our goal.
TEST(Tactics, AFieldPlayerMarksTheOpponentInItsZone) {
  Player back('l', 3);  // at (-35, -7) facing their goal; the ball 30 m ahead at (-5, -7)
  back.cycle();
  back.time = 1;
  // the opponent 3 m ahead at (-32, -7): the marking spot is 1.5 m from it toward (-28.75, -3.5),
  // halfway from our goal to the ball: (-31, -5.9), in the way of a pass to it, 15 degrees to
  // the left (goal side, (-33.4, -6.5), would be 17); the ball is ours to play (our number 10's
  // spot is nearest it), and a defender marks all the same
  const std::string c = back.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 30 0) ((p \"HELIOS\" 9) 3 0))"});
  EXPECT_TRUE(team::Situation(back.session.world(), team::default_formation()).ours());
  EXPECT_EQ(back.tactics.duty(), team::Duty::Mark);
  ASSERT_EQ(c.rfind("(dash ", 0), 0u) << c;
  EXPECT_NEAR(std::stod(c.substr(c.rfind(' '))), 15.3, 0.7) << c;
  Player alone('l', 3);  // nobody to mark: it holds its spot
  alone.cycle();
  alone.time = 1;
  alone.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 30 0))"});
  EXPECT_EQ(alone.tactics.duty(), team::Duty::Support);
  // at (-12, 8), the ball at (-14, 30) in our half, an opponent at (-19, 18) nearest its spot:
  // forwards mark too
  Player forward('l', 11);
  forward.cycle();
  forward.time = 1;
  forward.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 22.09 95.2) ((p \"HELIOS\" 6) 12.21 125))"});
  EXPECT_EQ(forward.tactics.duty(), team::Duty::Mark);
}

// In their half a forward goes 10 m ahead of the ball, where a pass can find it: number 11 at
// (-12, 8), the ball at (5, -25) with number 10 nearer it; its formation spot (-9, -2) is 73
// degrees to the left, the spot ahead of the ball (15, -2) 20 degrees.
TEST(Tactics, AForwardGoesAheadOfTheBallInTheirHalf) {
  Player forward('l', 11);
  forward.cycle();
  forward.time = 1;
  // an opponent 4 m from it, in our half, is not marked: the forward goes ahead
  const std::string c =
      forward.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 37.12 -62.7) ((p \"HELIOS\" 6) 4 10))"});
  EXPECT_EQ(forward.tactics.duty(), team::Duty::Support);
  double power = 0, dir = 0;
  ASSERT_EQ(std::sscanf(c.c_str(), "(dash %lf %lf)", &power, &dir), 2) << c;
  EXPECT_NEAR(dir, -20, 3) << c;
}

// With the ball ours, a forward waits onside, 1 m behind our offside line (their second-last
// player: their keeper at (50, 0), defenders at (0, -5) and (0, 15), so the line is the ball's
// x, 5), in the gap of their back line nearest its spot (-2 m across: the gap at 5), getting
// open from there: number 11 at (-12, 8) goes to (4, 5) or, the pass to there passing 4 m from
// the defender at (0, -5), to the spot within 6 m that is clearest, onside; without either rule
// it went to (15, -2).
TEST(Tactics, AForwardWaitsOnsideInTheGapOfTheirBackLine) {
  Player forward('l', 11);
  forward.cycle();
  forward.time = 1;
  const std::string c =
      forward.cycle({"(hear 1 referee play_on)",
                     "(see 1 ((b) 37.12 -62.7) ((p \"HELIOS\" 2) 17.69 -47.29) ((p \"HELIOS\" 3) "
                     "13.89 30.26) ((p \"HELIOS\" 1 goalie) 62.51 -7.35))"});
  EXPECT_EQ(forward.tactics.duty(), team::Duty::Support);
  const team::Situation s(forward.session.world(), team::default_formation());
  ASSERT_TRUE(s.line_known);
  EXPECT_NEAR(s.offside_line, 5, 0.3);
  const rcss::Spot to = team::support_spot(s, {4, 5}, s.offside_line - 1);
  EXPECT_LE(to.x, s.offside_line - 1 + 1e-9);
  EXPECT_LE(team::distance(to, {4, 5}), 6.01);
  double power = 0, dir = 0;
  ASSERT_EQ(std::sscanf(c.c_str(), "(dash %lf %lf)", &power, &dir), 2) << c;
  EXPECT_NEAR(dir, std::atan2(to.y - s.me.y, to.x - s.me.x) * 180 / std::acos(-1.0), 1.5) << c;
}

// With the ball ours, a player off it gets open: number 7 at (-23, -7), facing their goal, the
// ball at the feet of number 10 at (0, -7); an opponent at (-8, -9.5), 1.5 m off the way of a
// pass to 7's place in the shape, (-23, -9.8), would get to it. 7 goes to a spot within 6 m of
// its place to which a pass rolls clear, rather than to its place (where main's player went).
TEST(Tactics, WithTheBallOursAPlayerOffItGetsOpenWhereAPassReachesIt) {
  const auto seen = [](const std::string& them) {
    Player seven('l', 7);
    seven.cycle();
    seven.time = 1;
    const std::string c = seven.cycle(
        {"(hear 1 referee play_on)", "(see 1 ((b) 23 0) ((p \"FuzzySoccer\" 10) 23.3 1)" + them + ")"});
    return std::make_pair(std::move(seven), c);
  };
  auto [seven, c] = seen(" ((p \"HELIOS\" 6) 15.2 -9.5)");
  const team::Situation s(seven.session.world(), team::default_formation());
  ASSERT_TRUE(s.ours());
  const rcss::Spot place = s.f.place(7, s.ball, true);
  EXPECT_NEAR(place.y, -9.8, 0.3);
  const std::vector<team::Threat> them = s.threats(true);
  EXPECT_LT(team::lane_margin(s, them, s.ball, place, 0), 0);
  const rcss::Spot open = team::support_spot(s, place);
  EXPECT_GE(team::distance(open, place), 2.9);
  EXPECT_LE(team::distance(open, place), 6.01);
  EXPECT_GT(team::lane_margin(s, them, s.ball, open, s.our_reach), 0);
  EXPECT_EQ(seven.tactics.duty(), team::Duty::Support);
  double a = 0, b = 0;
  const double dir = std::atan2(open.y - s.me.y, open.x - s.me.x) * 180 / std::acos(-1.0);
  if (std::sscanf(c.c_str(), "(dash %lf %lf)", &a, &b) == 2)
    EXPECT_NEAR(b, dir, 3) << c;
  else
    ASSERT_EQ(std::sscanf(c.c_str(), "(turn %lf)", &b), 1) << c;
  EXPECT_NEAR(b, dir, 3) << c;
  // with nobody in the way its place is open: it goes there
  auto [alone, d] = seen("");
  const team::Situation t(alone.session.world(), team::default_formation());
  EXPECT_NEAR(team::distance(team::support_spot(t, place), place), 0, 1e-9) << d;
}

// `p` in play on where `flags` place it, with the ball at its feet and `more` in the same see:
// the command it sends.
std::string in_play_at(Player& p, const std::string& flags, const std::string& more = "") {
  p.cycle();
  p.time = 1;
  return p.cycle({"(hear 1 referee play_on)", "(see 1 " + flags + " ((b) 0.5 0)" + more + ")"});
}

// Player 7 in play on, placed by `flags` with the ball at its feet: the command it sends on
// seeing their keeper at each of `keepers` ("DISTANCE DIRECTION") in turn, a cycle each.
std::vector<std::string> kicks_seeing(const std::string& flags, const std::vector<std::string>& keepers,
                                      bool rules_shoot = false) {
  Player p('l', 7, "before_kick_off", team::default_formation(), rules_shoot);
  in_play_at(p, flags);
  std::vector<std::string> sent;
  for (const std::string& k : keepers) {
    ++p.time;
    sent.push_back(p.cycle({"(see " + std::to_string(p.time) + " " + flags +
                            " ((b) 0.5 0) ((p \"HELIOS\" 1 goalie) " + k + "))"}));
  }
  return sent;
}

// Near their goal the ball at the feet is shot where their keeper is furthest from reaching:
// the player at (40, 0) facing their goal (placed by the flags it sees), the ball at its feet,
// their keeper at (51, 4): the shot goes to the other side of the goal, and the other way round.
TEST(Tactics, AShotGoesWhereTheirKeeperCannotReach) {
  const std::string flags =
      "((f g r t) 14.3 -29) ((f g r b) 14.3 29) ((f r 0) 17.5 0) ((f r t 10) 20.2 -30) ((f r b 10) 20.2 30) "
      "((f r t 20) 26.6 -49) ((f r b 20) 26.6 49)";
  // the keeper at (51, 4), then at (51, -4) instead: the other way
  const std::vector<std::string> sent = kicks_seeing(flags, {"11.7 20", "11.7 -20"});
  const std::string& c = sent[0];
  ASSERT_EQ(c.rfind("(kick 100 ", 0), 0u) << c;
  EXPECT_LT(std::stod(c.substr(10)), -15) << c;  // toward y < 0: (52.5, -5.6) is 25 degrees left
  const std::string& d = sent[1];
  ASSERT_EQ(d.rfind("(kick 100 ", 0), 0u) << d;
  EXPECT_GT(std::stod(d.substr(10)), 15) << d;
}

// A rule set with Shoot rules holds the ball in their final third, where the planner would shoot:
// the same ball at the feet 12 m out is the rule set's (the Table 5 champion's, which runs on).
TEST(Tactics, ARuleSetThatShootsHoldsTheBallInTheirFinalThird) {
  const std::string flags =
      "((f g r t) 14.3 -29) ((f g r b) 14.3 29) ((f r 0) 17.5 0) ((f r t 10) 20.2 -30) ((f r b 10) 20.2 30) "
      "((f r t 20) 26.6 -49) ((f r b 20) 26.6 49)";
  const std::string planner = kicks_seeing(flags, {"11.7 20"})[0];
  const std::string rules = kicks_seeing(flags, {"11.7 20"}, true)[0];
  EXPECT_EQ(planner.rfind("(kick 100 ", 0), 0u) << planner;
  EXPECT_EQ(rules, "(dash 97.5)");
}

// From 16-25 m the ball is shot even when their keeper, in the middle of its goal, could get to
// either post (helios-base scored from 41% of its shots from there against us): at the post
// the keeper is furthest from.
TEST(Tactics, ABallAtTheFeet22MetresOutIsShot) {
  const std::string flags =  // at (30, 0), facing their goal
      "((f g r t) 23.6 -17) ((f g r b) 23.6 17) ((f r 0) 27.5 0) ((f r t 10) 29.3 -20) ((f r b 10) 29.3 20) "
      "((f r t 20) 34 -36) ((f r b 20) 34 36)";
  const std::string c = kicks_seeing(flags, {"21.5 0"})[0];
  ASSERT_EQ(c.rfind("(kick 100 ", 0), 0u) << c;
  EXPECT_GT(std::abs(std::stod(c.substr(10))), 8) << c;  // a post is 14 degrees aside
}

// A kick adds to the ball's velocity: to send a ball rolling across the player's front where a
// still ball would go, the kick aims against the roll, and harder (an opponent 2.5 m away
// leaves no time for two kicks).
TEST(Tactics, AKickAllowsForTheBallsRoll) {
  const std::string flags =
      "((f g r t) 14.3 -29) ((f g r b) 14.3 29) ((f r 0) 17.5 0) ((f r t 10) 20.2 -30) ((f r b 10) 20.2 30) "
      "((f r t 20) 26.6 -49) ((f r b 20) 26.6 49)";
  const auto shoot = [&](const std::string& ball) {
    Player p('l', 7);
    p.cycle();
    p.time = 1;
    p.cycle({"(hear 1 referee play_on)", "(see 1 " + flags + " ((b) 0.5 0))"});
    p.time = 2;
    return p.cycle(
        {"(see 2 " + flags + " " + ball + " ((p \"HELIOS\" 1 goalie) 11.7 20) ((p \"HELIOS\" 4) 2.5 -40))"});
  };
  const std::string still = shoot("((b) 0.5 0 0 0)");
  const std::string rolling = shoot("((b) 0.5 0 0 114.6)");  // 1 m a cycle to the right
  ASSERT_EQ(still.rfind("(kick ", 0), 0u) << still;
  ASSERT_EQ(rolling.rfind("(kick ", 0), 0u) << rolling;
  double still_power = 0, still_dir = 0, rolling_power = 0, rolling_dir = 0;
  ASSERT_EQ(std::sscanf(still.c_str(), "(kick %lf %lf)", &still_power, &still_dir), 2) << still;
  ASSERT_EQ(std::sscanf(rolling.c_str(), "(kick %lf %lf)", &rolling_power, &rolling_dir), 2) << rolling;
  EXPECT_LT(rolling_dir, still_dir - 10) << still << " " << rolling;
  EXPECT_GE(rolling_power, still_power) << still << " " << rolling;
}

// A ball beside the body leaves at about two thirds of the speed of one just ahead: with
// nobody near, the shot is made in two kicks, the first laying the ball ahead; with an opponent
// near, in one at once.
TEST(Tactics, AKickFromBesideTheBodyIsMadeInTwoWhenNobodyIsNear) {
  const std::string flags =
      "((f g r t) 14.3 -29) ((f g r b) 14.3 29) ((f r 0) 17.5 0) ((f r t 10) 20.2 -30) ((f r b 10) 20.2 30) "
      "((f r t 20) 26.6 -49) ((f r b 20) 26.6 49)";
  const std::string keeper = "((p \"HELIOS\" 1 goalie) 11.7 20)";
  Player p('l', 7);  // 12.5 m from their goal, the ball 0.9 m to its right
  p.cycle();
  p.time = 1;
  const std::string lay =
      p.cycle({"(hear 1 referee play_on)", "(see 1 " + flags + " ((b) 0.9 90) " + keeper + ")"});
  double power = 0, dir = 0;
  ASSERT_EQ(std::sscanf(lay.c_str(), "(kick %lf %lf)", &power, &dir), 2) << lay;
  EXPECT_LT(power, 80) << lay;  // the ball moves about a metre, to just ahead
  EXPECT_LT(dir, 0) << lay;     // from the right side forward and to the left
  EXPECT_GT(dir, -90) << lay;
  p.time = 2;
  const std::string shot = p.cycle({"(see 2 " + flags + " ((b) 0.5 0 0 0) " + keeper + ")"});  // laid, still
  EXPECT_EQ(shot.rfind("(kick 100 ", 0), 0u) << shot;

  // the same on the right side, near the left goal facing it: the ball is laid ahead there too
  const std::string mirrored =
      "((f g l t) 14.3 29) ((f g l b) 14.3 -29) ((f l 0) 17.5 0) ((f l t 10) 20.2 30) ((f l b 10) 20.2 -30) "
      "((f l t 20) 26.6 49) ((f l b 20) 26.6 -49)";
  Player right('r', 7);
  right.cycle();
  right.time = 1;
  const std::string right_lay =
      right.cycle({"(hear 1 referee play_on)", "(see 1 " + mirrored + " ((b) 0.9 90) " + keeper + ")"});
  ASSERT_EQ(std::sscanf(right_lay.c_str(), "(kick %lf %lf)", &power, &dir), 2) << right_lay;
  EXPECT_LT(power, 80) << right_lay;
  EXPECT_LT(dir, 0) << right_lay;
  EXPECT_GT(dir, -90) << right_lay;  // forward, not behind the body

  Player pressed('l', 7);  // the same with an opponent 2.2 m away
  pressed.cycle();
  pressed.time = 1;
  const std::string at_once =
      pressed.cycle({"(hear 1 referee play_on)",
                     "(see 1 " + flags + " ((b) 0.9 90) " + keeper + " ((p \"HELIOS\" 4) 2.2 60))"});
  EXPECT_EQ(at_once.rfind("(kick 100 ", 0), 0u) << at_once;
}

TEST(Tactics, TheNearestPlaysTheRuleSetAndTheOthersHoldTheirSpots) {
  // at (20, 0) in their final third, facing their goal (placed by the flags it sees), too far out
  // to shoot: the ball at its feet is the rule set's
  const std::string flags =
      "((f g r t) 33.25 -12.17) ((f g r b) 33.25 12.17) ((f r 0) 37.5 0) ((f r t 10) 38.81 -14.93) "
      "((f r b 10) 38.81 14.93)";
  Player taker('l', 10);
  const std::string k = in_play_at(taker, flags);
  EXPECT_EQ(taker.tactics.duty(), team::Duty::Chaser);
  EXPECT_EQ(taker.session.stats().decisions, 1);
  EXPECT_EQ(taker.session.stats().rule_kicks, k.rfind("(kick ", 0) == 0 ? 1 : 0) << k;  // counted as sent

  Player back('l', 2);  // at (-35, -22), the ball 40 m ahead: player 10's spot is nearer
  back.cycle();
  back.time = 1;
  const std::string c = back.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 40 0))"});
  EXPECT_EQ(back.tactics.duty(), team::Duty::Support);
  EXPECT_EQ(back.session.stats().decisions, 0);
  EXPECT_EQ(c.rfind("(turn -", 0), 0u) << c;  // toward its spot, shifted up and out: (-32, -30.8)
}

// A loose ball rolling toward a player is its to meet, though a teammate it has left behind is
// nearer it now: number 9 at (-22, 22), the ball 12 m ahead rolling at it at 1.5 m a cycle,
// number 7 2.5 m beyond the ball. A still ball is the nearest's.
TEST(Tactics, APassIsMetByThePlayerItRollsToward) {
  const auto role = [](const std::string& ball) {
    Player p('l', 9);
    p.cycle();
    p.time = 1;
    p.cycle({"(hear 1 referee play_on)", "(see 1 ((b) " + ball + ") ((p \"FuzzySoccer\" 7) 14.5 0))"});
    return p.tactics.duty();
  };
  EXPECT_EQ(role("12 0 -1.5 0"), team::Duty::Chaser);
  EXPECT_NE(role("12 0"), team::Duty::Chaser);
}

// With room in our half the ball at the feet is dribbled upfield rather than left to the rule
// set (whose kicks there went to helios-base 45 times in 45): kicked gently ahead, for the player
// to run after and meet a few cycles on. An opponent in that way makes it shorter and aside.
TEST(Tactics, ABallAtTheFeetWithRoomInOurHalfIsDribbledUpfield) {
  const auto dribble = [](const std::string& opponent, std::string* next = nullptr) {
    Player p('l', 7);  // at (-23, -7), facing their goal
    p.cycle();
    p.time = 1;
    const std::string kick = p.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 0.5 0) " + opponent + ")"});
    EXPECT_EQ(p.session.stats().decisions, 0);
    p.time = 2;
    if (next)
      *next = p.cycle({"(see 2 ((b) 1.3 0 0.8 0) " + opponent + ")"});  // rolling away at 0.8 m a cycle
    return kick;
  };
  std::string next;
  const std::string free = dribble("", &next);
  double power = 0, dir = 0;
  ASSERT_EQ(std::sscanf(free.c_str(), "(kick %lf %lf)", &power, &dir), 2) << free;
  EXPECT_LT(power, 60) << free;                // at most 1.2 m a cycle
  EXPECT_LT(std::abs(dir + 16.9), 5) << free;  // upfield: the body faces the centre spot, 16.9 degrees aside
  EXPECT_EQ(next.rfind("(dash ", 0), 0u) << next;

  const std::string aside = dribble("((p \"HELIOS\" 9) 9 -16.9)");  // 9 m upfield
  double aside_dir = 0;
  ASSERT_EQ(std::sscanf(aside.c_str(), "(kick %lf %lf)", &power, &aside_dir), 2) << aside;
  EXPECT_GT(std::abs(aside_dir - dir), 10) << free << " " << aside;  // shorter, and away from it
}

// A pressed player passes where a teammate meets the ball before any opponent seen in the last
// 30 cycles could get to it: number 7 passes upfield to number 10, but to number 8, aside, when
// an opponent seen 15 cycles before stood on the way to 10 (with the dribble's memory of 10
// cycles, that opponent is forgotten and the pass goes to 10).
TEST(Tactics, APressedPlayerPassesWhereNoOpponentSeenLatelyGetsThereFirst) {
  const auto pass = [](bool blocked) {
    Player seven('l', 7);  // at (-23, -7), facing the centre spot
    seven.cycle();
    for (seven.time = 1; seven.time <= 15; ++seven.time) {
      const std::string t = std::to_string(seven.time);
      const std::string blocker = blocked && seven.time == 1 ? " ((p \"HELIOS\" 5) 15 0)" : "";
      seven.cycle({"(see " + t + " ((b) 0.5 0)" + blocker + ")"});
    }
    const std::string kick = seven.cycle({"(hear 16 referee play_on)",
                                          "(see 16 ((b) 0.5 0) ((p \"FuzzySoccer\" 10) 20 0) ((p "
                                          "\"FuzzySoccer\" 8) 10 -70) ((p \"HELIOS\" 9) 3 100))"});
    double power = 0, dir = 0;
    EXPECT_EQ(std::sscanf(kick.c_str(), "(kick %lf %lf)", &power, &dir), 2) << kick;
    EXPECT_EQ(seven.tactics.stats().passes, 1) << kick;
    return dir;
  };
  EXPECT_LT(std::abs(pass(false)), 12);      // toward number 10
  EXPECT_LT(std::abs(pass(true) + 70), 15);  // toward number 8
}

// In our half outside our third a player with room passes too, when a pass gains more than a
// dribble: number 7, nobody near, passes to number 10 seen 20 m upfield.
TEST(Tactics, UnpressedInOurHalfTheBallIsPassedUpfield) {
  Player seven('l', 7);  // at (-23, -7), facing the centre spot
  seven.cycle();
  seven.time = 1;
  const std::string kick =
      seven.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 0.5 0) ((p \"FuzzySoccer\" 10) 20 0))"});
  EXPECT_EQ(seven.tactics.stats().passes, 1) << kick;
  EXPECT_EQ(seven.tactics.stats().dribbles, 0) << kick;
}

// In play a pass goes only to a teammate seen in the last 20 cycles: a pressed player that has
// seen none of them does not pass to their formation spots, and passes once it sees one there.
TEST(Tactics, InPlayAPassGoesOnlyToATeammateSeenLately) {
  const auto passes = [](const std::string& mates) {
    Player seven('l', 7);  // at (-23, -7), facing the centre spot
    seven.cycle();
    seven.time = 1;
    seven.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 0.5 0) ((p \"HELIOS\" 9) 3 100)" + mates + ")"});
    return seven.tactics.stats().passes;
  };
  EXPECT_EQ(passes(""), 0);
  EXPECT_EQ(passes(" ((p \"FuzzySoccer\" 10) 20 0)"), 1);
}

// A pressed player with no pass or dribble open keeps the ball: one kick moves it to the far
// side of its body from the opponent closing in (3 m ahead), within its reach next cycle. Its
// teammates are all seen out of a pass's range. With the opponent 1.5 m off no spot is out of a
// tackle's reach next cycle, and it does not hold.
TEST(Tactics, APressedPlayerWithNoPassOpenHoldsTheBallAwayFromTheOpponent) {
  const auto kick = [](double opponent, int* holds) {
    Player seven('l', 7);  // at (-23, -7), facing the centre spot
    seven.cycle();
    seven.time = 1;
    std::string mates;
    for (int u = 2; u <= 11; ++u)
      if (u != 7)
        mates += " ((p \"FuzzySoccer\" " + std::to_string(u) + ") 37 " + std::to_string(4 * u - 30) + ")";
    const std::string k =
        seven.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 0.5 0) ((p \"HELIOS\" 9) " +
                                                     std::to_string(opponent) + " 0)" + mates + ")"});
    *holds = seven.tactics.stats().holds;
    return k;
  };
  int holds = 0;
  const std::string held = kick(3, &holds);
  double power = 0, dir = 0;
  ASSERT_EQ(std::sscanf(held.c_str(), "(kick %lf %lf)", &power, &dir), 2) << held;
  EXPECT_EQ(holds, 1) << held;
  EXPECT_GT(std::abs(dir), 150) << held;  // back past the body, away from the opponent ahead
  EXPECT_LT(power, 60) << held;           // about 1.3 m: the ball stays within reach
  kick(1.5, &holds);
  EXPECT_EQ(holds, 0);
}

// With nothing on short of their final third the ball is kept, not left to the rule set (whose
// kick ahead went to the other side nine times in ten): number 7, facing upfield, with opponents
// 6 m off all round (no press, no dribble that one of them does not reach first) holds the ball
// within its reach; facing our goal, it turns with the ball first.
TEST(Tactics, WithNothingOnTheBallIsKeptNotLeftToTheRuleSet) {
  const auto ring = [](const std::string& distance) {  // six opponents round the player
    std::string seen;
    for (int d = -120; d <= 180; d += 60)
      seen += " ((p \"HELIOS\" " + std::to_string(2 + (d + 120) / 60) + ") " + distance + " " +
              std::to_string(d) + ")";
    return seen;
  };
  Player seven('l', 7);  // at (-23, -7), facing the centre spot
  seven.cycle();
  seven.time = 1;
  const std::string k = seven.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 0.5 0)" + ring("6") + ")"});
  EXPECT_EQ(seven.session.stats().decisions, 0) << k;
  EXPECT_EQ(seven.tactics.stats().holds, 1) << k;
  double power = 0, dir = 0;
  ASSERT_EQ(std::sscanf(k.c_str(), "(kick %lf %lf)", &power, &dir), 2) << k;
  EXPECT_LT(power, 60) << k;  // the ball stays within reach

  // and the same at (5, 0) in their half facing our goal (placed by the flags it sees), the still
  // ball at its feet: it turns upfield with the ball first
  const std::string flags =
      "((f g l t) 57.93 6.95) ((f g l b) 57.93 -6.95) ((f l 0) 62.5 0) ((f l t 10) 63.29 9.09) "
      "((f l b 10) 63.29 -9.09)";
  Player back('l', 7);  // 5.6 m off: the ball, 0.5 m toward our goal, is 5.1 m from the nearest
  const std::string t = in_play_at(back, flags, ring("5.6"));
  EXPECT_EQ(back.session.stats().decisions, 0) << t;
  double moment = 0;
  ASSERT_EQ(std::sscanf(t.c_str(), "(turn %lf)", &moment), 1) << t;
  EXPECT_GT(std::abs(moment), 90) << t;
}

// In their half short of the final third the ball at the feet is the planner's, not the rule
// set's (whose kicks there went to the other side 95 times in 100 when our team played itself):
// number 7 at (5, 0), facing their goal, nobody near, passes to number 10 open 15 m ahead.
TEST(Tactics, InTheirHalfShortOfTheFinalThirdTheBallIsPlayedByThePlanner) {
  const std::string flags =
      "((f g r t) 48.01 -8.4) ((f g r b) 48.01 8.4) ((f r 0) 52.5 0) ((f r t 10) 53.44 -10.8) "
      "((f r b 10) 53.44 10.8) ((f r t 20) 56.18 -20.9) ((f r b 20) 56.18 20.9)";
  Player seven('l', 7);
  const std::string k = in_play_at(seven, flags, " ((p \"FuzzySoccer\" 10) 15 10)");
  EXPECT_EQ(seven.session.stats().decisions, 0) << k;
  EXPECT_EQ(seven.tactics.stats().passes, 1) << k;
}

// In our third a ball at the feet with no pass on is dribbled out where no opponent gets to it
// first, not cleared (helios-base took four clearances in five): number 3 at (-35, -7), facing
// their goal, an opponent 15 m ahead, no teammate seen. With the opponent at its feet, it clears.
TEST(Tactics, InOurThirdTheBallIsDribbledOutRatherThanCleared) {
  Player three('l', 3);
  const std::string k = in_play_at(three, "", " ((p \"HELIOS\" 9) 15 0)");
  EXPECT_EQ(three.tactics.stats().dribbles, 1) << k;
  double power = 0;
  ASSERT_EQ(std::sscanf(k.c_str(), "(kick %lf", &power), 1) << k;
  EXPECT_LT(power, 60) << k;  // a clearance goes at full power
  Player pressed('l', 3);
  in_play_at(pressed, "", " ((p \"HELIOS\" 9) 1.5 10)");
  EXPECT_EQ(pressed.tactics.stats().dribbles, 0);
}

// A clearance goes the way where no opponent gets to the ball first: number 3 at (-35, -7),
// facing their goal, pressed by an opponent 1.5 m off to its right (too near to hold the ball
// from), with another 8 m off in the way toward the nearer wing that clearances used to take
// unchecked (35 degrees left).
TEST(Tactics, AClearanceGoesWhereNoOpponentMeetsItFirst) {
  Player three('l', 3);
  const std::string k = in_play_at(three, "", " ((p \"HELIOS\" 9) 1.5 60) ((p \"HELIOS\" 8) 8 -35)");
  EXPECT_EQ(three.tactics.stats().clears, 1) << k;
  double power = 0, dir = 0;
  ASSERT_EQ(std::sscanf(k.c_str(), "(kick %lf %lf)", &power, &dir), 2) << k;
  EXPECT_GT(std::abs(dir + 35), 20) << k;
}

// A pressed player holds the ball where no opponent can kick or tackle it next cycle, and a
// tackle reaches only ahead of the tackler: number 7 at (-23, -7), an opponent 1.8 m off 40
// degrees to its left and nobody else seen. Facing away (the see's body direction), it must
// turn before it can tackle, and the ball is held on the far side; facing this player, one
// dash brings every spot within its tackle, and nothing is held. (A hold that kept 3 m from
// every opponent held neither.)
TEST(Tactics, APressedPlayerHoldsTheBallOnlyWhereTheOpponentCannotTackleItNextCycle) {
  Player away('l', 7);
  const std::string k = in_play_at(away, "", " ((p \"HELIOS\" 9) 1.8 40 0 0 40 40)");
  EXPECT_EQ(away.tactics.stats().holds, 1) << k;
  Player facing('l', 7);
  const std::string f = in_play_at(facing, "", " ((p \"HELIOS\" 9) 1.8 40 0 0 -140 -140)");
  EXPECT_EQ(facing.tactics.stats().holds, 0) << f;
}

// In our third, an unpressed player with no pass or dribble on holds the ball rather than clear
// it to where helios-base meets it (two in three of our first touches after winning the ball
// were clearances, and helios-base played the ball next after two in three of those): number 3
// at (-35, -7), facing their goal, opponents 7 m off ahead and 40 degrees either side.
TEST(Tactics, InOurThirdAnUnpressedPlayerHoldsTheBallRatherThanClearItToThem) {
  Player three('l', 3);
  const std::string k =
      in_play_at(three, "", " ((p \"HELIOS\" 9) 7 0) ((p \"HELIOS\" 8) 7 40) ((p \"HELIOS\" 7) 7 -40)");
  EXPECT_EQ(three.tactics.stats().holds, 1) << k;
  EXPECT_EQ(three.tactics.stats().clears, 0) << k;
}

// Short of their final third a pressed player with nothing safe (no pass, dribble or hold)
// clears the ball where no opponent meets it first, rather than leave it to the rule set, whose
// kicks there went to the other side 24 times in 25: number 7 at (-23, -7), an opponent 1 m
// ahead, nobody else seen.
TEST(Tactics, ShortOfTheFinalThirdAPlayerWithNothingSafeClearsTheBall) {
  Player seven('l', 7);
  const std::string k = in_play_at(seven, "", " ((p \"HELIOS\" 9) 1 0)");
  EXPECT_EQ(seven.session.stats().decisions, 0) << k;
  EXPECT_EQ(seven.tactics.stats().clears, 1) << k;
}

// A kick is exact only at the speed asked: a ball lying still half a metre ahead leaves at most
// at about 2.6 m a cycle (kick_power_rate 0.027, less for its distance from the body). Every
// pass the planner offers is one that one kick gives: with passes asked at 2.8 m a cycle
// counted as exact, the ball left at 1.9 and helios-base took it.
TEST(Tactics, APassIsPlannedOnlyAtASpeedOneKickGivesTheBall) {
  Player seven('l', 7);  // at (-23, -7), facing the centre spot
  seven.cycle();
  // the cycle's messages without its think: the world as the kick is chosen, before it is sent
  for (const std::string& m :
       {sense_body(1, 1), std::string("(hear 1 referee play_on)"),
        std::string("(see 1 ((b) 0.5 0) ((p \"FuzzySoccer\" 10) 25 0) ((p \"FuzzySoccer\" 8) "
                    "20 -60) ((p \"HELIOS\" 9) 4 100))")})
    seven.session.handle(m, seven.out);
  const team::Situation s(seven.session.world(), team::default_formation());
  const team::Kick hard = team::plan_kick(s, 0, 2.8);
  EXPECT_FALSE(hard.exact);
  EXPECT_LT(hard.speed, 2.7);
  EXPECT_GT(hard.speed, 2.4);
  const team::Kick soft = team::plan_kick(s, 0, 1.6);
  EXPECT_TRUE(soft.exact);
  EXPECT_NEAR(soft.speed, 1.6, 1e-9);
  const std::vector<team::BallMove> moves =
      team::candidates(s, {.passes = true, .dribbles = true, .holds = true});
  int passes = 0;
  for (const team::BallMove& m : moves) {
    passes += m.kind == team::Move::Pass || m.kind == team::Move::ThroughPass;
    EXPECT_TRUE(team::plan_kick(s, m.direction, m.speed).exact) << m.speed << " " << m.direction;
  }
  EXPECT_GT(passes, 0);
}

// Of two of ours with the ball within kicking reach, the lower number plays it and the other
// steps off: two kicks in one cycle add up and send the ball neither's way.
TEST(Tactics, OfTwoPlayersAtTheBallInPlayTheLowerNumberKicks) {
  const auto command = [](int unum, int mate) {
    Player p('l', unum);
    p.cycle();
    p.time = 1;
    return p.cycle({"(hear 1 referee play_on)",
                    "(see 1 ((b) 0.5 0) ((p \"FuzzySoccer\" " + std::to_string(mate) + ") 1.2 30))"});
  };
  EXPECT_EQ(command(7, 8).rfind("(kick ", 0), 0u) << command(7, 8);
  const std::string eight = command(8, 7);
  EXPECT_NE(eight.rfind("(kick ", 0), 0u) << eight;
  EXPECT_FALSE(eight.empty());
  // a teammate out of reach of the ball leaves it to this one
  Player p('l', 8);
  p.cycle();
  p.time = 1;
  const std::string alone =
      p.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 0.5 0) ((p \"FuzzySoccer\" 7) 3 30))"});
  EXPECT_EQ(alone.rfind("(kick ", 0), 0u) << alone;
}

// The passer says its pass in librcsc's pass part (receiver, receive point, the ball as kicked),
// and the receiver that hears it leaves its role to meet the ball there: the ball it does not
// see at the receive point, the ball it sees on its way.
TEST(Tactics, APasserSaysItsPassAndTheReceiverGoesToMeetIt) {
  Player seven('l', 7);  // at (-23, -7), facing the centre spot, the ball at its feet, pressed
  seven.cycle();
  seven.time = 1;
  const std::string kick =
      seven.cycle({"(hear 1 referee play_on)",
                   "(see 1 ((b) 0.5 0) ((p \"FuzzySoccer\" 10) 20 0) ((p \"HELIOS\" 9) 3 100))"});
  ASSERT_EQ(kick.rfind("(kick ", 0), 0u) << kick;
  ASSERT_EQ(seven.tactics.stats().passes, 1);
  ASSERT_EQ(seven.said.rfind("(say \"p", 0), 0u) << seven.said;
  const std::string part = seven.said.substr(6, 10);
  const rcss::say::Heard h = rcss::say::decode(part, 3.0);
  ASSERT_TRUE(h.pass) << seven.said;
  EXPECT_EQ(h.pass->receiver, 10);
  EXPECT_NEAR(h.pass->ball.pos.x, -22.5, 0.5);  // the ball at 7's feet, 0.5 m toward the centre spot
  EXPECT_GT(h.pass->receive_point.x, -15);      // met upfield, near where 10 stands (about -4)
  EXPECT_GT(h.pass->ball.vel.x, 1);             // rolling upfield

  Player ten('l', 10);  // at its spot (-1, -10.5), the ball 20 m away and unseen this cycle
  ten.cycle();
  ten.time = 1;
  ten.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 20 -150))"});
  ten.time = 5;
  std::string run = ten.cycle({"(hear 5 30 our 7 \"" + part + "\")"});
  EXPECT_EQ(ten.tactics.duty(), team::Duty::Receiver);
  // at full power, though 20 m from the ball the half's stamina budget would hold it to 45
  for (ten.time = 6; run.rfind("(dash ", 0) != 0 && ten.time < 8; ++ten.time) run = ten.cycle();
  double power = 0;
  ASSERT_EQ(std::sscanf(run.c_str(), "(dash %lf", &power), 1) << run;
  EXPECT_EQ(power, 100) << run;
  Player nine('l', 9);  // the same pass heard by another: not its business
  nine.cycle();
  nine.time = 1;
  nine.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 30 -170))"});
  nine.time = 5;
  nine.cycle({"(hear 5 30 our 7 \"" + part + "\")"});
  EXPECT_NE(nine.tactics.duty(), team::Duty::Receiver);
}

// A receiver meets the pass on its way though it does not see the ball again: the ball said
// with the pass rolls on in its world, so it keeps one course, and turns at most once.
TEST(Tactics, AReceiverThatNoLongerSeesTheBallKeepsItsCourseToMeetIt) {
  Player seven('l', 7);  // at (-23, -7), facing the centre spot, the ball at its feet, pressed
  seven.cycle();
  seven.time = 1;
  seven.cycle({"(hear 1 referee play_on)",
               "(see 1 ((b) 0.5 0) ((p \"FuzzySoccer\" 10) 20 20) ((p \"HELIOS\" 9) 3 100))"});
  ASSERT_EQ(seven.tactics.stats().passes, 1);
  const std::string part = seven.said.substr(6, 10);
  Player ten('l', 10);  // at its spot (-1, -10.5), facing the centre spot, the ball behind it
  ten.cycle();
  ten.time = 1;
  ten.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 20 -150))"});
  ten.time = 2;
  std::vector<std::string> commands{ten.cycle({"(hear 2 30 our 7 \"" + part + "\")"})};
  for (ten.time = 3; ten.time <= 8; ++ten.time) commands.push_back(ten.cycle());
  int turns = 0;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    EXPECT_EQ(ten.tactics.duty(), team::Duty::Receiver);
    if (commands[i].rfind("(turn ", 0) == 0) {
      ++turns;
      EXPECT_TRUE(i == 0 || commands[i - 1].rfind("(turn ", 0) == 0) << i << ": " << commands[i];
    }
  }
  EXPECT_LE(turns, 1) << commands[0] << " " << commands[1] << " " << commands[2];
}

// The ball's velocity is as it rolls now: what the last see showed, decayed every cycle since.
TEST(Tactics, TheBallUnseenForCyclesRollsSlowerByItsDecay) {
  Player p('l', 7);
  p.cycle();
  p.time = 1;
  p.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 10 0 -1 0))"});
  for (p.time = 2; p.time <= 4; ++p.time) p.cycle();
  const team::Situation s(p.session.world(), team::default_formation());
  EXPECT_NEAR(std::hypot(s.ball_v.x, s.ball_v.y), std::pow(0.94, 3), 0.02);
}

// The planner scores every candidate with one evaluator: with the space beyond number 10 free,
// the pass goes through into it, for 10 to run onto; with an opponent seen there, it does not.
TEST(Tactics, AThroughPassGoesIntoTheSpaceBeyondAForwardWhenNoOpponentIsThere) {
  const auto receive_x = [](const std::string& beyond) {
    Player seven('l', 7);  // at (-23, -7), facing the centre spot, pressed
    seven.cycle();
    seven.time = 1;
    const std::string kick = seven.cycle({"(hear 1 referee play_on)",
                                          "(see 1 ((b) 0.5 0) ((p \"FuzzySoccer\" 10) 20 0) "
                                          "((p \"HELIOS\" 9) 3 100)" +
                                              beyond + ")"});
    EXPECT_EQ(kick.rfind("(kick ", 0), 0u) << kick;
    const rcss::say::Heard h = rcss::say::decode(seven.said.size() > 6 ? seven.said.substr(6, 10) : "", 3.0);
    return h.pass ? h.pass->receive_point.x : -100.0;
  };
  const double free = receive_x("");
  EXPECT_GT(free, -2) << "10 stands near x = -4: the ball is met beyond it";
  const double blocked = receive_x(" ((p \"HELIOS\" 4) 27 0)");  // 7 m beyond 10
  EXPECT_LT(blocked, free - 3);
}

// One teammate is heard a cycle: each player listens to the one it believes nearest the ball,
// who says where the ball is, and tells the server only when that changes.
TEST(Tactics, EachPlayerListensToTheTeammateNearestTheBall) {
  Player back('l', 2);  // at (-35, -22); number 3 (-35, -7) is seen nearer the ball ahead
  back.cycle();
  back.time = 1;
  back.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 10 30) ((p \"FuzzySoccer\" 3) 8 60))"});
  EXPECT_EQ(back.attention, "(attentionto our 3)");
  back.time = 2;
  back.cycle({"(see 2 ((b) 10 30) ((p \"FuzzySoccer\" 3) 8 60))"});
  EXPECT_EQ(back.attention, "");  // unchanged: not said again
}

// A ball 1.5 m ahead is out of kicking reach (1.085 m) but a tackle wins it 82% of the time:
// tackled when an opponent is at it, straight ahead (the body faces their goal: the strongest
// push upfield); a loose ball is not (a tackle holds the tackler 10 cycles).
TEST(Tactics, ABallAtAnOpponentsFeetInOurHalfIsTackledUpfield) {
  Player back('l', 3);  // at (-35, -7)
  back.cycle();
  back.time = 1;
  EXPECT_EQ(back.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 1.5 0) ((p \"HELIOS\" 9) 2.2 0))"}),
            "(tackle 0)");
  EXPECT_EQ(back.tactics.stats().tackles, 1);
  back.time = 2;  // 2.5 m ahead: a tackle would fail more often than not
  EXPECT_EQ(back.cycle({"(see 2 ((b) 2.5 0) ((p \"HELIOS\" 9) 3.2 0))"}).rfind("(tackle", 0),
            std::string::npos);

  Player loose('l', 3);
  loose.cycle();
  loose.time = 1;
  const std::string c = loose.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 1.5 0))"});
  EXPECT_EQ(c.rfind("(tackle", 0), std::string::npos) << c;
  EXPECT_EQ(loose.tactics.stats().tackles, 0);
}

// Outside our third, a ball at an opponent's feet is tackled as a foul (98% at foul_exponent 10
// from 1.5 m), but not with a card shown (a second is a red one), not in our third (its free
// kick is a chance at our goal), and not of a ball beyond the opponent's kicking reach (the server
// tackles that at the plain odds). The foul's odds reach further: a ball 1.7 m ahead fails 20%
// of the time as a foul, 38% as a tackle.
TEST(Tactics, AFoulTackleOnlyOutsideOurThirdWithoutACard) {
  // at (-10, -5) in the middle third, facing their goal
  const std::string mid =
      "((f c) 11.18 27) ((f c t) 30.68 -71) ((f c b) 40.26 76) ((f p r c) 46.27 6) "
      "((f p r t) 48.43 -18) ((f p r b) 52.43 29) ";
  const auto tackle = [](const std::string& seen, const std::string& card, const std::string& flags) {
    Player p('l', 7);
    p.card = card;
    p.cycle();
    p.time = 1;
    const std::string c = p.cycle({"(hear 1 referee play_on)", "(see 1 " + flags + seen + ")"});
    EXPECT_EQ(p.tactics.stats().fouls, c.find(" on)") != std::string::npos ? 1 : 0) << c;
    return c;
  };
  const std::string at_feet = "((b) 1.5 0) ((p \"HELIOS\" 9) 2.2 0)";
  EXPECT_EQ(tackle(at_feet, "none", mid), "(tackle 0 on)");
  EXPECT_EQ(tackle(at_feet, "yellow", mid), "(tackle 0)");
  EXPECT_EQ(tackle("((b) 1.5 0) ((p \"HELIOS\" 9) 3.2 0)", "none", mid), "(tackle 0)");  // 1.7 m from it
  EXPECT_EQ(tackle("((b) 1.7 0) ((p \"HELIOS\" 9) 2.4 0)", "none", mid), "(tackle 0 on)");
  EXPECT_NE(tackle("((b) 1.7 0) ((p \"HELIOS\" 9) 2.4 0)", "yellow", mid).rfind("(tackle", 0), 0u);
  // at (-45, -5) in our penalty area
  const std::string ours =
      "((f c) 45.28 6) ((f c t) 53.54 -33) ((f c b) 59.55 41) ((f p l c) 10.30 29) "
      "((f p l t) 17.63 -59) ((f p l b) 26.72 70) ";
  EXPECT_EQ(tackle(at_feet, "none", ours), "(tackle 0)");
}

// A player that its tackle holds sends no body command (rcssserver would drop it), and its
// teammates leave the ball to the next nearest: number 3 at (-35, -7), the ball 5 m ahead,
// number 4 half a metre from it. While 4 stands there, 3 covers; once 4 is seen frozen by its
// tackle, 3 goes to the ball.
TEST(Tactics, APlayerFrozenByItsTackleLeavesTheBallToTheNextNearest) {
  Player frozen('l', 3);
  frozen.cycle();
  frozen.time = 1;
  frozen.frozen = 4;
  EXPECT_EQ(frozen.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 5 0))"}), "");
  EXPECT_EQ(frozen.tactics.duty(), team::Duty::Frozen);
  EXPECT_EQ(frozen.tactics.stats().frozen, 1);
  frozen.time = 2;
  frozen.frozen = 0;
  EXPECT_NE(frozen.cycle({"(see 2 ((b) 5 0))"}), "");

  const auto duty = [](const std::string& mate) {
    Player back('l', 3);
    back.cycle();
    back.time = 1;
    back.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 5 0) " + mate + ")"});
    return back.tactics.duty();
  };
  EXPECT_NE(duty("((p \"FuzzySoccer\" 4) 4.6 -4)"), team::Duty::Chaser);
  EXPECT_EQ(duty("((p \"FuzzySoccer\" 4) 4.6 -4 t)"), team::Duty::Chaser);
}

// A cover near the spot goal side of a dribbler dashes there aside at once: a turn would take
// the cycle, and the dribble's next kick moves the spot again.
TEST(Tactics, ACoverNearItsSpotDashesAsideRatherThanTurn) {
  Player back('l', 3);  // at (-35, -7), facing their goal; the ball 4 m away at 60 degrees, dribbled
  back.cycle();
  back.time = 1;
  const std::string c =
      back.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 4 60) ((p \"HELIOS\" 9) 4.8 60))"});
  EXPECT_EQ(back.tactics.duty(), team::Duty::Cover);
  double power = 0, dir = 0;
  ASSERT_EQ(std::sscanf(c.c_str(), "(dash %lf %lf)", &power, &dir), 2) << c;
  EXPECT_EQ(power, 100) << c;
  EXPECT_NEAR(dir, 82, 5) << c;  // toward (-34.5, -3.3), 1.5 m from the ball toward our goal
}

// Beyond 20 m the server names a player's team but not its number: the player is tracked as
// the one of that team that could have got there since it was last seen.
TEST(Tactics, AnOpponentFollowedBeyondTheDistanceTheServerNamesIt) {
  Player back('l', 3);  // at (-35, -7), facing their goal
  back.cycle();
  back.time = 1;
  back.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 30 0) ((p \"HELIOS\" 9) 19 0))"});
  const rcss::Mate& nine = back.session.world().opponent(9);
  ASSERT_EQ(nine.seen_step, back.session.world().step());
  EXPECT_NEAR(nine.at.x, -16, 0.2);
  back.time = 2;  // a cycle on, 2 m further: it; 30 m away at 40 degrees: nobody known
  back.cycle({"(see 2 ((b) 30 0) ((p \"HELIOS\") 21 0) ((p \"HELIOS\") 30 40))"});
  EXPECT_EQ(nine.seen_step, back.session.world().step());
  EXPECT_NEAR(nine.at.x, -14, 0.2);
  EXPECT_NEAR(nine.at.y, -7, 0.2);
  for (int o = 1; o <= 11; ++o) {
    if (o != 9) {
      EXPECT_LT(back.session.world().opponent(o).seen_step, 0) << o;
    }
  }
}

// An opponent seen without a number that is nobody seen before is kept where it was seen: while
// the head looks away, for 30 cycles, and not once the cone shows its place empty.
TEST(Tactics, AnOpponentSeenOnlyWithoutANumberIsKeptUntilItsPlaceIsSeenEmpty) {
  Player back('l', 3);  // at (-35, -7), facing their goal
  back.cycle();
  back.time = 1;
  back.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 30 0) ((p \"HELIOS\") 30 40))"});
  const std::vector<rcss::Mate>& kept = back.session.world().unnamed_opponents();
  ASSERT_EQ(kept.size(), 1u);
  back.head = -90;  // looking away: the opponent's place 130 degrees off the head
  for (back.time = 2; back.time <= 31; ++back.time)
    back.cycle({"(see " + std::to_string(back.time) + " ((b) 30 90))"});
  EXPECT_EQ(kept.size(), 1u);
  back.cycle({"(see 32 ((b) 30 90))"});
  EXPECT_EQ(kept.size(), 0u);  // 31 cycles old
  Player again('l', 3);
  again.cycle();
  again.time = 1;
  again.cycle({"(hear 1 referee play_on)", "(see 1 ((b) 30 0) ((p \"HELIOS\") 30 40))"});
  again.time = 2;
  again.cycle({"(see 2 ((b) 30 0))"});  // 40 degrees off the head, inside the cone, and gone
  EXPECT_TRUE(again.session.world().unnamed_opponents().empty());
}

// A pass checks the opponents the server shows without a number too: one on the way to number
// 10 (who is 22 m ahead) sends the pass aside, toward number 8.
TEST(Tactics, APassIsNotPlayedThroughAnOpponentSeenWithoutANumber) {
  const auto pass = [](const std::string& blocker) {
    Player seven('l', 7);  // at (-23, -7), facing the centre spot
    seven.cycle();
    seven.time = 1;
    const std::string kick =
        seven.cycle({"(hear 1 referee play_on)",
                     "(see 1 ((b) 0.5 0) ((p \"FuzzySoccer\" 10) 22 0) ((p \"FuzzySoccer\" 8) "
                     "10 -70) ((p \"HELIOS\" 9) 3 100)" +
                         blocker + ")"});
    double power = 0, dir = 0;
    EXPECT_EQ(std::sscanf(kick.c_str(), "(kick %lf %lf)", &power, &dir), 2) << kick;
    EXPECT_EQ(seven.tactics.stats().passes, 1) << kick;
    return dir;
  };
  EXPECT_LT(std::abs(pass("")), 12);                        // toward number 10
  EXPECT_GT(std::abs(pass(" ((p \"HELIOS\") 12 0)")), 30);  // aside, not through it
}

TEST(Tactics, OurKickInIsTakenByTheNearestAndTheirsKeepsUsAway) {
  Player ours('l', 7);  // at (-23, -7), the ball 5 m ahead
  ours.cycle();
  ours.time = 1;
  EXPECT_EQ(ours.cycle({"(hear 1 referee kick_in_l)", "(see 1 ((b) 5 0))"}), "(dash 100)");
  EXPECT_EQ(ours.tactics.duty(), team::Duty::Taker);

  Player theirs('l', 7);
  theirs.cycle();
  theirs.time = 1;
  const std::string c = theirs.cycle({"(hear 1 referee kick_in_r)", "(see 1 ((b) 5 0))"});
  EXPECT_EQ(theirs.tactics.duty(), team::Duty::KeepAway);
  EXPECT_EQ(c.rfind("(turn ", 0), 0u) << c;  // away from the ball, to its spot behind
  EXPECT_GT(std::abs(std::stod(c.substr(6))), 90) << c;
}

}  // namespace

// A hostile server's uniform number never indexes the formation: an init numbered outside 1-11,
// first or in mid-game, is a malformed message the player skips (it used to crash the team).
TEST(Tactics, AnOutOfRangeUniformNumberFromTheServerIsSkipped) {
  for (const std::string n : {"100000000", "2147483647", "0", "-3", "12", "99999999999"}) {
    Player p('l', 2, "play_on");
    const int ignored = p.session.stats().ignored;
    p.session.handle("(init l " + n + " play_on)", p.out);
    EXPECT_EQ(p.session.stats().ignored, ignored + 1) << n;
    EXPECT_EQ(p.session.world().unum(), 2) << n;
    p.cycle({"(see 1 ((b) 10 0) ((p \"FuzzySoccer\" " + n + ") 5 10))"});  // a bad number seen: skipped too
    EXPECT_EQ(p.session.stats().ignored, ignored + 2) << n;

    team::Tactics tactics(team::default_formation(), false);
    rcss::Session first(engine(), Player::config(2), &tactics);
    std::vector<std::string> out;
    first.handle("(init l " + n + " before_kick_off)", out);
    EXPECT_FALSE(first.connected()) << n;
    first.handle(sense_body(0, 0), out);
    first.handle("(think)", out);
  }
}

namespace {

// The real server's messages with every number replaced, one at a time, by a hostile value: a
// team player and a lone player handle each and play a cycle after it without undefined
// behaviour (the sanitized build runs this too). The messages are the first of each kind in the
// real rcssserver 19 transcripts: init, server_param, player_param, player_type, see, sense_body, hear.
TEST(Tactics, HostileNumbersInEveryFieldOfTheServersMessagesAreSurvived) {
  std::map<std::string, std::string> first;  // kind -> message
  for (const char* f : {"player_init_v19.txt", "goal_episode.txt"}) {
    std::ifstream in(test_support::source_path(std::string("tests/rcss/fixtures/") + f));
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("S> ", 0) != 0) continue;
      std::size_t at = 0;
      for (int field = 0; field < 3 && at != std::string::npos; ++field) at = line.find(' ', at + 1);
      if (at == std::string::npos) continue;
      const std::string m = line.substr(at + 1);
      first.emplace(m.substr(1, m.find_first_of(" )") - 1), m);
    }
  }
  for (const char* kind :
       {"init", "server_param", "player_param", "player_type", "see", "sense_body", "hear"})
    ASSERT_TRUE(first.count(kind)) << kind;
  const std::vector<std::string> hostile = {
      "2147483647", "-2147483648", "99999999999999999999", "1e308", "-1e308", "nan", "inf", "-0"};
  int variants = 0;
  for (const auto& [kind, message] : first) {
    for (std::size_t at = 0; at < message.size();) {  // each number of the message in turn
      const std::size_t start = message.find_first_of("-0123456789", at);
      if (start == std::string::npos) break;
      std::size_t end = message.find_first_of(" ()", start);
      if (end == std::string::npos) end = message.size();
      at = end;
      if (start > 0 && std::isalpha(static_cast<unsigned char>(message[start - 1]))) continue;  // in a word
      for (const std::string& v : hostile) {
        const std::string bad = message.substr(0, start) + v + message.substr(end);
        Player team('l', 7, "play_on");
        team.session.handle(bad, team.out);
        team.cycle({"(see 1 ((b) 10 0) ((p \"FuzzySoccer\" 8) 5 10))"});
        rcss::Session lone(engine(), Player::config(9));
        std::vector<std::string> out;
        lone.handle("(init r 9 play_on)", out);
        lone.handle(bad, out);
        lone.handle(sense_body(1, 0), out);
        lone.handle("(think)", out);
        ++variants;
      }
    }
  }
  EXPECT_GT(variants, 1000);
  std::printf("[ hostile  ] %d messages with a hostile number survived\n", variants);
}

}  // namespace
