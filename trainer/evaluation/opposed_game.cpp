#include "evaluation/opposed_game.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "evaluation/simplesoccer_body.hpp"
#include "ga/random.hpp"

namespace evaluation {
namespace {

namespace ss = simplesoccer;

bool occupied(const ss::Game& game, ss::Cell c, int placed) {
  for (int p = 0; p < placed; ++p)
    if (game.player_cell(p) == c) return true;
  return false;
}

// Players `0 .. placed - 1` stand already: the nearest free cell of the same column.
ss::Cell free_cell(const ss::Game& game, ss::Cell c, int placed) {
  const int width = game.config().width;
  for (int k = 0; k < 2 * width; ++k) {
    const ss::Cell t{c.x, c.y + (k % 2 ? 1 : -1) * ((k + 1) / 2)};
    if (t.y >= 0 && t.y < width && !occupied(game, t, placed)) return t;
  }
  return c;
}

}  // namespace

void start_opposed(ss::Game& game, std::uint64_t seed, const Opposition& task) {
  game.reset(seed);
  const Placement at = start_placement(seed, task.start, game.player_count() - 1);
  const StartRegion& start = task.start;
  const ss::Config& c = game.config();
  const ss::Cell self = grid_cell(c, at.x, at.y);
  game.place_player(0, self, 0);
  for (int k = 0; k < static_cast<int>(at.opponents.size()) && k + 1 < game.player_count(); ++k) {
    const auto [x, y] = at.opponents[static_cast<std::size_t>(k)];
    game.place_player(k + 1, free_cell(game, grid_cell(c, x, y), k + 1), 180);
  }
  // At the feet is the next cell ahead: 0.6 m rounds into the player's own cell as often as not.
  game.play_on();  // an attack under way, not a kick-off
  game.place_ball(start.ball == StartRegion::Ball::AtFeet
                      ? ss::Cell{std::min(self.x + 1, c.length - 1), self.y}
                      : grid_cell(c, at.ball_x, at.ball_y));
}

namespace {

// Whether the ball, left to roll with nobody touching it, goes into the East goal; `path` gets
// the cells it rolls through, a tick each.
bool on_target(const ss::Game& game, std::vector<ss::Cell>& path) {
  ss::Game rest = game;  // a few kilobytes, copied only after our kicks
  const int goals = rest.stats().goals[0];
  path.clear();
  ss::Cell last = rest.ball();
  // A slow ball stays in its cell for ticks while it rolls: at rest only after 10 ticks in one.
  for (int t = 0, still = 0; t < 200 && !rest.over() && still < 10; ++t) {
    rest.tick();
    path.push_back(rest.ball());
    if (rest.stats().goals[0] > goals) return true;
    still = rest.ball() == last ? still + 1 : 0;
    last = rest.ball();
  }
  return rest.stats().goals[0] > goals;
}

EpisodeEnd end_of(ss::EndReason r) {
  switch (r) {
    case ss::EndReason::GoalTarget: return EpisodeEnd::TargetGoals;
    case ss::EndReason::BallOut: return EpisodeEnd::BallOut;
    case ss::EndReason::Inactivity: return EpisodeEnd::Idle;
    default: return EpisodeEnd::TimeUp;
  }
}

}  // namespace

ss::Cell grid_cell(const ss::Config& c, double x, double y) {
  return {std::clamp(ss::round_to_int(c.centre_x() + x * c.length / 105.0), 0, c.length - 1),
          std::clamp(ss::round_to_int(c.centre_y() + y * c.width / 68.0), 0, c.width - 1)};
}

simplesoccer::OpponentParams episode_controllers(const simplesoccer::OpponentParams& params,
                                                 std::span<const ControllerRange> ranges,
                                                 std::uint64_t seed) {
  ss::OpponentParams p = params;
  if (ranges.empty()) return p;
  ga::Rng rng(ga::mix_seed(seed, 0x76617279));  // "vary"
  for (const ControllerRange& r : ranges) {
    const double v = r.whole ? ga::uniform_int(rng, static_cast<int>(r.low), static_cast<int>(r.high))
                             : r.low + (r.high - r.low) * ga::uniform01(rng);
    ss::set_controller(p, r.key, v);
  }
  return p;
}

OpposedOutcome play_opposed(ss::Game& game, skills::Player& player, std::uint64_t seed,
                            const Opposition& task, const ss::OpponentParams& params, ss::Replay* replay) {
  start_opposed(game, seed, task);
  player.reset(ga::mix_seed(seed, 0x706c6179));  // "play", as play_game
  const int opponents = game.player_count() - 1;
  ga::Rng rng(ga::mix_seed(seed, 0x6f7070));                  // "opp": catches and clearances
  std::array<std::optional<bool>, ss::kMaxPlayers> clears{};  // drawn at a defender's first touch
  SimpleSoccerBody body(game, 0);
  std::optional<ss::Recorder> recorder;
  if (replay) recorder.emplace(game);
  const ss::Cell goal = game.config().goal_cell(ss::Side::East);
  OpposedOutcome out;
  GameOutcome& g = out.game;
  g.start_ball_goal_distance = g.min_ball_goal_distance = ss::distance(game.ball(), goal);
  int held = 0;
  bool shot_under_way = false;
  std::vector<ss::Cell> path;  // of the ball on target, from the tick after the kick
  std::size_t rolled = 0;      // ticks of it gone by
  const auto finish = [&](EpisodeEnd end) {
    out.end = end;
    g.goals = game.stats().goals[0];
    g.kicks = game.stats().players[0].kicks;
    g.ticks = game.tick_count();
    g.lost = end == EpisodeEnd::Caught || end == EpisodeEnd::Lost;
    if (recorder) *replay = recorder->finish();
    return out;
  };
  while (!game.over()) {
    player.act(senses(game, 0, params.catch_reach), body);
    const std::span<const ss::Cell> ahead = shot_under_way && rolled < path.size()
                                                ? std::span<const ss::Cell>(path).subspan(rolled)
                                                : std::span<const ss::Cell>();
    if (opponents > 0) game.command(1, ss::keeper_command(game, 1, params, ahead));
    for (int d = 2; d <= opponents; ++d) {
      auto& c = clears[static_cast<std::size_t>(d)];
      if (!c && game.kickable(d)) c = ga::uniform01(rng) < params.clear_probability;
      game.command(d, ss::defender_command(game, d, c.value_or(false), params));
    }
    const ss::Cell before = game.ball();
    game.tick();
    if (!game.last_events().goal)  // (after a goal the ball is back on the centre spot)
      for (int d = 2; d <= opponents; ++d)
        if (const auto at = ss::defender_stops(game, d, before)) {
          game.place_ball(*at);
          shot_under_way = false;  // the keeper has no shot to go for now
          break;
        }
    if (recorder) recorder->capture();
    ++rolled;
    if (game.last_events().kicker >= 0) {  // a kick that scores at once was a shot too
      const bool on = game.last_events().kicker == 0 && (game.last_events().goal || on_target(game, path));
      if (on && !shot_under_way) ++g.shots;
      shot_under_way = on;
      rolled = 0;
    }
    if (game.over()) break;
    g.min_ball_goal_distance = std::min(g.min_ball_goal_distance, ss::distance(game.ball(), goal));
    if (opponents > 0 && ss::keeper_can_catch(game, 1, params, before) &&
        ga::uniform01(rng) < params.catch_probability)
      return finish(EpisodeEnd::Caught);
    bool theirs = false;
    for (int p = 1; p <= opponents; ++p) theirs = theirs || game.kickable(p);
    held = theirs ? held + 1 : 0;
    if (opponents > 0 && held >= task.hold_cycles) return finish(EpisodeEnd::Lost);
    if (task.half_field && game.ball().x < game.config().centre_x()) return finish(EpisodeEnd::OutOfHalf);
  }
  return finish(end_of(game.end_reason()));
}

}  // namespace evaluation
