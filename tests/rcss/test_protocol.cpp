// The s-expression reader, the message decoders and the command encoders, against the captures.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

#include "fixture.hpp"
#include "rcss/commands.hpp"
#include "rcss/messages.hpp"
#include "rcss/sexp.hpp"
#include "rcss/world.hpp"

namespace {

using rcss::Message;
using K = rcss::Message::Kind;

TEST(Sexp, ParsesNestedListsAtomsAndStrings) {
  rcss::Sexp s;
  ASSERT_TRUE(s.parse("(hear 8 (p \"TeamA\" 1) \"shot\")\0\0"));
  const rcss::Node m = s.message();
  EXPECT_EQ(m.size(), 4);
  EXPECT_EQ(m.first().text(), "hear");
  EXPECT_EQ(m.child(1).integer(), 8);
  EXPECT_TRUE(m.child(2).is_list());
  EXPECT_EQ(m.child(2).child(1).kind(), rcss::Node::Kind::String);
  EXPECT_EQ(m.child(2).child(1).text(), "TeamA");
  EXPECT_EQ(m.child(3).text(), "shot");
  EXPECT_FALSE(m.child(4).valid());
  EXPECT_EQ(m.child(1).next().next().next().next().text(), "");  // walking off the end is safe
}

TEST(Sexp, RejectsMalformedInputWithAReason) {
  rcss::Sexp s;
  for (const char* bad : {"(dash 100", "dash 100)", ")(", "(say \"open)", "", "   ", "\0"}) {
    EXPECT_FALSE(s.parse(bad)) << bad;
    EXPECT_FALSE(s.error().empty()) << bad;
  }
  EXPECT_FALSE(s.parse(std::string(40, '(') + std::string(40, ')')));  // too deep
  EXPECT_TRUE(s.parse(std::string(30, '(') + std::string(30, ')')));
}

TEST(Sexp, NumbersMustBeWholeAtoms) {
  rcss::Sexp s;
  ASSERT_TRUE(s.parse("(x 3.78388e-24 -0 +2 12abc 7)"));
  const rcss::Node m = s.message();
  EXPECT_DOUBLE_EQ(*m.child(1).number(), 3.78388e-24);
  EXPECT_EQ(*m.child(2).number(), 0.0);
  EXPECT_EQ(*m.child(3).number(), 2.0);
  EXPECT_FALSE(m.child(4).number());
  EXPECT_FALSE(m.child(0).number());
  EXPECT_EQ(m.child(5).integer(), 7);
  EXPECT_FALSE(m.child(1).integer());
}

TEST(Sexp, FastDecimalsMatchStrtod) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-200, 200);
  rcss::Sexp s;
  for (int i = 0; i < 5000; ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", static_cast<int>(rng() % 7), u(rng));
    ASSERT_TRUE(s.parse(buf));
    EXPECT_EQ(*s.message().number(), std::strtod(buf, nullptr)) << buf;
  }
}

// Random bytes and mutated captures: decode must never crash (the sanitizer build checks reads).
TEST(Decoder, SurvivesRandomAndMutatedInput) {
  const auto lines = rcss_test::read_capture("goal_episode.txt");
  std::mt19937_64 rng(7);
  rcss::Decoder d;
  int decoded = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string s = lines[rng() % lines.size()].text;
    const int edits = 1 + static_cast<int>(rng() % 6);
    for (int e = 0; e < edits && !s.empty(); ++e) {
      const std::size_t at = rng() % s.size();
      switch (rng() % 3) {
        case 0: s[at] = "()\" 0-.a\0"[rng() % 9]; break;
        case 1: s.erase(at, 1 + rng() % 8); break;
        default: s.insert(at, 1, static_cast<char>(rng() % 256)); break;
      }
    }
    if (d.decode(s).kind != K::Malformed) ++decoded;
  }
  EXPECT_GT(decoded, 0);
}

// Every server line of every capture decodes to its kind; only the monitor's (show ...) is
// unknown to a player.
TEST(Decoder, EveryCapturedServerMessageDecodes) {
  for (const char* file : {"player_init_v19.txt", "player_init_v7.txt", "goal_episode.txt",
                           "trainer_session.txt", "gaussian_see.txt", "errors.txt"}) {
    rcss::Decoder d;
    int n = 0;
    for (const auto& line : rcss_test::read_capture(file)) {
      if (!line.from_server) continue;
      const Message& m = d.decode(line.text);
      ++n;
      if (line.text.rfind("(show ", 0) == 0) {  // cut short in the capture
        EXPECT_TRUE(m.kind == K::Unknown || m.kind == K::Malformed);
        continue;
      }
      EXPECT_NE(m.kind, K::Malformed) << file << ": " << line.text.substr(0, 120) << " (" << m.reason << ")";
      EXPECT_NE(m.kind, K::Unknown) << file << ": " << line.text.substr(0, 120);
      EXPECT_EQ(rcss::kind_name(m.kind), m.head) << file << ": " << line.text.substr(0, 80);
      if (m.kind == K::See) {
        for (const auto& o : m.objects) EXPECT_NE(o.type, rcss::SeenObject::Type::Other) << line.text;
      }
    }
    EXPECT_GT(n, 10) << file;
  }
}

TEST(Decoder, InitAndParamsV19) {
  const auto lines = rcss_test::read_capture("player_init_v19.txt");
  rcss::Decoder d;
  const Message& init = d.decode(lines[1].text);
  ASSERT_EQ(init.kind, K::Init);
  EXPECT_EQ(init.side, rcss::Side::Left);
  EXPECT_EQ(init.unum, 1);
  EXPECT_EQ(init.mode.mode, rcss::PlayMode::BeforeKickOff);
  const Message& sp = d.decode(lines[2].text);
  ASSERT_EQ(sp.kind, K::ServerParam);
  EXPECT_GT(sp.params.size(), 150u);
  EXPECT_EQ(sp.param("synch_mode", -1), 1);
  EXPECT_EQ(sp.param("quantize_step_l", -1), 0.01);
  EXPECT_EQ(sp.param("ball_size", -1), 0.085);
  const Message& pt = d.decode(lines[5].text);
  ASSERT_EQ(pt.kind, K::PlayerType);
  EXPECT_EQ(pt.unum, 1);
  EXPECT_DOUBLE_EQ(pt.param("player_decay", -1), 0.459309);
  EXPECT_DOUBLE_EQ(pt.param("land_dist_noise_rate", -1), 0.00125);
}

TEST(Decoder, PositionalParamsV7) {
  const auto lines = rcss_test::read_capture("player_init_v7.txt");
  rcss::Decoder d;
  const Message& sp = d.decode(lines[2].text);
  ASSERT_EQ(sp.kind, K::ServerParam);
  EXPECT_EQ(sp.params.size(), 103u);
  EXPECT_EQ(sp.param("player_size", -1), 0.3);
  EXPECT_EQ(sp.param("kickable_margin", -1), 0.7);
  EXPECT_EQ(sp.param("ball_decay", -1), 0.94);
  const Message& pp = d.decode(lines[3].text);
  EXPECT_EQ(pp.param("player_types", -1), 18);
  const Message& pt = d.decode(lines[5].text);
  ASSERT_EQ(pt.kind, K::PlayerType);
  EXPECT_EQ(pt.unum, 1);
  EXPECT_DOUBLE_EQ(pt.param("inertia_moment", -1), 6.48271);
  EXPECT_DOUBLE_EQ(pt.param("effort_min", -1), 0.48063);
}

TEST(Decoder, SenseBodyV19AndV7) {
  rcss::Decoder d;
  const Message& b = d.decode(
      "(sense_body 3 (view_mode high normal) (stamina 7945 1 130555) (speed 0.24 -3) (head_angle 0) (kick 0) "
      "(dash 1) (turn 1) (say 0) (turn_neck 0) (catch 0) (move 8) (change_view 0) (change_focus 0) (arm "
      "(movable 0) "
      "(expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) "
      "(collision none) (foul (charged 0) (card none)) (focus_point 0 0))");
  ASSERT_EQ(b.kind, K::SenseBody);
  EXPECT_EQ(b.body.time, 3);
  EXPECT_EQ(b.body.view_width, "normal");
  EXPECT_EQ(b.body.stamina, 7945);
  EXPECT_EQ(b.body.capacity, 130555);
  EXPECT_EQ(b.body.speed, 0.24);
  EXPECT_EQ(b.body.speed_direction, -3);
  EXPECT_EQ(b.body.dash, 1);
  EXPECT_EQ(b.body.move, 8);
  EXPECT_EQ(b.body.collision, "none");
  EXPECT_EQ(b.body.tackle_expires, 0);
  EXPECT_FALSE(b.body.booked);
  // frozen by a tackle for 7 more cycles, with a yellow card
  const Message& tackled = d.decode(
      "(sense_body 9 (view_mode high normal) (stamina 7945 1 130555) (speed 0 0) (head_angle 0) (kick 0) "
      "(dash 1) (turn 1) (say 0) (turn_neck 0) (catch 0) (move 8) (change_view 0) (tackle (expires 7) (count "
      "3)) (collision none) (foul (charged 0) (card yellow)) (focus_point 0 0))");
  EXPECT_EQ(tackled.body.tackle_expires, 7);
  EXPECT_TRUE(tackled.body.booked);
  const Message& v7 = d.decode(
      "(sense_body 3 (view_mode high normal) (stamina 7945 1) (speed 0.23 1) (head_angle 0) "
      "(kick 0) (dash 1) (turn 1) (say 0) (turn_neck 0) (catch 0) (move 8) (change_view 0))");
  ASSERT_EQ(v7.kind, K::SenseBody);
  EXPECT_EQ(v7.body.capacity, -1);
  EXPECT_EQ(v7.body.turn, 1);
}

TEST(Decoder, SeeObjects) {
  rcss::Decoder d;
  const Message& m = d.decode(
      "(see 4 ((f g r b) 17.8 23 -0.356 0.4) ((g r) 16.3 0 -0.326 -0) ((F) 0.2 -173) ((b) 3.7 0 -0.296 -0.1) "
      "((l r) 16.3 90) ((p \"TeamB\" 3 goalie) 12 -5 0 0 170 10 t) ((p) 40 3) ((flag c) 10 0))");
  ASSERT_EQ(m.kind, K::See);
  ASSERT_EQ(m.objects.size(), 8u);
  using T = rcss::SeenObject::Type;
  EXPECT_EQ(m.objects[0].type, T::Flag);
  EXPECT_EQ(rcss::landmarks()[static_cast<std::size_t>(m.objects[0].landmark)].name, "f g r b");
  EXPECT_TRUE(m.objects[0].has_change);
  EXPECT_EQ(m.objects[1].type, T::Goal);
  EXPECT_EQ(m.objects[2].type, T::CloseFlag);
  EXPECT_EQ(m.objects[3].type, T::Ball);
  EXPECT_EQ(m.objects[3].distance, 3.7);
  EXPECT_EQ(m.objects[4].type, T::Line);
  EXPECT_EQ(m.objects[4].line, rcss::Line::Right);
  EXPECT_EQ(m.objects[5].team, "TeamB");
  EXPECT_EQ(m.objects[5].unum, 3);
  EXPECT_TRUE(m.objects[5].goalie);
  EXPECT_EQ(m.objects[5].body_direction, 170);
  EXPECT_TRUE(m.objects[5].tackling);  // the trailing t: frozen by its tackle
  EXPECT_FALSE(m.objects[6].tackling);
  EXPECT_EQ(m.objects[6].type, T::Player);
  EXPECT_EQ(m.objects[6].unum, 0);
  EXPECT_EQ(m.objects[7].landmark, 0);  // long names (v<6)
}

TEST(Decoder, HearForms) {
  rcss::Decoder d;
  const Message& r = d.decode("(hear 15 referee goal_l_1)");
  EXPECT_EQ(r.hear.sender, rcss::Hear::Sender::Referee);
  EXPECT_EQ(r.hear.referee.mode, rcss::PlayMode::Goal);
  EXPECT_EQ(r.hear.referee.side, rcss::Side::Left);
  EXPECT_EQ(r.hear.referee.number, 1);
  const Message& t = d.decode("(hear referee 15 kick_off_r)");
  EXPECT_EQ(t.hear.time, 15);
  EXPECT_EQ(t.hear.referee.mode, rcss::PlayMode::KickOff);
  EXPECT_EQ(t.hear.referee.side, rcss::Side::Right);
  const Message& self = d.decode("(hear 9 self \"shot\")");
  EXPECT_EQ(self.hear.sender, rcss::Hear::Sender::Self);
  EXPECT_EQ(self.hear.text, "shot");
  const Message& ally = d.decode("(hear 9 -30 our 4 \"pass\")");
  EXPECT_EQ(ally.hear.sender, rcss::Hear::Sender::Ally);
  EXPECT_EQ(ally.hear.unum, 4);
  EXPECT_EQ(ally.hear.direction, -30);
  EXPECT_EQ(ally.hear.text, "pass");
  const Message& tp = d.decode("(hear 8 (p \"TeamA\" 1) \"shot\")");
  EXPECT_EQ(tp.hear.team, "TeamA");
  EXPECT_EQ(tp.hear.unum, 1);
  EXPECT_EQ(rcss::parse_referee("yellow_card_l_7").changes_mode, false);
  EXPECT_EQ(rcss::parse_referee("time_over").mode, rcss::PlayMode::TimeOver);
}

TEST(Decoder, ErrorsWarningsAndOk) {
  rcss::Decoder d;
  EXPECT_EQ(d.decode("(error only_init_allowed_on_init_port)").text, "only_init_allowed_on_init_port");
  EXPECT_EQ(d.decode("(warning message_not_null_terminated)").kind, K::Warning);
  const Message& ok = d.decode("(ok check_ball 4 in_field)");
  EXPECT_EQ(ok.text, "check_ball");
  EXPECT_EQ(ok.time, 4);
  EXPECT_EQ(d.decode("(init ok)").kind, K::Init);
  EXPECT_EQ(d.decode("(reconnect r play_on)").side, rcss::Side::Right);
  EXPECT_EQ(d.decode("(see x)").kind, K::Malformed);
  EXPECT_EQ(d.decode("(fullstate 3)").kind, K::Unknown);
  EXPECT_EQ(d.decode("hello").kind, K::Malformed);
}

// At the first kick-off rcssserver 19 gives every player a random heterogeneous type, and says so
// with the type to teammates, without it to opponents; the world model plays with its own.
TEST(Decoder, PlayerTypeChanges) {
  rcss::Decoder d;
  const Message& ally = d.decode("(change_player_type 3 7)");
  EXPECT_EQ(ally.kind, K::ChangePlayerType);
  EXPECT_EQ(ally.unum, 3);
  EXPECT_EQ(ally.player_type, 7);
  EXPECT_EQ(d.decode("(change_player_type 4)").player_type, -1);
  EXPECT_EQ(d.decode("(change_player_type 4 x)").kind, K::Malformed);

  rcss::WorldModel w;
  w.apply(d.decode("(init l 3 before_kick_off)"));
  w.apply(
      d.decode("(player_type (id 7) (player_decay 0.5) (inertia_moment 7.5) (player_size 0.3) "
               "(kickable_margin 0.9))"));
  EXPECT_DOUBLE_EQ(w.physics().kickable_margin, 0.7);
  w.apply(d.decode("(change_player_type 2 7)"));  // a teammate's
  EXPECT_DOUBLE_EQ(w.physics().kickable_margin, 0.7);
  w.apply(d.decode("(change_player_type 3 7)"));
  EXPECT_DOUBLE_EQ(w.physics().kickable_margin, 0.9);
  EXPECT_DOUBLE_EQ(w.physics().inertia_moment, 7.5);
}

// A goalie's catch reaches as its type says (rcssserver's heterogeneous goalie): certain within
// catchable_area_l * (2 - stretch), possible out to catchable_area_l * stretch.
TEST(Decoder, TheGoaliesCatchReachesAsItsTypeSays) {
  rcss::Decoder d;
  rcss::WorldModel w;
  w.apply(d.decode("(init l 1 before_kick_off)"));
  w.apply(d.decode("(server_param (catchable_area_l 1.2) (catchable_area_w 1))"));
  EXPECT_DOUBLE_EQ(w.catchable_length(), 1.2);
  EXPECT_DOUBLE_EQ(w.catchable_length_max(), 1.2);
  w.apply(d.decode("(player_type (id 4) (catchable_area_l_stretch 1.25))"));
  w.apply(d.decode("(change_player_type 1 4)"));
  EXPECT_DOUBLE_EQ(w.catchable_length(), 0.9);
  EXPECT_DOUBLE_EQ(w.catchable_length_max(), 1.5);
  w.apply(d.decode("(player_type (id 5) (catchable_area_l_stretch 7))"));  // out of range: kept at 1
  w.apply(d.decode("(change_player_type 1 5)"));
  EXPECT_DOUBLE_EQ(w.catchable_length_max(), 1.2);
}

// Our encoders write exactly what the capture clients sent.
std::string reencode(const std::string& text) {
  rcss::Sexp s;
  if (!s.parse(text)) return "unparsable";
  const rcss::Node m = s.message();
  const std::string_view h = m.first().text();
  auto num = [&](int i) { return *m.child(i).number(); };
  if (h == "init") return rcss::init_command(m.child(1).text(), *m.child(2).child(1).integer(), m.size() > 3);
  if (h == "move") return rcss::move_command(num(1), num(2));
  if (h == "turn") return rcss::turn_command(num(1));
  if (h == "dash") return m.size() > 2 ? rcss::dash_command(num(1), num(2)) : rcss::dash_command(num(1));
  if (h == "kick") return rcss::kick_command(num(1), num(2));
  if (h == "say") return rcss::say_command(m.child(1).text());
  if (h == "done") return rcss::done_command();
  if (h == "change_view") return rcss::change_view_command(m.child(1).text());
  if (h == "gaussian_see") return rcss::gaussian_see_command();
  return "unsupported " + std::string(h);
}

TEST(Commands, ReproduceCapturedPlayerCommands) {
  int n = 0;
  for (const char* file :
       {"player_init_v19.txt", "player_init_v7.txt", "goal_episode.txt", "gaussian_see.txt"})
    for (const auto& line : rcss_test::read_capture(file))
      if (!line.from_server) {
        EXPECT_EQ(reencode(line.text), line.text) << file;
        ++n;
      }
  EXPECT_GT(n, 100);
}

TEST(Commands, FormatAndLimits) {
  EXPECT_EQ(rcss::format_number(100), "100");
  EXPECT_EQ(rcss::format_number(-0.001), "0");
  EXPECT_EQ(rcss::format_number(31.456), "31.46");
  EXPECT_EQ(rcss::dash_command(80, -45), "(dash 80 -45)");
  EXPECT_EQ(rcss::tackle_command(-30), "(tackle -30)");
  EXPECT_EQ(rcss::tackle_command(-30, true), "(tackle -30 on)");  // a foul
  EXPECT_EQ(rcss::trainer_move_player("TeamA", 1, 35, 0, 0), "(move (player TeamA 1) 35 0 0 0 0)");
  EXPECT_LT(rcss::say_command(std::string(20000, 'x')).size(), rcss::kMaxCommand);
  // librcsc's messages say parentheses and spaces, which rcssserver takes within quotes; a quote
  // would end the string early.
  EXPECT_EQ(rcss::say_command("bqivX("), "(say \"bqivX(\")");
  EXPECT_EQ(rcss::say_command("a \"b\" (c)"), "(say \"a _b_ (c)\")");
  EXPECT_TRUE(rcss::valid_team_name("Team.A/1:"));
  EXPECT_FALSE(rcss::valid_team_name("Team$A"));
  EXPECT_FALSE(rcss::valid_team_name("ABCDEFGHIJKLMNOPQ"));
  EXPECT_FALSE(rcss::valid_team_name(""));
}

}  // namespace

// Landmark look-up by the words of a see name: every landmark by its own words and in long
// form, and nothing for near misses.
TEST(Landmarks, FoundByTheirWordsOnly) {
  const auto find = [](std::vector<std::string_view> words) { return rcss::find_landmark(words); };
  for (std::size_t i = 0; i < rcss::landmarks().size(); ++i) {
    const std::string_view name = rcss::landmarks()[i].name;
    std::vector<std::string_view> words;
    for (std::size_t b = 0; b < name.size();) {
      const std::size_t e = std::min(name.find(' ', b), name.size());
      words.push_back(name.substr(b, e - b));
      b = e + 1;
    }
    EXPECT_EQ(find(words), std::optional<int>(static_cast<int>(i))) << name;
    words[0] = words[0] == "f" ? "flag" : "goal";
    EXPECT_EQ(find(words), std::optional<int>(static_cast<int>(i))) << name;
  }
  using namespace std::string_view_literals;
  for (const auto& miss : std::vector<std::vector<std::string_view>>{{},
                                                                     {""},
                                                                     {"f"},
                                                                     {"g"},
                                                                     {"f", "t", "r", "5"},
                                                                     {"f", "t", "r", "500"},
                                                                     {"f", "t", "r", "10", "x"},
                                                                     {"x", "c"},
                                                                     {"F", "c"},
                                                                     {"f", "c "},
                                                                     {"fc"},
                                                                     {"\0f"sv, "c"},
                                                                     {"\0\0f c"sv},
                                                                     {"l", "r"}}) {
    EXPECT_FALSE(find(miss)) << miss.size();
  }
}
