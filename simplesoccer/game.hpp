#pragma once
// The SimpleSoccer world: a grid field, one ball, up to 11 players a side, ticked one cell at a time.
// Rules are documented in simplesoccer/README.md. The hot path (command, tick, view) never allocates.
#include <array>
#include <cstdint>
#include <limits>
#include <span>

#include "simplesoccer/config.hpp"
#include "simplesoccer/geometry.hpp"
#include "simplesoccer/random.hpp"

namespace simplesoccer {

inline constexpr int kMaxTeamSize = 11;
inline constexpr int kMaxPlayers = 2 * kMaxTeamSize;

enum class CommandType : std::uint8_t { None, Turn, Dash, Kick };

// direction: degrees relative to facing, clockwise positive; power: percent (clamped to [0, 100]);
// face: turn to `direction` once the action has completed. None leaves an action in progress running.
struct Command {
  CommandType type = CommandType::None;
  double direction = 0.0;
  double power = 0.0;
  bool face = false;

  static constexpr Command none() { return {}; }
  static constexpr Command turn(double dir) { return {CommandType::Turn, dir, 0.0, false}; }
  static constexpr Command dash(double dir, double pow, bool fc = false) {
    return {CommandType::Dash, dir, pow, fc};
  }
  static constexpr Command kick(double dir, double pow, bool fc = false) {
    return {CommandType::Kick, dir, pow, fc};
  }
};

// One object as a player sees it. direction is relative to facing in (-180, 180]; distance is
// Euclidean between cell centres. Fields other than `visible` are meaningful only when visible.
struct Seen {
  bool visible = false;
  Cell cell;
  double direction = 0.0;
  double distance = 0.0;
};

struct SeenPlayer {
  int id = 0;
  Side team = Side::West;
  Cell cell;
  double direction = 0.0;
  double distance = 0.0;
};

// What one player perceives after a tick. Preallocated inside Game and refreshed in place.
struct View {
  int id = 0;
  Side team = Side::West;
  Cell self;                    // always known
  double facing = 0.0;          // absolute degrees, always known
  Side attacking = Side::East;  // end of the goal this player scores in
  Seen ball;
  std::array<Seen, 2> goals;   // indexed by index(Side) of the goal's end
  bool ball_kickable = false;  // true even when the ball is not visible (e.g. just behind)
  std::array<SeenPlayer, kMaxPlayers - 1> seen_players;
  int seen_player_count = 0;

  const Seen& attacked_goal() const { return goals[index(attacking)]; }
  const Seen& defended_goal() const { return goals[index(opponent(attacking))]; }
  std::span<const SeenPlayer> players() const {
    return {seen_players.data(), static_cast<std::size_t>(seen_player_count)};
  }
};

enum class EndReason : std::uint8_t { None, TickLimit, Inactivity, GoalTarget, BallOut };
const char* name(EndReason r);

struct PlayerStats {
  int goals = 0;      // scored into the goal its team attacks (credited to the last kicker)
  int own_goals = 0;  // last kicker when the ball entered its own team's goal
  int kicks = 0;      // successful kicks (ball within kickable distance)
  int cells_moved = 0;
  int turns = 0;  // times the facing changed (turn command or `face`)
  bool acted() const { return kicks + cells_moved + turns > 0; }
};

struct Stats {
  int ticks = 0;
  std::array<int, 2> goals{};  // by team (index(Side))
  std::array<int, 2> kicks{};
  // Minimum distance from the ball (on the field) to the goal each team attacks, over the game,
  // including every kick-off position. This is `dist` of thesis Eq 7.
  std::array<double, 2> min_ball_goal_distance{};
  int ball_cells_moved = 0;
  std::array<PlayerStats, kMaxPlayers> players{};
};

// What happened during the last tick (for replays and adapters).
struct TickEvents {
  int kicker = -1;  // player whose kick took effect, or -1
  bool goal = false;
  Side goal_for = Side::West;  // team credited with the goal
  int scorer = -1;             // last kicker when the goal went in, or -1
};

class Game {
 public:
  // Throws ConfigError for an inconsistent config and std::invalid_argument for bad team sizes.
  Game(const Config& config, int west_players, int east_players, std::uint64_t seed);

  // Starts a new game with the same config and teams; allocation-free, so trials can reuse a Game.
  void reset(std::uint64_t seed);

  void command(int player, const Command& cmd);  // takes effect at the next tick(); last one wins
  void tick();

  bool over() const { return end_ != EndReason::None; }
  EndReason end_reason() const { return end_; }
  int tick_count() const { return stats_.ticks; }
  const Stats& stats() const { return stats_; }
  const TickEvents& last_events() const { return events_; }
  const Config& config() const { return cfg_; }

  int player_count() const { return count_; }
  int team_size(Side s) const { return sizes_[index(s)]; }
  Side team(int p) const { return players_[p].team; }
  Cell player_cell(int p) const { return players_[p].cell; }
  double facing(int p) const { return players_[p].facing; }
  Cell ball() const { return ball_.cell; }
  bool kickable(int p) const;
  const View& view(int p) const { return views_[p]; }
  Side kick_off_team() const { return kick_off_; }
  bool ball_touched() const { return ball_touched_; }
  // Nothing part-way through a dash or kick: the ball and every player stand still.
  bool at_rest() const;
  // Whether the last tick saw a player move, turn or kick (what the inactivity end counts), and
  // the ticks since one did.
  bool acted_last_tick() const { return acted_this_tick_; }
  // Whether player p moved a cell in the last tick (a turn now is limited by turn_limit_running).
  bool ran(int p) const { return players_[p].ran; }
  double stride(int p) const { return players_[p].stride; }
  int idle_ticks() const { return idle_ticks_; }

  // Scenario set-up (tests, tools): moves an object, without rule checks, and cancels its motion;
  // views are refreshed.
  void place_player(int p, Cell cell, double facing);
  void place_ball(Cell cell);
  // ... and play on without a kick-off: the ball counts as touched, so nobody is kept out of the
  // centre circle.
  void play_on() { ball_touched_ = true; }

  bool on_field(Cell c) const { return c.x >= 0 && c.x < cfg_.length && c.y >= 0 && c.y < cfg_.width; }
  bool in_goal(Cell c, Side end) const;
  bool in_centre_circle(Cell c) const;

 private:
  // A multi-cell move in progress: cell k of the path is origin + round(k * step).
  struct Motion {
    Cell origin;
    double sx = 0.0, sy = 0.0;
    int total = 0, done = 0;
    bool face = false;
    double face_dir = 0.0;
    double speed = 1.0;  // cells per tick (a dash with dash_speed_by_power)
    bool active() const { return done < total; }
    Cell next() const;
  };
  // The per-cell step of the last direction a motion took: players and the ball mostly go on in
  // the direction they went before, and the trigonometry was a tenth of an evaluation's time.
  struct Heading {
    double dir = std::numeric_limits<double>::quiet_NaN();
    double sx = 0.0, sy = 0.0;
  };
  struct Player {
    Side team = Side::West;
    Cell cell;
    Cell start;        // where the game started it (or place_player put it)
    bool ran = false;  // moved a cell in the last tick
    // Progress toward the next cell of dashes slower than a cell per tick: kept between them, as
    // an rcssserver player keeps what a dash gave it when it turns next.
    double stride = 0.0;
    double facing = 0.0;
    Motion motion;
    Command pending;
    Heading heading;
    // cos and sin of `facing` as of the last view (a facing changes far less often than views are
    // refreshed; see Heading)
    double view_facing = std::numeric_limits<double>::quiet_NaN();
    double view_cos = 1.0, view_sin = 0.0;
  };
  struct Ball {
    Cell cell;
    Motion motion;  // its speed decays by ball_decay each tick
    int last_kicker = -1;
    double stride = 0.0;  // progress toward the next cell
  };

  static Motion make_motion(Cell origin, double abs_dir, int cells, Heading& heading);
  void place_for_kick_off();
  Cell random_player_cell(Side team);
  bool occupied(Cell c, int except) const;
  void apply_commands();
  void apply(int p, const Command& cmd);
  void kick(int p, const Command& cmd, double abs_dir);
  void end_dash(int p);
  void add_to_roll(double power, double abs_dir);
  void step_ball();
  bool roll_one_cell();  // false when the ball stopped: a goal or a wall
  void score(Side end);
  void step_player(int p);
  bool player_may_enter(int p, Cell c) const;
  void note_ball_position();
  void check_end();
  void update_views();
  void update_view(int p);
  bool in_view(const Player& pl, double cs, double sn, Cell target) const;
  void see(const Player& pl, double cs, double sn, Cell target, Seen& out) const;

  Config cfg_;
  Rng rng_;
  std::array<int, 2> sizes_{};
  int count_ = 0;
  std::array<Player, kMaxPlayers> players_{};
  std::array<View, kMaxPlayers> views_{};
  Ball ball_;
  Heading ball_heading_;
  Side kick_off_ = Side::West;
  bool ball_touched_ = false;
  bool acted_this_tick_ = false;
  int idle_ticks_ = 0;
  Stats stats_;
  TickEvents events_;
  EndReason end_ = EndReason::None;
  bool ball_out_ = false;   // the ball hit a wall with ball_out_ends
  double diamond_a_ = 0.0;  // half the diamond's forward diagonal
  double diamond_b_ = 0.0;  // half its lateral diagonal
};

}  // namespace simplesoccer
