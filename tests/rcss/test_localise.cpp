// Localisation error: synthetic sees made with the server's exact quantisation, and captured
// sees against the trainer's see_global ground truth for the same cycles.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "fixture.hpp"
#include "rcss/localise.hpp"
#include "rcss/world.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Truth {
  double t_ms, x, y, body;
};

// The server's quantisation (landmarks.md): Quantize(exp(Quantize(log(d + EPS), q)), 0.1).
double quantise(double d, double q) {
  auto qz = [](double v, double s) { return std::rint(v / s) * s; };
  return qz(std::exp(qz(std::log(d + 1e-10), q)), 0.1);
}

std::vector<rcss::SeenObject> synthetic_see(double x, double y, double head, double half_cone,
                                            std::mt19937_64* gaussian) {
  std::vector<rcss::SeenObject> out;
  std::normal_distribution<double> n01(0, 1);
  for (std::size_t i = 0; i < rcss::landmarks().size(); ++i) {
    const rcss::Landmark& l = rcss::landmarks()[i];
    const double d = std::hypot(l.x - x, l.y - y);
    const double b = rcss::normalize_deg(std::atan2(l.y - y, l.x - x) / kDeg - head);
    if (std::abs(b) > half_cone) continue;
    rcss::SeenObject o;
    o.type = rcss::SeenObject::Type::Flag;
    o.landmark = static_cast<int>(i);
    o.has_distance = true;
    o.distance = gaussian ? std::max(0.0, d + n01(*gaussian) * d * 0.0025) : quantise(d, 0.01);
    o.direction = std::rint(b);
    out.push_back(o);
  }
  return out;
}

struct Errors {
  double sum = 0, worst = 0, heading_worst = 0;
  int n = 0;
  void add(double e, double h) {
    sum += e;
    worst = std::max(worst, e);
    heading_worst = std::max(heading_worst, std::abs(h));
    ++n;
  }
  double mean() const { return n ? sum / n : 0; }
};

TEST(Localise, SyntheticQuantisedAndGaussianSees) {
  for (const bool gaussian : {false, true}) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> ux(-50, 50), uy(-32, 32), ua(-180, 180);
    rcss::NoiseModel noise;
    noise.kind = gaussian ? rcss::SeeNoise::Gaussian : rcss::SeeNoise::Quantised;
    Errors e;
    for (int i = 0; i < 400; ++i) {
      const double x = ux(rng), y = uy(rng), head = ua(rng);
      const auto see = synthetic_see(x, y, head, 60, gaussian ? &rng : nullptr);
      const rcss::Fix f = rcss::localise(see, noise, nullptr);
      if (see.size() < 2) continue;
      ASSERT_TRUE(f.ok) << x << "," << y << "," << head;
      e.add(std::hypot(f.pose.x - x, f.pose.y - y), rcss::normalize_deg(f.pose.head - head));
    }
    std::printf("[ synthetic %s ] %d sees: mean %.3f m, worst %.3f m, heading worst %.2f deg\n",
                gaussian ? "gaussian " : "quantised", e.n, e.mean(), e.worst, e.heading_worst);
    EXPECT_GT(e.n, 300);
    EXPECT_LT(e.mean(), 0.15);
    EXPECT_LT(e.worst, 1.0);
    EXPECT_LT(e.heading_worst, 1.5);
  }
}

// see_global of the trainer: TeamA 1's position and body direction, per cycle and time.
std::map<int, std::vector<Truth>> ground_truth() {
  std::map<int, std::vector<Truth>> truth;
  rcss::Decoder d;
  for (const auto& line : rcss_test::read_capture("trainer_session.txt")) {
    if (!line.from_server) continue;
    const rcss::Message& m = d.decode(line.text);
    if (m.kind != rcss::Message::Kind::SeeGlobal) continue;
    for (const auto& o : m.objects)
      if (o.type == rcss::SeenObject::Type::Player && o.team == "TeamA" && o.unum == 1)
        truth[m.time].push_back({line.t_ms, o.x, o.y, o.body_direction});
  }
  return truth;
}

const Truth* nearest(const std::map<int, std::vector<Truth>>& truth, int cycle, double t_ms) {
  const auto it = truth.find(cycle);
  if (it == truth.end()) return nullptr;
  const Truth* best = nullptr;
  for (const Truth& t : it->second)
    if (!best || std::abs(t.t_ms - t_ms) < std::abs(best->t_ms - t_ms)) best = &t;
  return best && std::abs(best->t_ms - t_ms) < 5 ? best : nullptr;
}

// The stated bound: localised positions within 0.5 m of the truth in every captured see (mean
// under 0.2 m), headings within 2 degrees.
TEST(Localise, CapturedSeesAgainstTrainerGroundTruth) {
  const auto truth = ground_truth();
  ASSERT_FALSE(truth.empty());
  rcss::Decoder d;
  rcss::WorldModel world;
  Errors fix, model;
  for (const auto& line : rcss_test::read_capture("goal_episode.txt")) {
    if (!line.from_server) continue;
    const rcss::Message& m = d.decode(line.text);
    world.apply(m);
    if (m.kind != rcss::Message::Kind::See) continue;
    const Truth* t = nearest(truth, m.time, line.t_ms);
    if (!t) continue;
    const rcss::Fix f = rcss::localise(m.objects, world.noise(), nullptr);
    ASSERT_TRUE(f.ok) << line.text;
    fix.add(std::hypot(f.pose.x - t->x, f.pose.y - t->y), rcss::normalize_deg(f.pose.head - t->body));
    model.add(std::hypot(world.pose().x - t->x, world.pose().y - t->y),
              rcss::normalize_deg(world.pose().body - t->body));
  }
  std::printf(
      "[ captured ] %d sees: fix mean %.3f m worst %.3f m (heading worst %.2f deg); "
      "world model mean %.3f m worst %.3f m\n",
      fix.n, fix.mean(), fix.worst, fix.heading_worst, model.mean(), model.worst);
  EXPECT_GT(fix.n, 50);
  EXPECT_LT(fix.mean(), 0.2);
  EXPECT_LT(fix.worst, 0.5);
  EXPECT_LT(fix.heading_worst, 2.0);
  EXPECT_LT(model.worst, 0.5);
}

// A player standing at (-10, 0) facing 0 (gaussian_see.txt): both noise models localise it.
TEST(Localise, GaussianCaptureOfAStillPlayer) {
  rcss::Decoder d;
  rcss::WorldModel world;
  Errors quantised, gaussian;
  for (const auto& line : rcss_test::read_capture("gaussian_see.txt")) {
    if (!line.from_server) continue;
    const rcss::Message& m = d.decode(line.text);
    if (m.kind == rcss::Message::Kind::Ok && m.text == "gaussian_see")
      world.set_noise(rcss::SeeNoise::Gaussian);
    world.apply(m);
    if (m.kind != rcss::Message::Kind::See) continue;
    const double e = std::hypot(world.pose().x + 10, world.pose().y);
    (world.noise().kind == rcss::SeeNoise::Gaussian ? gaussian : quantised).add(e, world.pose().body);
  }
  std::printf("[ still player ] quantised %d sees worst %.3f m; gaussian %d sees mean %.3f worst %.3f m\n",
              quantised.n, quantised.worst, gaussian.n, gaussian.mean(), gaussian.worst);
  EXPECT_GE(quantised.n, 12);
  EXPECT_EQ(gaussian.n, 12);
  EXPECT_LT(quantised.worst, 0.3);
  EXPECT_LT(gaussian.worst, 0.3);
  EXPECT_LT(gaussian.heading_worst, 1.0);
}

TEST(Localise, DegradesWithFewLandmarks) {
  rcss::NoiseModel noise;
  auto see = synthetic_see(-10, 5, 20, 60, nullptr);
  ASSERT_GT(see.size(), 3u);
  see.resize(1);
  EXPECT_FALSE(rcss::localise(see, noise, nullptr).ok);  // one flag: position or heading unknown
  const rcss::Prior prior{{-9.5, 5.3, 21}, 1.0, 3.0};
  const rcss::Fix f = rcss::localise(see, noise, &prior);
  ASSERT_TRUE(f.ok);
  EXPECT_TRUE(f.used_prior);
  EXPECT_LT(std::hypot(f.pose.x + 10, f.pose.y - 5), 1.0);
  EXPECT_FALSE(rcss::localise({}, noise, nullptr).ok);
  // A flag and a line: the line gives the heading.
  rcss::SeenObject line;
  line.type = rcss::SeenObject::Type::Line;
  line.line = rcss::Line::Right;
  line.has_distance = true;
  const double s = 0 - 20;  // normal - head
  line.distance = 62.5 / std::cos(s * kDeg);
  line.direction = s + 90;
  see.push_back(line);
  const rcss::Fix g = rcss::localise(see, noise, nullptr);
  ASSERT_TRUE(g.ok);
  EXPECT_NEAR(g.pose.head, 20, 1.0);
  EXPECT_LT(std::hypot(g.pose.x + 10, g.pose.y - 5), 1.0);
}

// Between sees the pose is predicted from sense_body; the remembered ball stays visible.
TEST(WorldModel, PredictsBetweenSeesAndRemembersTheBall) {
  rcss::Decoder d;
  rcss::WorldModel world;
  const auto lines = rcss_test::read_capture("player_init_v19.txt");
  bool checked = false;
  for (const auto& line : lines) {
    if (!line.from_server) continue;
    const rcss::Message& m = d.decode(line.text);
    world.apply(m);
    if (m.kind == rcss::Message::Kind::See && m.time == 0) {
      EXPECT_NEAR(world.pose().x, -10, 0.2);
      EXPECT_NEAR(world.pose().y, 0, 0.2);
      EXPECT_NEAR(world.pose().body, 0, 1);
      const skills::Senses s = world.senses();
      EXPECT_TRUE(s.percept.ball_visible);
      EXPECT_NEAR(s.percept.ball_distance, 10, 0.1);
      EXPECT_TRUE(s.percept.goal_visible);
      EXPECT_NEAR(s.percept.goal_distance, 62.5, 0.3);
      EXPECT_NEAR(s.percept.goal_direction, 0, 1);
    }
    if (m.kind == rcss::Message::Kind::SenseBody && m.time == 3) {  // no see at 3: remembered
      const skills::Senses s = world.senses();
      EXPECT_TRUE(s.percept.ball_visible);
      EXPECT_FALSE(s.ball_kickable);
      EXPECT_GT(world.pose().x, -10.0);  // dashing along heading about 31 degrees
      checked = true;
    }
  }
  EXPECT_TRUE(checked);
  EXPECT_EQ(world.side(), rcss::Side::Left);
  EXPECT_EQ(world.play_mode().mode, rcss::PlayMode::KickOff);
}

std::string sense_body(int time, int kicks, int moves) {
  return "(sense_body " + std::to_string(time) +
         " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick " +
         std::to_string(kicks) + ") (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move " +
         std::to_string(moves) + ") (change_view 0))";
}

// A player moved to (-10, 0), facing their goal, that sees the ball as the server words it (`see`).
rcss::WorldModel placed_with_ball(rcss::Decoder& d, const std::string& see, const std::string& team = "") {
  rcss::WorldModel world;
  world.set_team(team);
  world.apply(d.decode("(init l 2 play_on)"));
  world.apply(d.decode(sense_body(0, 0, 0)));
  world.sent_move(-10, 0);
  world.apply(d.decode(sense_body(0, 0, 1)));
  world.apply(d.decode(see));
  return world;
}

void next_step(rcss::Decoder& d, rcss::WorldModel& world, int time) {
  world.apply(d.decode(sense_body(time, 1, 1)));
}

// A player that kicks the ball and loses sight of it believes it rolls the kick's way: 100 of
// power at a ball 0.7 m straight ahead sends it 0.027 * (1 - 0.25 * 0.315 / 0.7) * 100 = 2.4 m
// in the next cycle. A see later in the kick's cycle shows the ball before the kick acts.
TEST(WorldModel, AKickedBallIsBelievedToRollTheKicksWay) {
  rcss::Decoder d;
  rcss::WorldModel world = placed_with_ball(d, "(see 0 ((b) 0.7 0 0 0))");
  ASSERT_TRUE(world.pose().valid);
  EXPECT_NEAR(world.kick_rate(), 0.02396, 1e-4);
  world.sent_kick(100, 0);
  world.apply(d.decode("(see 0 ((b) 0.7 0 0 0))"));
  next_step(d, world, 1);
  ASSERT_TRUE(world.ball_now());
  EXPECT_NEAR(world.ball_now()->x, -9.3 + 2.396, 0.05);
  EXPECT_NEAR(world.ball_now()->y, 0, 0.05);
  // a kick out of reach is ignored by the server, and so here
  rcss::WorldModel far = placed_with_ball(d, "(see 0 ((b) 3 0 0 0))");
  far.sent_kick(100, 0);
  next_step(d, far, 1);
  ASSERT_TRUE(far.ball_now());
  EXPECT_NEAR(far.ball_now()->x, -7, 0.05);
}

// The Opponent premises' object: the nearest opponent seen lately (not a nearer teammate), from
// where the player is; one unseen for longer than opponent_memory is not believed in.
TEST(WorldModel, SensesTheNearestOpponentSeenLately) {
  rcss::Decoder d;
  rcss::WorldModel world;
  world.set_team("Ours");
  world.apply(d.decode("(init l 2 play_on)"));
  world.apply(d.decode(sense_body(0, 0, 0)));
  world.sent_move(-10, 0);
  world.apply(d.decode(sense_body(0, 0, 1)));
  world.apply(d.decode(
      "(see 0 ((b) 5 0 0 0) ((p \"Ours\" 3) 4 0) ((p \"Them\" 2) 6 30) ((p \"Them\" 1 goalie) 40 0))"));
  const brain::Percept p = world.senses().percept;
  ASSERT_TRUE(p.opponent_visible);
  EXPECT_NEAR(p.opponent_distance, 6, 0.01);
  EXPECT_NEAR(p.opponent_direction, 30, 0.1);
  for (int t = 1; t <= rcss::WorldConfig{}.opponent_memory + 1; ++t) next_step(d, world, t);
  EXPECT_FALSE(world.senses().percept.opponent_visible);
}

// How an opponent seen near faces (the see's body direction, relative to this player's head) is
// kept with where it was seen; a later see too far to tell leaves it to that older sighting. An
// opponent of unknown type may reach as far as the widest-reaching type the server sent.
TEST(WorldModel, AnOpponentSeenNearIsKnownByHowItFaces) {
  rcss::Decoder d;
  rcss::WorldModel world =
      placed_with_ball(d, "(see 0 ((b) 5 0 0 0) ((p \"Them\" 2) 6 30 0 0 -150 -150))", "Ours");
  const rcss::Mate& seen = world.opponent(2);
  EXPECT_EQ(seen.body_step, seen.seen_step);
  EXPECT_NEAR(world.pose().head() - 150, seen.body, 1e-6);  // facing back toward this player
  next_step(d, world, 1);
  world.apply(d.decode("(see 1 ((b) 5 0 0 0) ((p \"Them\" 2) 25 30))"));
  EXPECT_NE(world.opponent(2).body_step, world.opponent(2).seen_step);
  EXPECT_NEAR(world.widest_kick_reach(), 0.3 + 0.7 + 0.085, 1e-9);  // the default type alone
  world.apply(d.decode("(player_type (id 1)(kickable_margin 0.9))"));
  EXPECT_NEAR(world.widest_kick_reach(), 0.3 + 0.9 + 0.085, 1e-9);
}

// The tackle's reach and odds are the server's as it sent them, not rcssserver 19's defaults.
TEST(WorldModel, TheTacklesOddsAreTheServers) {
  rcss::Decoder d;
  rcss::WorldModel world;
  EXPECT_NEAR(world.tackle().chance(1, 0), 1 - std::pow(0.5, 6), 1e-9);  // before any server_param
  world.apply(d.decode("(server_param (tackle_dist 2.5)(tackle_width 1)(tackle_back_dist 0.5))"));
  EXPECT_EQ(world.tackle().dist, 2.5);
  EXPECT_NEAR(world.tackle().chance(1.25, 0), 1 - std::pow(0.5, 6), 1e-9);
  EXPECT_NEAR(world.tackle().chance(-0.25, 0.5), 1 - 2 * std::pow(0.5, 6), 1e-9);
  EXPECT_EQ(world.tackle().chance(0, 1.1), 0);   // beyond tackle_width aside
  EXPECT_EQ(world.tackle().chance(-0.6, 0), 0);  // beyond tackle_back_dist behind
  // a foul's odds, at the server's exponent
  world.apply(d.decode("(server_param (foul_exponent 8))"));
  EXPECT_NEAR(world.tackle().chance(1.25, 0, true), 1 - std::pow(0.5, 8), 1e-9);
}

// The referee stops the ball for a set play: a ball seen rolling stays where it was at the call.
TEST(WorldModel, TheBallLiesStillForASetPlay) {
  rcss::Decoder d;
  rcss::WorldModel world = placed_with_ball(d, "(see 0 ((b) 5 0 1 0))");  // rolling away at 1 m a cycle
  next_step(d, world, 1);
  ASSERT_TRUE(world.ball_now());
  EXPECT_NEAR(world.ball_now()->x, -4, 0.05);
  world.apply(d.decode("(hear 1 referee kick_in_r)"));
  next_step(d, world, 2);
  next_step(d, world, 3);
  ASSERT_TRUE(world.ball_now());
  EXPECT_NEAR(world.ball_now()->x, -4, 0.05);
  EXPECT_NEAR(world.ball().vx, 0, 1e-9);
}

// For a goal kick or a corner the referee puts the ball on the side of the goal where it went
// out, where the server always puts it; it is believed there.
TEST(WorldModel, TheBallIsBelievedWhereTheRefereePutsItForAGoalKickOrACorner) {
  rcss::Decoder d;
  rcss::WorldModel world = placed_with_ball(d, "(see 0 ((b) 5 30 0 0))");  // at y = 2.5
  next_step(d, world, 1);
  world.apply(d.decode("(hear 1 referee goal_kick_l)"));  // at our goal area's corner
  ASSERT_TRUE(world.ball_now());
  EXPECT_NEAR(world.ball_now()->x, -47, 1e-9);
  EXPECT_NEAR(world.ball_now()->y, 9.16, 1e-9);
  rcss::WorldModel corner = placed_with_ball(d, "(see 0 ((b) 5 -30 0 0))");  // at y = -2.5
  next_step(d, corner, 1);
  corner.apply(d.decode("(hear 1 referee corner_kick_r)"));  // theirs, at our goal's corner
  ASSERT_TRUE(corner.ball_now());
  EXPECT_NEAR(corner.ball_now()->x, -51.5, 1e-9);
  EXPECT_NEAR(corner.ball_now()->y, -33, 1e-9);
}

}  // namespace
