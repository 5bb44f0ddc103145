#include "rcss/messages.hpp"

#include <array>
#include <charconv>
#include <optional>

namespace rcss {
namespace {

// Positional (v7) parameter names, in the order the server sends them (ServerParam,
// PlayerParam and PlayerType registration order in rcssserver); later values stay unnamed.
constexpr std::array<std::string_view, 36> kServerParamV7{
    "goal_width",         "inertia_moment",      "player_size",      "player_decay",    "player_rand",
    "player_weight",      "player_speed_max",    "player_accel_max", "stamina_max",     "stamina_inc_max",
    "recover_init",       "recover_dec_thr",     "recover_min",      "recover_dec",     "effort_init",
    "effort_dec_thr",     "effort_min",          "effort_dec",       "effort_inc_thr",  "effort_inc",
    "kick_rand",          "team_actuator_noise", "prand_factor_l",   "prand_factor_r",  "kick_rand_factor_l",
    "kick_rand_factor_r", "ball_size",           "ball_decay",       "ball_rand",       "ball_weight",
    "ball_speed_max",     "ball_accel_max",      "dash_power_rate",  "kick_power_rate", "kickable_margin",
    "control_radius"};
constexpr std::array<std::string_view, 19> kPlayerParamV7{"player_types",
                                                          "subs_max",
                                                          "pt_max",
                                                          "player_speed_max_delta_min",
                                                          "player_speed_max_delta_max",
                                                          "stamina_inc_max_delta_factor",
                                                          "player_decay_delta_min",
                                                          "player_decay_delta_max",
                                                          "inertia_moment_delta_factor",
                                                          "dash_power_rate_delta_min",
                                                          "dash_power_rate_delta_max",
                                                          "player_size_delta_factor",
                                                          "kickable_margin_delta_min",
                                                          "kickable_margin_delta_max",
                                                          "kick_rand_delta_factor",
                                                          "extra_stamina_delta_min",
                                                          "extra_stamina_delta_max",
                                                          "effort_max_delta_factor",
                                                          "effort_min_delta_factor"};
constexpr std::array<std::string_view, 11> kPlayerTypeV7{
    "player_speed_max", "stamina_inc_max", "player_decay",    "inertia_moment",
    "dash_power_rate",  "player_size",     "kickable_margin", "kick_rand",
    "extra_stamina",    "effort_max",      "effort_min"};

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

Side side_word(std::string_view w) {
  if (w == "l") return Side::Left;
  if (w == "r") return Side::Right;
  return Side::None;
}

struct ModeWord {
  std::string_view word;
  PlayMode mode;
};
constexpr std::array<ModeWord, 24> kModes{{
    {"before_kick_off", PlayMode::BeforeKickOff},
    {"play_on", PlayMode::PlayOn},
    {"time_over", PlayMode::TimeOver},
    {"kick_off", PlayMode::KickOff},
    {"kick_in", PlayMode::KickIn},
    {"free_kick", PlayMode::FreeKick},
    {"indirect_free_kick", PlayMode::FreeKick},
    {"corner_kick", PlayMode::CornerKick},
    {"goal_kick", PlayMode::GoalKick},
    {"goal", PlayMode::Goal},
    {"drop_ball", PlayMode::DropBall},
    {"offside", PlayMode::Offside},
    {"half_time", PlayMode::HalfTime},
    {"time_up", PlayMode::TimeUp},
    {"time_up_without_a_team", PlayMode::TimeUp},
    {"time_extended", PlayMode::TimeExtended},
    {"foul_charge", PlayMode::Foul},
    {"foul_push", PlayMode::Foul},
    {"back_pass", PlayMode::Foul},
    {"free_kick_fault", PlayMode::Foul},
    {"catch_fault", PlayMode::Foul},
    {"illegal_defense", PlayMode::Foul},
    {"goalie_catch_ball", PlayMode::GoalieCatch},
    {"penalty", PlayMode::Penalty},
}};

PlayMode mode_word(std::string_view w) {
  for (const ModeWord& m : kModes)
    if (m.word == w) return m.mode;
  if (w.substr(0, 8) == "penalty_") return PlayMode::Penalty;
  return PlayMode::Other;
}

}  // namespace

RefereeCall parse_referee(std::string_view text) {
  RefereeCall c;
  c.text = text;
  std::string_view base = text;
  // A trailing number: goal_l_3, yellow_card_r_7.
  const std::size_t us = base.rfind('_');
  if (us != std::string_view::npos && us + 1 < base.size()) {
    int n = 0;
    const auto [end, ec] = std::from_chars(base.data() + us + 1, base.data() + base.size(), n);
    if (ec == std::errc{} && end == base.data() + base.size()) {
      c.number = n;
      base = base.substr(0, us);
    }
  }
  if (ends_with(base, "_l") || ends_with(base, "_r")) {
    c.side = side_word(base.substr(base.size() - 1));
    base = base.substr(0, base.size() - 2);
  }
  if (base == "yellow_card" || base == "red_card") {
    c.mode = PlayMode::Other;
    c.changes_mode = false;
    return c;
  }
  c.mode = mode_word(base);
  return c;
}

double Message::param(std::string_view name, double fallback) const {
  for (const Param& p : params)
    if (p.name == name && p.numeric) return p.value;
  return fallback;
}

std::string_view kind_name(Message::Kind kind) {
  static constexpr std::array<std::string_view, 17> names{
      "malformed",   "unknown",    "init",    "reconnect",          "server_param", "player_param",
      "player_type", "sense_body", "see",     "see_global",         "hear",         "think",
      "ok",          "error",      "warning", "change_player_type", "score"};
  return names[static_cast<std::size_t>(kind)];
}

void Decoder::clear() {
  msg_.kind = Message::Kind::Unknown;
  msg_.head = msg_.reason = msg_.text = {};
  msg_.side = Side::None;
  msg_.unum = msg_.time = 0;
  msg_.player_type = -1;
  msg_.mode = {};
  msg_.params.clear();
  msg_.body = {};
  msg_.objects.clear();
  msg_.hear = {};
}

const Message& Decoder::decode(std::string_view datagram) {
  clear();
  text_.assign(datagram);
  if (!sexp_.parse(text_)) {
    msg_.kind = Message::Kind::Malformed;
    msg_.reason = sexp_.error();
    return msg_;
  }
  const Node m = sexp_.message();
  if (!m.is_list() || !m.first().is_atom()) {
    msg_.kind = Message::Kind::Malformed;
    msg_.reason = "not a (command ...) list";
    return msg_;
  }
  const std::string_view h = m.first().text();
  msg_.head = h;
  using K = Message::Kind;
  bool ok = true;
  if (h == "init" || h == "reconnect")
    ok = decode_init(m);
  else if (h == "server_param" || h == "player_param" || h == "player_type")
    ok = decode_params(m);
  else if (h == "sense_body")
    ok = decode_sense_body(m);
  else if (h == "see")
    ok = decode_see(m, false);
  else if (h == "see_global")
    ok = decode_see(m, true);
  else if (h == "hear")
    ok = decode_hear(m);
  else if (h == "think")
    msg_.kind = K::Think;
  else if (h == "ok" || h == "error" || h == "warning")
    ok = decode_words(m);
  else if (h == "change_player_type" || h == "score")
    ok = decode_words(m);
  else
    msg_.kind = K::Unknown;
  if (!ok) {
    msg_.kind = K::Malformed;
    if (msg_.reason.empty()) msg_.reason = "unexpected arguments";
  }
  return msg_;
}

namespace {
// rcssserver numbers a team's players 1-11; anything else in a message is a protocol error, not
// an index to trust.
constexpr int kMaxUniformNumber = 11;
std::optional<int> uniform_number(Node n) {
  const auto u = n.integer();
  if (!u || *u < 1 || *u > kMaxUniformNumber) return std::nullopt;
  return *u;
}
}  // namespace

bool Decoder::decode_init(Node m) {
  const Node a = m.child(1);
  if (m.first().text() == "init" && a.is_atom("ok")) {  // trainer
    msg_.kind = Message::Kind::Init;
    return true;
  }
  msg_.side = side_word(a.text());
  if (msg_.side == Side::None) return false;
  Node mode = a.next();
  if (m.first().text() == "init") {
    msg_.kind = Message::Kind::Init;
    const auto unum = uniform_number(mode);
    if (!unum) {
      msg_.reason = "uniform number not 1-11";  // reason is a view: a literal, never a temporary
      return false;
    }
    msg_.unum = *unum;
    mode = mode.next();
  } else {
    msg_.kind = Message::Kind::Reconnect;
  }
  if (!mode.is_atom()) return false;
  msg_.mode = parse_referee(mode.text());
  return true;
}

bool Decoder::decode_params(Node m) {
  const std::string_view h = m.first().text();
  msg_.kind = h == "server_param"   ? Message::Kind::ServerParam
              : h == "player_param" ? Message::Kind::PlayerParam
                                    : Message::Kind::PlayerType;
  std::span<const std::string_view> names =
      h == "server_param"   ? std::span<const std::string_view>(kServerParamV7)
      : h == "player_param" ? std::span<const std::string_view>(kPlayerParamV7)
                            : std::span<const std::string_view>(kPlayerTypeV7);
  bool positional_id = h == "player_type";
  std::size_t pos = 0;
  for (Node n = m.child(1); n.valid(); n = n.next()) {
    Param p;
    if (n.is_list()) {  // (name value)
      const Node name = n.first(), value = name.next();
      if (!name.is_atom() || !value.valid() || value.is_list()) return false;
      p.name = name.text();
      p.text = value.text();
    } else if (positional_id) {  // v7 player_type: the id comes first
      const auto id = n.integer();
      if (!id) return false;
      msg_.unum = *id;
      positional_id = false;
      continue;
    } else {
      p.name = pos < names.size() ? names[pos] : std::string_view{};
      p.text = n.text();
      ++pos;
    }
    positional_id = false;
    Node tmp = n.is_list() ? n.child(1) : n;
    if (const auto v = tmp.number()) {
      p.value = *v;
      p.numeric = true;
    }
    if (p.name == "id" && p.numeric) msg_.unum = static_cast<int>(p.value);
    msg_.params.push_back(p);
  }
  return true;
}

bool Decoder::decode_sense_body(Node m) {
  msg_.kind = Message::Kind::SenseBody;
  SenseBody& b = msg_.body;
  const auto t = m.child(1).integer();
  if (!t) return false;
  b.time = msg_.time = *t;
  for (Node item = m.child(2); item.valid(); item = item.next()) {
    if (!item.is_list() || !item.first().is_atom()) return false;
    const std::string_view name = item.first().text();
    const Node v1 = item.child(1), v2 = item.child(2), v3 = item.child(3);
    auto num = [](Node n, double fallback) { return n.number().value_or(fallback); };
    auto count = [](Node n) { return n.integer().value_or(0); };
    if (name == "view_mode") {
      b.view_quality = v1.text();
      b.view_width = v2.text();
    } else if (name == "stamina") {
      b.stamina = num(v1, 0);
      b.effort = num(v2, 0);
      b.capacity = num(v3, -1);
    } else if (name == "speed") {
      b.speed = num(v1, 0);
      b.has_speed_direction = v2.number().has_value();
      b.speed_direction = num(v2, 0);
    } else if (name == "head_angle") {
      b.head_angle = num(v1, 0);
    } else if (name == "kick")
      b.kick = count(v1);
    else if (name == "dash")
      b.dash = count(v1);
    else if (name == "turn")
      b.turn = count(v1);
    else if (name == "say")
      b.say = count(v1);
    else if (name == "turn_neck")
      b.turn_neck = count(v1);
    else if (name == "catch")
      b.catch_count = count(v1);
    else if (name == "move")
      b.move = count(v1);
    else if (name == "change_view")
      b.change_view = count(v1);
    else if (name == "collision")
      b.collision = v1.text();
    else if (name == "tackle" && v1.first().text() == "expires")
      b.tackle_expires = count(v1.child(1));
    else if (name == "foul")
      for (Node part = v1; part.valid(); part = part.next())
        if (part.first().text() == "card") b.booked = part.child(1).text() != "none";
  }
  return true;
}

bool Decoder::decode_object(Node o, bool global, SeenObject& out) const {
  using T = SeenObject::Type;
  const Node name = o.first();
  if (!name.is_list() || !name.first().is_atom()) return false;
  const std::string_view w = name.first().text();
  if (w == "f" || w == "g" || w == "flag" || w == "goal") {  // the only names of landmarks
    std::array<std::string_view, 6> words{};
    std::size_t nw = 0;
    for (Node n = name.first(); n.valid() && nw < words.size(); n = n.next()) words[nw++] = n.text();
    if (const auto lm = find_landmark(std::span(words.data(), nw))) {
      out.landmark = *lm;
      out.type = (w == "g" || w == "goal") ? T::Goal : T::Flag;
    } else {
      out.type = T::Other;
    }
  } else if (w == "b" || w == "ball")
    out.type = T::Ball;
  else if (w == "B" || w == "Ball")
    out.type = T::CloseBall;
  else if (w == "F" || w == "Flag")
    out.type = T::CloseFlag;
  else if (w == "G" || w == "Goal")
    out.type = T::CloseGoal;
  else if (w == "P" || w == "Player")
    out.type = T::ClosePlayer;
  else if (w == "p" || w == "player") {
    out.type = T::Player;
    const Node team = name.child(1);
    out.team = team.text();
    const Node unum = team.next();
    if (unum.valid() && !uniform_number(unum)) return false;  // a number, when seen, is 1-11
    out.unum = uniform_number(unum).value_or(0);
    out.goalie = unum.next().is_atom("goalie");
  } else if (w == "l" || w == "line") {
    const auto line = find_line(name.child(1).text());
    if (!line) return false;
    out.type = T::Line;
    out.line = *line;
  } else {
    out.type = T::Other;
  }
  std::array<double, 8> v{};
  std::size_t n = 0;
  out.tackling = false;
  for (Node x = name.next(); x.valid(); x = x.next()) {
    const auto d = x.number();
    if (!d) {  // trailing markers: t (tackling), k (kicking), f (foul)
      out.tackling = out.tackling || x.is_atom("t");
      continue;
    }
    if (n < v.size()) v[n++] = *d;
  }
  if (n == 0) return false;
  if (global) {
    if (n < 2) return false;
    out.x = v[0];
    out.y = v[1];
    if (n >= 4) {
      out.vx = v[2];
      out.vy = v[3];
    }
    if (n >= 6) {
      out.has_body = true;
      out.body_direction = v[4];
      out.head_direction = v[5];
    }
    return true;
  }
  if (n == 1) {  // direction only
    out.direction = v[0];
    return true;
  }
  out.has_distance = true;
  out.distance = v[0];
  out.direction = v[1];
  if (n >= 4) {
    out.has_change = true;
    out.dist_change = v[2];
    out.dir_change = v[3];
  }
  if (n >= 6) {
    out.has_body = true;
    out.body_direction = v[4];
    out.head_direction = v[5];
  }
  return true;
}

bool Decoder::decode_see(Node m, bool global) {
  msg_.kind = global ? Message::Kind::SeeGlobal : Message::Kind::See;
  const auto t = m.child(1).integer();
  if (!t) return false;
  msg_.time = *t;
  for (Node o = m.child(2); o.valid(); o = o.next()) {
    SeenObject obj;
    if (!o.is_list() || !decode_object(o, global, obj)) {
      msg_.reason = "bad seen object";
      return false;
    }
    msg_.objects.push_back(obj);
  }
  return true;
}

bool Decoder::decode_hear(Node m) {
  using S = Hear::Sender;
  msg_.kind = Message::Kind::Hear;
  Hear& h = msg_.hear;
  Node a = m.child(1);
  if (a.is_atom("referee")) {  // trainer: (hear referee T MSG)
    const auto t = a.next().integer();
    if (!t) return false;
    h.time = *t;
    h.sender = S::Referee;
    h.text = a.next().next().text();
    h.referee = parse_referee(h.text);
    msg_.time = h.time;
    return !h.text.empty();
  }
  const auto t = a.integer();
  if (!t) return false;
  h.time = msg_.time = *t;
  const Node s = a.next();
  Node rest = s.next();
  if (s.is_list()) {  // trainer hears a player: (p "Team" N)
    h.sender = S::Player;
    h.team = s.child(1).text();
    h.unum = uniform_number(s.child(2)).value_or(0);
  } else if (s.is_atom("referee")) {
    h.sender = S::Referee;
  } else if (s.is_atom("self")) {
    h.sender = S::Self;
  } else if (s.is_atom("our") || s.is_atom("opp")) {  // short form, no direction
    h.sender = s.is_atom("our") ? S::Ally : S::Opponent;
    if (h.sender == S::Ally) h.unum = uniform_number(rest).value_or(0);
    return true;
  } else if (const auto dir = s.number()) {
    h.direction = *dir;
    h.sender = S::Player;
    if (rest.is_atom("our")) {
      h.sender = S::Ally;
      h.unum = uniform_number(rest.next()).value_or(0);
      rest = rest.next().next();
    } else if (rest.is_atom("opp")) {
      h.sender = S::Opponent;
      rest = rest.next();
    }
  } else if (s.is_atom()) {
    h.sender = S::Coach;  // coach, online_coach_left, online_coach_right
  } else {
    return false;
  }
  h.text = rest.text();
  if (h.sender == S::Referee) {
    if (h.text.empty()) return false;
    h.referee = parse_referee(h.text);
  }
  return true;
}

bool Decoder::decode_words(Node m) {
  const std::string_view h = m.first().text();
  using K = Message::Kind;
  msg_.kind = h == "ok"        ? K::Ok
              : h == "error"   ? K::Error
              : h == "warning" ? K::Warning
              : h == "score"   ? K::Score
                               : K::ChangePlayerType;
  const Node a = m.child(1);
  if (msg_.kind == K::Score) {
    const auto t = a.integer(), l = a.next().integer(), r = a.next().next().integer();
    if (!t || !l || !r) return false;
    msg_.time = *t;
    msg_.score_left = *l;
    msg_.score_right = *r;
    return true;
  }
  if (msg_.kind == K::ChangePlayerType) {
    const auto unum = uniform_number(a);
    if (!unum) return false;
    msg_.unum = *unum;
    if (a.next().valid()) {  // a teammate's change carries the type; an opponent's does not
      const auto type = a.next().integer();
      if (!type || *type < 0) return false;
      msg_.player_type = *type;
    }
    return true;
  }
  if (!a.is_atom()) return false;
  msg_.text = a.text();
  if (msg_.kind == K::Ok) msg_.time = a.next().integer().value_or(0);  // (ok look T ...)
  return true;
}

}  // namespace rcss
