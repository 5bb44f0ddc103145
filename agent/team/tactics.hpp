// What a team player (`agent --players`) does besides its rule set, for the session
// (rcss/session.hpp): each cycle it builds the situation (team/situation.hpp), then plays the
// set play (team/set_plays.hpp) or, in play on, its role (team/roles/roles.hpp: the goalkeeper,
// the player at the ball, the backs, the forwards), whose ball moves come from the planner
// (team/planner.hpp). The roles a formation gives (team/formation.hpp) and what each does are
// described for users in docs/team.md.
#pragma once

#include <optional>

#include "rcss/session.hpp"
#include "team/actions.hpp"
#include "team/formation.hpp"
#include "team/situation.hpp"

namespace team {

class Tactics : public rcss::Tactics {
 public:
  // `formation` must outlive the tactics.
  // `keeper_plays_rules`: the goalkeeper plays its rule set for a ball in its penalty area that
  // it cannot catch (else it goes to the ball and clears it). `rules_shoot`: the field players'
  // rule set has Shoot rules (see on_ball).
  Tactics(const Formation& formation, bool keeper_plays_rules, bool rules_shoot = false)
      : f_(&formation), keeper_rules_(keeper_plays_rules), rules_shoot_(rules_shoot) {}

  rcss::Spot kick_off_spot(const rcss::WorldModel& w) override;
  bool take(const rcss::WorldModel& w, rcss::Commands& out) override;
  void idle(const rcss::WorldModel& w, rcss::Commands& out) override;
  void look(const rcss::WorldModel& w, rcss::Commands& out) override;

  Duty duty() const { return m_.duty; }
  const TacticsStats& stats() const { return m_.stats; }

 private:
  // This cycle's situation, built once and shared by take, idle and look.
  const Situation& now(const rcss::WorldModel& w);
  bool play_on(const Situation& s, rcss::Commands& out);

  const Formation* f_;
  bool keeper_rules_;
  bool rules_shoot_;
  Memory m_;
  std::optional<Situation> now_;
  int now_step_ = -1;
  const rcss::WorldModel* now_world_ = nullptr;
};

}  // namespace team
