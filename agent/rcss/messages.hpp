// Typed decoding of rcssserver messages (player and trainer side), protocol versions 7 to 19.
// A Decoder turns one datagram into a Message whose views point into the decoder's copy of
// the text, valid until the next decode(). Unknown or malformed messages come back as
// Kind::Unknown / Kind::Malformed with the reason, never as an exception.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "rcss/landmarks.hpp"
#include "rcss/sexp.hpp"

namespace rcss {

enum class Side : std::int8_t { None = 0, Left = 1, Right = -1 };

// Play modes the agent acts on; the referee's exact words are kept in RefereeCall::text.
// clang-format off
enum class PlayMode : std::uint8_t {
  Unknown, BeforeKickOff, PlayOn, TimeOver, KickOff, KickIn, FreeKick, CornerKick, GoalKick,
  Goal, DropBall, Offside, HalfTime, TimeUp, TimeExtended, Foul, GoalieCatch, Penalty, Other
};
// clang-format on

struct RefereeCall {
  std::string_view text;  // e.g. "goal_l_1"
  PlayMode mode = PlayMode::Unknown;
  Side side = Side::None;    // the team the call is for (the scorer for Goal)
  int number = 0;            // goal_l_N: the score N; yellow_card_l_N: the player
  bool changes_mode = true;  // false for yellow/red cards and other notes
};
RefereeCall parse_referee(std::string_view text);

struct Param {
  std::string_view name;  // empty for positional (v7) parameters without a known name
  std::string_view text;  // the value as sent (strings without quotes)
  double value = 0;
  bool numeric = false;
};

struct SenseBody {
  int time = 0;
  std::string_view view_quality, view_width;
  double stamina = 0, effort = 0, capacity = -1;
  double speed = 0, speed_direction = 0;  // speed direction relative to the head (v6+)
  bool has_speed_direction = false;
  double head_angle = 0;  // neck angle relative to the body
  int kick = 0, dash = 0, turn = 0, say = 0, turn_neck = 0, catch_count = 0, move = 0, change_view = 0;
  std::string_view collision;
  int tackle_expires = 0;  // cycles left of the freeze a tackle put the player in (v12+)
  bool booked = false;     // the referee showed the player a card (v14+: yellow or red)
};

struct SeenObject {
  enum class Type : std::uint8_t {
    Flag,
    Goal,
    Line,
    Ball,
    Player,
    CloseFlag,
    CloseGoal,
    CloseBall,
    ClosePlayer,
    Other
  };
  Type type = Type::Other;
  int landmark = -1;       // index into landmarks() for Flag and Goal
  Line line = Line::Left;  // for Line
  bool has_distance = false;
  double distance = 0;
  double direction = 0;   // degrees relative to the head (see); global x for see_global
  bool tackling = false;  // a player frozen by its tackle: the see's trailing t (v13+)
  bool has_change = false;
  double dist_change = 0, dir_change = 0;
  bool has_body = false;
  double body_direction = 0, head_direction = 0;
  std::string_view team;  // players; may be empty when too far
  int unum = 0;           // 0 when unknown
  bool goalie = false;
  // see_global only: absolute position, velocity and angles
  double x = 0, y = 0, vx = 0, vy = 0;
};

struct Hear {
  enum class Sender : std::uint8_t { Referee, Self, Coach, Player, Ally, Opponent, Other };
  int time = 0;
  Sender sender = Sender::Other;
  double direction = 0;   // Player/Ally/Opponent: where the voice came from
  int unum = 0;           // Ally, or the trainer's (p "Team" N)
  std::string_view team;  // the trainer's (p "Team" N)
  std::string_view text;  // said message or referee call
  RefereeCall referee;    // when sender == Referee
};

struct Message {
  enum class Kind : std::uint8_t {
    Malformed,
    Unknown,
    Init,
    Reconnect,
    ServerParam,
    PlayerParam,
    PlayerType,
    SenseBody,
    See,
    SeeGlobal,
    Hear,
    Think,
    Ok,
    Error,
    Warning,
    ChangePlayerType,
    Score
  };
  Kind kind = Kind::Unknown;
  std::string_view head;    // the first word: "see", "sense_body", ...
  std::string_view reason;  // why Malformed
  // Init: (init SIDE UNUM MODE) for players, (init ok) for trainers; Reconnect: (reconnect SIDE MODE)
  Side side = Side::None;
  int unum = 0;
  RefereeCall mode;
  // ServerParam, PlayerParam, PlayerType (id in unum)
  std::vector<Param> params;
  SenseBody body;
  // See, SeeGlobal (time in body.time)
  int time = 0;
  std::vector<SeenObject> objects;
  Hear hear;
  // Ok / Error / Warning: the words after the head ("synch_see", "illegal_command_form")
  std::string_view text;
  int score_left = 0, score_right = 0;
  int player_type = -1;  // ChangePlayerType: the new type of a teammate (unum), -1 if not given

  // The named parameter, or `fallback`.
  double param(std::string_view name, double fallback) const;
};

class Decoder {
 public:
  // Decodes one datagram; trailing NULs are ignored.
  const Message& decode(std::string_view datagram);
  const Message& last() const { return msg_; }

 private:
  void clear();
  bool decode_init(Node m);
  bool decode_params(Node m);
  bool decode_sense_body(Node m);
  bool decode_see(Node m, bool global);
  bool decode_hear(Node m);
  bool decode_object(Node o, bool global, SeenObject& out) const;
  bool decode_words(Node m);

  std::string text_;
  Sexp sexp_;
  Message msg_;
};

std::string_view kind_name(Message::Kind kind);

}  // namespace rcss
