// A team's formation (server-configs/formation-442.yaml): each uniform number's home spot and
// role, which number is the goalkeeper, and how far players follow the ball while it is in play.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rcss/world.hpp"

namespace team {

inline constexpr int kTeamSize = 11;

// What the formation file names each uniform number: the role it plays (agent/team/roles).
enum class Role : std::uint8_t { Goalkeeper, Defender, Midfielder, Forward };
const char* role_name(Role r);

// Play-on spots given at sample ball positions on a grid (every x with every y), interpolated
// bilinearly between them, as base teams give theirs; a ball beyond the grid counts as on its
// edge.
struct Shape {
  std::vector<double> xs, ys;                             // the grid's ball positions, ascending
  std::vector<std::array<rcss::Spot, kTeamSize + 1>> at;  // by sample: ys.size() * ix + iy
  rcss::Spot spot(int unum, rcss::Spot ball) const;
};

struct Formation {
  std::string name;
  int goalkeeper = 1;                            // uniform number, 0 for none
  std::array<rcss::Spot, kTeamSize + 1> home{};  // by uniform number; our goal at x = -52.5
  std::array<Role, kTeamSize + 1> roles{};       // by uniform number
  double follow_x = 0.6, follow_y = 0.4;
  double back_line = -47;  // spots hold this x or upfield; the back four drop past it, goal side of the ball

  // The offence shape (we have the ball) and the defence shape (they have it), when given.
  std::optional<Shape> offence, defence;

  // Where `unum` holds its place with the ball at `ball` (both in our coordinates), by the
  // follow rule.
  rcss::Spot spot(int unum, rcss::Spot ball) const;
  // The same in the shape for who has the ball (`ours`), where the formation gives shapes.
  rcss::Spot place(int unum, rcss::Spot ball, bool ours) const;
  Role role(int unum) const { return roles[static_cast<std::size_t>(std::clamp(unum, 0, kTeamSize))]; }
  // The field player whose home is nearest the centre spot (the lowest number on a tie).
  int kick_off_taker() const;
};

// The player types a coach asks for (uniform number, type id): of the `types` on offer (each
// may be used once, rcssserver's pt_max), the fastest go to the field players among `unums`
// whose home spots are nearest our goal, since they chase the other team's forwards; the
// goalkeeper, which runs least, takes the slowest of those picked.
std::vector<std::pair<int, int>> choose_types(const Formation& f, const std::vector<int>& unums,
                                              const std::vector<rcss::PlayerPhysics>& types);

// Reads a formation; errors name `source`, the key, its line and column.
Formation parse_formation(std::string_view text, const std::string& source);
Formation load_formation(const std::string& path);
// server-configs/formation-442.yaml, built in.
const Formation& default_formation();

}  // namespace team
