// The roles of a team player (`agent --players`), kept simple; the README's `agent` section
// describes them for users:
// - every player turns its head to keep the ball in view, and widens its view far from it;
// - the field player that believes it is its team's nearest to the ball (of a loose ball on the
//   move, the one that gets to its way first) plays the evolved rule set; when the rule set
//   sends nothing, it goes to the ball (or kicks it on); a ball at its feet near our goal is
//   cleared, one within shooting range of theirs is shot, and a pressed one passed if it can;
//   a pass in play goes where a teammate meets it before any opponent seen in the last 30
//   cycles could get to it (else to an open teammate, else toward a wing); else a ball in our
//   half, or pressed, is dribbled where this player meets it again before any opponent seen
//   lately could get to it; a ball an opponent dribbles in our half is met goal side;
// - in our half the nearest of those between the ball and our goal closes the ball down and
//   clears it, the next blocks its way to the nearer post; a ball at an opponent's feet, out of
//   kicking reach but well within a tackle's, is tackled upfield when the push is worth it;
// - field players (forwards while the ball is in our half) mark opponents in our half, goal
//   side, by a matching of spots and opponents that every player computes alike;
// - the other field players hold their formation spots, shifted toward the ball, facing it;
//   with the ball in their half the forwards go ahead of it, where a pass can find them;
// - the goalkeeper stands on the line halving the goal's angle at the ball, goes for a loose
//   ball in its penalty area or one rolling into it when it gets there first, catches it
//   (never a teammate's pass) and clears it by the free kick that follows, and tackles away a
//   shot about to pass it;
// - set plays: ours are taken by the nearest player (kick-offs by the formation's kick-off
//   taker, goal kicks by the goalkeeper; anyone near, or one that has seen no teammate nearer,
//   when nobody has come; of two at the ball, the lower number, or the one a player seen without
//   number finds nearer), after 80 of the referee's 100 cycles, for the team to reach its spots,
//   who shoots where their keeper cannot reach or passes to an open teammate (a field player's
//   free kick or kick-in in our half to the nearest within 20 m); on theirs every player keeps
//   10 m from the ball.
// The belief "nearest" comes from the player's own world model: teammates it saw in the last
// 20 cycles where it saw them, the others at their formation spots. The player nearest the
// ball says where it is (librcsc's ball part, rcss/say.hpp) when it sees it and does not kick
// it; a player that has not seen the ball since believes what it hears.
#pragma once

#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "rcss/session.hpp"
#include "team/formation.hpp"

namespace team {

enum class Role : std::uint8_t { Setup, Search, Chaser, Cover, Mark, Support, Keeper, Taker, KeepAway };

struct TacticsStats {
  int chaser = 0, cover = 0, mark = 0, support = 0, keeper = 0, taker = 0, keep_away = 0, search = 0,
      catch_tries = 0, tackles = 0, kicks = 0, kicks_in_two = 0, dribbles = 0,
      passes = 0;  // kicks: the tactics' own
};

class Tactics : public rcss::Tactics {
 public:
  // `formation` must outlive the tactics.
  // `keeper_plays_rules`: the goalkeeper plays its rule set for a ball in its penalty area that
  // it cannot catch (else it goes to the ball and clears it).
  Tactics(const Formation& formation, bool keeper_plays_rules)
      : f_(&formation), keeper_rules_(keeper_plays_rules) {}

  rcss::Spot kick_off_spot(const rcss::WorldModel& w) override;
  bool take(const rcss::WorldModel& w, rcss::Commands& out) override;
  void idle(const rcss::WorldModel& w, rcss::Commands& out) override;
  void look(const rcss::WorldModel& w, rcss::Commands& out) override;

  Role role() const { return role_; }
  const TacticsStats& stats() const { return stats_; }

 private:
  struct View;  // this cycle's facts in our coordinates
  bool set_play(const View& v, rcss::Commands& out);
  bool keeper(const View& v, rcss::Commands& out);
  bool cover(const View& v, rcss::Commands& out, int lane);
  bool mark(const View& v, rcss::Commands& out);
  void take_kick(const View& v, rcss::Commands& out);
  std::optional<rcss::Spot> pass_target(const View& v) const;
  std::optional<rcss::Spot> short_pass_target(const View& v) const;
  struct Roll {               // a kick for a player to meet the ball further on: a dribble or a pass
    double direction, speed;  // the kick's way (degrees off the body) and the ball's speed
    int cycles;               // until the ball is met
    rcss::Spot at;            // where (ours)
  };
  std::optional<Roll> dribble_way(const View& v) const;
  std::optional<Roll> pass_way(const View& v) const;
  void play_pass(const Roll& pass, const View& v, rcss::Commands& out);
  struct Threat {
    rcss::Spot at;  // where it was seen (ours)
    double slack;   // metres it may have gone since
  };
  std::optional<Roll> best_roll(const View& v, const std::vector<Threat>& them,
                                const std::vector<double>& ways, std::initializer_list<double> speeds,
                                int cycles, double least, bool pass,
                                const std::function<bool(rcss::Spot, int)>& meets) const;
  std::vector<Threat> threats(const View& v, bool pass) const;
  static bool beaten_to(const std::vector<Threat>& threats, rcss::Spot at, int cycles, bool pass);
  struct Kick {
    double speed, power, direction;  // the ball's departure speed, and the command
    bool exact;                      // false: the ball cannot be sent that way at that speed
  };
  Kick plan_kick(const View& v, double dir, double speed) const;
  void kick_to(const View& v, double dir, double speed, rcss::Commands& out) const;
  void kick_well(const View& v, rcss::Spot to, double speed, rcss::Commands& out);
  static rcss::Spot next_place(const View& v);
  struct Lay {
    rcss::Spot at;  // where the first kick lays the ball
    double speed;   // the speed the second sends it off at
  };
  std::optional<Lay> lay_spot(const View& v, rcss::Spot to, double speed) const;
  double lay_speed(const View& v, rcss::Spot next, rcss::Spot spot, rcss::Spot to, double speed) const;
  bool open(const View& v, rcss::Spot to) const;
  struct Shot {
    rcss::Spot at;
    double margin;  // metres the keeper would be short of reaching it
  };
  Shot shot_target(const View& v) const;
  bool shot(const View& v) const;
  bool opponent_near(const View& v, rcss::Spot p, double radius) const;
  bool mate_at_ball(const View& v) const;
  bool other_taker_at_ball(const View& v) const;
  bool first_there(const View& v, rcss::Spot at, int cycles) const;
  static bool heading_in(const View& v);
  void go_to_ball(const View& v, rcss::Commands& out, double power) const;
  static void run(double dir, double power, rcss::Commands& out);
  static void face_centre(const View& v, rcss::Commands& out);
  bool tackle(const View& v, rcss::Commands& out, double fails, bool contested = true);
  double dash_limit(const View& v) const;
  int rank(const View& v, bool goal_side) const;
  static int reach_cycles(const View& v, rcss::Spot from);
  bool mate_seen_nearer(const View& v) const;
  rcss::Spot believed(const View& v, int unum) const;
  void hold(const View& v, rcss::Spot spot, rcss::Commands& out, double close) const;
  Role count(Role r);

  const Formation* f_;
  bool keeper_rules_;
  Role role_ = Role::Setup;
  int catch_ban_ = 0;          // cycles until the goalkeeper may try to catch again
  int laid_step_ = -2;         // the step of the last kick that laid the ball for a second
  int set_kick_step_ = -1000;  // the step of this player's last set-play kick
  int dribble_until_ = -1;     // the step by which this player meets its dribbled ball
  std::string mode_;           // the referee's last call, and the cycle it came
  int mode_start_ = 0;
  TacticsStats stats_;
};

}  // namespace team
