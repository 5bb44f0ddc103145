#include "team/formation.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "brain/config_reader.hpp"
#include "rcss/landmarks.hpp"

namespace embedded {
extern const std::string_view formation_442;
}

namespace team {

namespace {
constexpr double kGoalSide = 4;   // metres: a line the ball has passed drops this far goal side of it
constexpr double kDeepest = -47;  // the line never drops behind the goal area's edge
constexpr double kOnLine = 2;     // metres: a home this near the back line is on it
}  // namespace

const char* role_name(Role r) {
  switch (r) {
    case Role::Goalkeeper: return "goalkeeper";
    case Role::Defender: return "defender";
    case Role::Midfielder: return "midfielder";
    case Role::Forward: return "forward";
  }
  return "?";
}

rcss::Spot Formation::spot(int unum, rcss::Spot ball) const {
  const rcss::Spot& h = home[static_cast<std::size_t>(std::clamp(unum, 0, kTeamSize))];
  // A ball past the back line would leave the line standing upfield of the attack: the line
  // drops goal side of it, and narrows toward the goal by up to a half as it does.
  // Only the back four drop (those at home on the line): the others hold the line and meet
  // the ball played back out of the penalty area.
  const bool drops = h.x <= back_line + kOnLine;
  const double line =
      drops ? std::clamp(ball.x - kGoalSide, std::min(kDeepest, back_line), back_line) : back_line;
  const double narrow = back_line > kDeepest ? 1 - 0.5 * (back_line - line) / (back_line - kDeepest) : 1;
  const double x = h.x + follow_x * ball.x, y = h.y * narrow + follow_y * ball.y;
  return {std::clamp(x, line, rcss::kPitchHalfLength - 5),
          std::clamp(y, -rcss::kPitchHalfWidth + 2, rcss::kPitchHalfWidth - 2)};
}

rcss::Spot Formation::place(int unum, rcss::Spot ball, bool ours) const {
  const std::optional<Shape>& shape = ours ? offence : defence;
  return shape ? shape->spot(unum, ball) : spot(unum, ball);
}

namespace {
// The cell of `v` in the ascending `grid` (its lower index) and where in it, 0 to 1.
std::pair<std::size_t, double> cell(const std::vector<double>& grid, double v) {
  if (grid.size() == 1 || v <= grid.front()) return {0, 0};
  if (v >= grid.back()) return {grid.size() - 2, 1};
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(grid.begin(), grid.end(), v) - grid.begin()) - 1;
  return {i, (v - grid[i]) / (grid[i + 1] - grid[i])};
}
}  // namespace

rcss::Spot Shape::spot(int unum, rcss::Spot ball) const {
  const std::size_t u = static_cast<std::size_t>(std::clamp(unum, 0, kTeamSize));
  const auto [ix, fx] = cell(xs, ball.x);
  const auto [iy, fy] = cell(ys, ball.y);
  const std::size_t nx = xs.size() > 1 ? 1 : 0, ny = ys.size() > 1 ? 1 : 0;
  const auto corner = [&](std::size_t dx, std::size_t dy) { return at[ys.size() * (ix + dx) + iy + dy][u]; };
  const rcss::Spot a = corner(0, 0), b = corner(nx, 0), c = corner(0, ny), d = corner(nx, ny);
  return {(1 - fx) * ((1 - fy) * a.x + fy * c.x) + fx * ((1 - fy) * b.x + fy * d.x),
          (1 - fx) * ((1 - fy) * a.y + fy * c.y) + fx * ((1 - fy) * b.y + fy * d.y)};
}

int Formation::kick_off_taker() const {
  int best = 0;
  double nearest = 1e9;
  for (int u = 1; u <= kTeamSize; ++u) {
    const double d = std::hypot(home[static_cast<std::size_t>(u)].x, home[static_cast<std::size_t>(u)].y);
    if (u != goalkeeper && d < nearest) {
      nearest = d;
      best = u;
    }
  }
  return best;
}

std::vector<std::pair<int, int>> choose_types(const Formation& f, const std::vector<int>& unums,
                                              const std::vector<rcss::PlayerPhysics>& types) {
  std::vector<int> fastest(types.size());
  for (std::size_t t = 0; t < types.size(); ++t) fastest[t] = static_cast<int>(t);
  std::stable_sort(fastest.begin(), fastest.end(), [&](int a, int b) {
    return types[static_cast<std::size_t>(a)].top_speed() > types[static_cast<std::size_t>(b)].top_speed();
  });
  std::vector<int> field;
  bool keeper = false;
  for (int u : unums) {
    if (u == f.goalkeeper)
      keeper = true;
    else
      field.push_back(u);
  }
  std::stable_sort(field.begin(), field.end(), [&](int a, int b) {
    const rcss::Spot& ha = f.home[static_cast<std::size_t>(a)];
    const rcss::Spot& hb = f.home[static_cast<std::size_t>(b)];
    return ha.x != hb.x ? ha.x < hb.x : std::abs(ha.y) < std::abs(hb.y);
  });
  std::vector<std::pair<int, int>> choice;
  const std::size_t n = std::min(field.size(), fastest.size());
  for (std::size_t i = 0; i < n; ++i) choice.emplace_back(field[i], fastest[i]);
  if (keeper && n < fastest.size()) choice.emplace_back(f.goalkeeper, fastest[n]);
  return choice;
}

namespace {
// The keys 1 to 11, less `skip` (0: none).
std::vector<std::string> uniform_numbers(int skip = 0) {
  std::vector<std::string> numbers;
  for (int u = 1; u <= kTeamSize; ++u)
    if (u != skip) numbers.push_back(std::to_string(u));
  return numbers;
}

rcss::Spot read_spot(const brain::ConfigNode& at, double x_max) {
  if (!at.is_sequence() || at.size() != 2) at.fail("expected [x, y] in metres");
  return {at.at(0).number_in(-rcss::kPitchHalfLength, x_max),
          at.at(1).number_in(-rcss::kPitchHalfWidth, rcss::kPitchHalfWidth)};
}

// Every field number's role; the goalkeeper's number is the goalkeeper, named or not.
void read_roles(const brain::ConfigNode& root, Formation& f) {
  if (!root.has("roles"))
    root.fail("no roles: name each uniform number's role (defender, midfielder or forward)");
  const brain::ConfigNode roles = root["roles"];
  roles.only_keys(uniform_numbers());
  for (int u = 1; u <= kTeamSize; ++u) {
    const std::string key = std::to_string(u);
    auto& role = f.roles[static_cast<std::size_t>(u)];
    if (u == f.goalkeeper) {
      role = Role::Goalkeeper;
      if (roles.has(key) && roles[key].text() != "goalkeeper")
        roles[key].fail("uniform number " + key + " is the goalkeeper: its role is goalkeeper");
      continue;
    }
    if (!roles.has(key)) roles.fail("uniform number " + key + " has no role (a formation names all 11)");
    const std::string name = roles[key].text();
    if (name == "defender")
      role = Role::Defender;
    else if (name == "midfielder")
      role = Role::Midfielder;
    else if (name == "forward")
      role = Role::Forward;
    else
      roles[key].fail("expected defender, midfielder or forward, got '" + name + "'");
  }
}
}  // namespace

namespace {
// A shape: samples `- ball: [x, y]` with the `spots` of the field players, whose ball
// positions make a full grid. The goalkeeper keeps its own place (roles/keeper.cpp).
Shape read_shape(const brain::ConfigNode& samples, const Formation& f) {
  if (!samples.is_sequence() || samples.size() == 0)
    samples.fail("expected a list of samples (- ball: [x, y], spots: ...)");
  std::vector<std::pair<rcss::Spot, std::array<rcss::Spot, kTeamSize + 1>>> read;
  Shape shape;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const brain::ConfigNode sample = samples.at(i);
    sample.only_keys({"ball", "spots"});
    const rcss::Spot ball = read_spot(sample["ball"], rcss::kPitchHalfLength);
    const brain::ConfigNode spots = sample["spots"];
    std::array<rcss::Spot, kTeamSize + 1> at = f.home;
    const std::vector<std::string> numbers = uniform_numbers(f.goalkeeper);
    spots.only_keys(numbers);
    for (const std::string& key : numbers) {
      if (!spots.has(key))
        spots.fail("uniform number " + key + " has no spot (a sample places every field player)");
      at[static_cast<std::size_t>(std::stoi(key))] = read_spot(spots[key], rcss::kPitchHalfLength);
    }
    for (const auto& [b, _] : read)
      if (b.x == ball.x && b.y == ball.y) sample["ball"].fail("a second sample at this ball position");
    read.emplace_back(ball, at);
    shape.xs.push_back(ball.x);
    shape.ys.push_back(ball.y);
  }
  for (auto* v : {&shape.xs, &shape.ys}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  if (shape.xs.size() * shape.ys.size() != read.size())
    samples.fail("the samples' ball positions must make a grid, every x with every y: " +
                 std::to_string(shape.xs.size()) + " x and " + std::to_string(shape.ys.size()) + " y need " +
                 std::to_string(shape.xs.size() * shape.ys.size()) + " samples, not " +
                 std::to_string(read.size()));
  shape.at.resize(read.size());
  for (const auto& [ball, at] : read) {
    const auto ix = static_cast<std::size_t>(std::lower_bound(shape.xs.begin(), shape.xs.end(), ball.x) -
                                             shape.xs.begin());
    const auto iy = static_cast<std::size_t>(std::lower_bound(shape.ys.begin(), shape.ys.end(), ball.y) -
                                             shape.ys.begin());
    shape.at[shape.ys.size() * ix + iy] = at;
  }
  return shape;
}
}  // namespace

Formation parse_formation(std::string_view text, const std::string& source) {
  const brain::ConfigNode root = brain::ConfigNode::parse(text, source);
  root.only_keys({"name", "goalkeeper", "follow", "back_line", "spots", "roles", "shapes"});
  Formation f;
  f.name = root.has("name") ? root["name"].text() : "unnamed";
  if (root.has("goalkeeper")) f.goalkeeper = static_cast<int>(root["goalkeeper"].integer_in(0, kTeamSize));
  if (root.has("follow")) {
    const brain::ConfigNode follow = root["follow"];
    follow.only_keys({"x", "y"});
    if (follow.has("x")) f.follow_x = follow["x"].number_in(0, 1);
    if (follow.has("y")) f.follow_y = follow["y"].number_in(0, 1);
  }
  if (root.has("back_line")) f.back_line = root["back_line"].number_in(-rcss::kPitchHalfLength, 0);
  const brain::ConfigNode spots = root["spots"];
  spots.only_keys(uniform_numbers());
  for (int u = 1; u <= kTeamSize; ++u) {
    const std::string key = std::to_string(u);
    if (!spots.has(key)) spots.fail("uniform number " + key + " has no spot (a formation places all 11)");
    // the referee wants every player inside its own half before kick-off
    f.home[static_cast<std::size_t>(u)] = read_spot(spots[key], -0.5);
  }
  read_roles(root, f);
  if (root.has("shapes")) {
    const brain::ConfigNode shapes = root["shapes"];
    shapes.only_keys({"offence", "defence"});
    if (!shapes.has("offence") || !shapes.has("defence"))
      shapes.fail("give both shapes: offence and defence");
    f.offence = read_shape(shapes["offence"], f);
    f.defence = read_shape(shapes["defence"], f);
  }
  return f;
}

Formation load_formation(const std::string& path) {
  return parse_formation(brain::read_config_text(path, "formation"), path);
}

const Formation& default_formation() {
  static const Formation f = parse_formation(embedded::formation_442, "server-configs/formation-442.yaml");
  return f;
}

}  // namespace team
