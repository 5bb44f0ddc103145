// The player a rule set is evaluated as, in SimpleSoccer and on rcssserver alike: everything
// besides the rules that changes how a rule set plays.
#pragma once

#include "brain/engine.hpp"
#include "brain/membership.hpp"
#include "skills/player.hpp"

namespace evaluation {

struct PlayerSetup {
  brain::Membership membership;
  brain::EngineOptions engine;
  skills::DefaultAction default_action = skills::DefaultAction::Hunt1;
  bool directional = false;  // on rcssserver: dash and kick in the skill's direction (not thesis)
};

}  // namespace evaluation
