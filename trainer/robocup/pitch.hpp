// A pitch: one rcssserver of our own with the offline trainer and one fuzzy player joined, on
// which evaluation episodes run back to back (thesis 4.6.1, Table 8). Both clients live in the
// calling thread; in synch mode the server steps as soon as both have answered (done).
//
// Per episode the trainer places the player at a random spot of its start region (Table 8: its
// own half) facing the goal it attacks, the ball on the centre spot, at the player's feet or
// loose in the region, and the opponents if there are any (opponents.hpp), switches to play_on
// and restores stamina. After a goal it resets them at once instead of sitting out the referee's
// 50 frozen after-goal steps. The episode ends at the target goals, when the ball leaves the
// field (or their half), after the maximum game time or a stretch of cycles without a kick, dash
// or turn, at the goalkeeper's catch, or once an opponent has held the ball a while.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "brain/engine.hpp"
#include "brain/word_table.hpp"
#include "evaluation/opposition.hpp"
#include "rcss/connection.hpp"
#include "rcss/isolation.hpp"
#include "rcss/server.hpp"
#include "rcss/session.hpp"
#include "robocup/opponents.hpp"

namespace robocup {

struct EpisodeRules {
  int target_goals = 10;  // Table 8: target fitness 0.05
  int max_cycles = 1200;  // 120 s of game time
  int idle_cycles = 100;  // 10 s without a player action
  bool ball_out_ends = true;
};

using evaluation::EpisodeEnd;
using evaluation::kEpisodeEndWords;
using evaluation::word;

struct EpisodeResult {
  int goals = 0;
  int kicks = 0;   // kicks the server executed (the player's sense_body counter)
  int cycles = 0;  // game cycles the episode lasted (Eq 6's ticks)
  EpisodeEnd end = EpisodeEnd::TimeUp;
  double start_x = 0, start_y = 0;
  int shots = 0;               // our kicks that sent the ball on its way into the goal mouth
  double start_to_goal = 0;    // the ball's distance from the centre of the goal attacked, at the start
  double closest_to_goal = 0;  // ... and the least it had in the episode
};

using evaluation::Placement;
using evaluation::start_placement;

// Pitches need the offline trainer with the referee on; throws std::invalid_argument naming
// `source` when the options do not give server::coach_w_referee=true.
void require_referee(const std::vector<std::string>& options, const std::string& source);

// Measurements time scripted cycles, which only synch mode steps at once; throws
// std::invalid_argument naming `source` when the options do not give server::synch_mode=true.
void require_synch_mode(const std::vector<std::string>& options, const std::string& source);

// A referee call that means the ball left the field or play stopped for a reason a lone player
// cannot mend (an own goal included): the episode is over, or the ball is placed again.
bool stops_play(const rcss::RefereeCall& call);

struct PitchSettings {
  rcss::ServerSettings server;
  rcss::SessionConfig player;
  EpisodeRules rules;
  std::chrono::milliseconds watchdog{1500};  // no datagram for this long: the pitch has failed
  std::chrono::milliseconds startup{5000};   // the server must take both clients within this
  evaluation::Opposition opposition;         // helios: the folder, resolved (helios_folder)
  // helios-base's own attacker plays in our player's place (the anchor of issue 42's baselines):
  // it joins as number 11, helios-base's centre forward, after 10 stand-ins that leave at once.
  bool helios_attacker = false;
  std::filesystem::path dir;  // run the server here (game logs); empty: scratch
  std::function<void(const rcss::ServerProcess&)> on_start;  // told of each server once both clients are in
  // Where the server and its clients live when this process keeps the host's network (an MPI
  // rank); null: this process's own namespace.
  std::shared_ptr<const rcss::PrivateNetwork> network;
};

// The server died or stopped answering; the pitch is unusable and must be replaced.
class PitchFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// The stop flag was raised (SIGINT).
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the player did in one cycle of an episode: for per-cycle logs.
struct CycleRecord {
  int cycle = 0;          // game time
  int episode_cycle = 0;  // cycles since the episode started
  const rcss::Session* session = nullptr;
  const std::vector<std::string>* commands = nullptr;  // what the player sent this cycle
  int goals = 0;                                       // so far in this episode
  double x = 0, y = 0, ball_x = 0, ball_y = 0;         // the trainer's true positions
};
using CycleObserver = std::function<void(const CycleRecord&)>;

// One scripted cycle (Pitch::step), as the trainer saw it: true positions, and what the player
// perceived and what the referee called.
struct Truth {
  double x = 0, y = 0, body = 0;  // the player; body in degrees, rcssserver's global frame
  double ball_x = 0, ball_y = 0;
  skills::Senses senses;      // the player's percept after this cycle's sensations
  bool goal = false;          // the referee called a goal for our side
  bool play_stopped = false;  // ... or a stop of play (ball out, an own goal)
};

class Pitch {
 public:
  // Starts the server on free ports and joins both clients; throws PitchFailure when it cannot.
  Pitch(const PitchSettings& settings, const std::atomic<bool>& stop);
  ~Pitch();
  Pitch(const Pitch&) = delete;
  Pitch& operator=(const Pitch&) = delete;

  // One episode with `engine` (which must outlive the call); the seed fixes the placement and
  // the player's hunt actions. Throws PitchFailure or Interrupted.
  EpisodeResult play(const brain::Engine& engine, std::uint64_t seed, const CycleObserver& observer = {});

  // Scripted cycles, for measuring the server (trainer calibrate): `trainer_command` sends the
  // offline trainer a command at once (move the ball or the player, change the play mode);
  // `step` plays one cycle in which the player sends `commands` instead of deciding.
  void trainer_command(const std::string& command) { trainer_->send(command); }
  Truth step(const std::vector<std::string>& commands);

  pid_t server_pid() const { return server_->pid(); }
  std::vector<pid_t> opponent_pids() const;  // goalkeeper first
  std::uint16_t port() const { return server_->port(); }
  const rcss::ServerProcess& server() const { return *server_; }
  long long cycles() const { return cycles_; }  // game cycles run on this pitch

 private:
  struct Seen {
    int unum = 0;
    double x = 0, y = 0;
  };
  struct View {  // the trainer's see_global of one cycle
    int time = -1;
    bool player_seen = false;
    double player_x = 0, player_y = 0, player_body = 0, ball_x = 0, ball_y = 0, ball_vx = 0, ball_vy = 0;
    std::vector<Seen> opponents;
  };
  void start(const PitchSettings& settings);
  void join_opponents(const PitchSettings& settings);
  void await(HeliosPlayer& player, const std::function<bool(const View&)>& joined);
  bool pump(View& view, std::vector<std::string>& player_out);  // until the next cycle is complete
  void idle_cycle(View& view);  // one cycle in which the player decides with the idle engine
  void fail(const std::string& what);
  void fail(const HeliosPlayer& o, const std::string& what);
  void join_dummies(int count);
  void join_helios_attacker(const PitchSettings& settings);
  void check_opponents();
  bool opponent_holds_ball(const View& view) const;
  bool kicked_by_attacker(const View& before, const View& now, double decay) const;
  void place(const Placement& p);
  void answer();  // the trainer's (done) for the cycle in hand

  PitchSettings settings_;
  const std::atomic<bool>& stop_;
  bool synch_ = true;
  std::unique_ptr<rcss::ServerProcess> server_;
  std::unique_ptr<rcss::Connection> trainer_, player_link_;
  std::unique_ptr<brain::Engine> idle_engine_;  // decides between episodes
  std::unique_ptr<rcss::Session> session_;
  std::vector<std::unique_ptr<HeliosPlayer>> opponents_;  // stopped before the server
  std::unique_ptr<HeliosPlayer> helios_attacker_;         // in our player's place, when asked
  int attacker_unum_ = 1;
  rcss::Decoder trainer_decoder_;
  bool trainer_owes_done_ = false;
  bool fresh_view_ = false;  // a see_global not yet consumed (real-time mode)
  bool player_think_pending_ = false;
  std::atomic<long long> cycles_{0};
  View last_view_;
  int time_ = -1;
  std::vector<std::string> sent_;         // the player's commands since the last cycle record
  std::vector<rcss::RefereeCall> calls_;  // referee calls heard this cycle
  std::vector<std::string> call_texts_;
};

}  // namespace robocup
