#include "view/series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "brain/text_io.hpp"

namespace view {
namespace {

namespace fsys = std::filesystem;

double share(double part, double whole) { return whole > 0 ? 100 * part / whole : 0; }

// The regularised incomplete beta function I_x(a, b) by its continued fraction (Lentz's
// method), which converges within a few dozen terms for x < (a + 1) / (a + b + 2).
double beta_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  d = 1 / (std::abs(d) < kTiny ? kTiny : d);
  double f = d;
  for (int m = 1; m <= 300; ++m) {
    for (const double num : {m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
                             -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))}) {
      d = 1 + num * d;
      d = 1 / (std::abs(d) < kTiny ? kTiny : d);
      c = 1 + num / c;
      if (std::abs(c) < kTiny) c = kTiny;
      f *= c * d;
    }
    if (std::abs(c * d - 1) < 1e-15) break;
  }
  return f;
}
double incomplete_beta(double a, double b, double x) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log(1 - x));
  return x < (a + 1) / (a + b + 2) ? front * beta_fraction(a, b, x) / a
                                   : 1 - front * beta_fraction(b, a, 1 - x) / b;
}

double variance(const std::vector<double>& x, double mean) {
  double s = 0;
  for (const double v : x) s += (v - mean) * (v - mean);
  return x.size() > 1 ? s / static_cast<double>(x.size() - 1) : 0;
}

std::string number(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

MatchFigures figures(const MatchSummary& m, char side) {
  const std::size_t us = side == 'l' ? 0 : 1, them = 1 - us;
  const SidePlay &a = m.side[us], &b = m.side[them];
  const double play_on = m.ball_left_half + m.ball_right_half;
  MatchFigures f;
  f.goals_for = a.goals;
  f.goals_against = b.goals;
  f.shots_for = a.shots;
  f.shots_against = b.shots;
  f.passes = a.passes;
  f.pass_completion = share(a.passes_completed, a.passes);
  f.territory = share(side == 'l' ? m.ball_right_half : m.ball_left_half, play_on);
  f.possession = share(a.held, play_on);
  f.kicks_a_possession = a.possessions > 0 ? static_cast<double>(a.kicks) / a.possessions : 0;
  f.play_on = play_on;
  const PassAudit& said = m.passes[us];
  f.passes_said = said.said;
  f.said_received = share(said.to_receiver, said.said);
  f.said_taken = share(said.to_opponent, said.said);
  f.mate_kicks = share(a.kicks_with_mate, a.kicks_in_play);
  f.opponent_kicks = share(a.kicks_with_opponent, a.kicks_in_play);
  f.contests = m.contests;
  f.contests_won = share(m.contests_next[us], m.contests);
  f.lost_own_third = a.passes_lost_from[0];
  f.lost_middle = a.passes_lost_from[1];
  f.lost_their_third = a.passes_lost_from[2];
  f.fouls = a.fouls;
  f.cards = a.yellow_cards + a.red_cards;
  return f;
}

std::vector<MatchSummary> load_series(const std::string& dir) {
  if (!fsys::is_directory(dir)) throw std::runtime_error(dir + ": not a folder of matches");
  std::map<long long, std::string> games;  // by the folder's number, else after them by name
  std::vector<std::string> named;
  for (const auto& match : fsys::directory_iterator(dir)) {
    if (!match.is_directory() || match.is_symlink()) continue;
    std::string game;
    for (const auto& f : fsys::directory_iterator(match.path())) {
      const std::string n = f.path().filename().string();
      // rcssserver writes a match it is still playing as incomplete.rcg: a series in progress
      // is read as far as it has been played
      if (n.starts_with("incomplete.")) continue;
      if (f.is_regular_file() && (n.ends_with(".rcg") || n.ends_with(".rcg.gz"))) {
        if (!game.empty()) throw std::runtime_error(match.path().string() + ": holds more than one game log");
        game = f.path().string();
      }
    }
    if (game.empty()) continue;  // a match not played yet, or a folder of something else
    const std::string name = match.path().filename().string();
    if (!name.empty() && name.size() <= 9 && name.find_first_not_of("0123456789") == std::string::npos)
      games[std::stoll(name)] = game;
    else
      named.push_back(game);
  }
  std::sort(named.begin(), named.end());
  std::vector<std::string> ordered;
  for (const auto& [k, game] : games) ordered.push_back(game);
  ordered.insert(ordered.end(), named.begin(), named.end());
  std::vector<MatchSummary> out;
  for (const std::string& game : ordered) {
    const std::string text = text_log_beside(game);
    const GameLog log = load_rcg(game);
    if (text.empty()) {
      out.push_back(summarise(log, nullptr));
      continue;
    }
    const std::string rcl = read_log_text(text, "text log");
    const std::vector<RefereeRecord> calls = parse_rcl_referee(rcl, text);
    out.push_back(summarise(log, &calls));
    out.back().passes = audit_passes(log, rcl, text);
  }
  if (out.empty()) throw std::runtime_error(dir + ": holds no match folder with a game log (.rcg)");
  return out;
}

SampleStats describe(const std::vector<double>& x) {
  SampleStats s;
  s.n = static_cast<int>(x.size());
  if (x.empty()) return s;
  for (const double v : x) s.mean += v;
  s.mean /= static_cast<double>(x.size());
  s.standard_error = std::sqrt(variance(x, s.mean) / static_cast<double>(x.size()));
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  return s;
}

Welch welch(const std::vector<double>& a, const std::vector<double>& b) {
  Welch w;
  if (a.size() < 2 || b.size() < 2) return w;
  const SampleStats sa = describe(a), sb = describe(b);
  const double va = sa.standard_error * sa.standard_error, vb = sb.standard_error * sb.standard_error;
  if (va + vb <= 0) return w;
  w.t = (sa.mean - sb.mean) / std::sqrt(va + vb);
  w.df = (va + vb) * (va + vb) /
         (va * va / static_cast<double>(a.size() - 1) + vb * vb / static_cast<double>(b.size() - 1));
  w.p = incomplete_beta(w.df / 2, 0.5, w.df / (w.df + w.t * w.t));
  return w;
}

std::string series_table(const std::vector<std::vector<MatchSummary>>& series,
                         const std::vector<std::string>& names, char side) {
  struct Row {
    const char* name;
    double MatchFigures::*field;
    int digits;
  };
  static const Row kRows[] = {
      {"goals for", &MatchFigures::goals_for, 2},
      {"goals against", &MatchFigures::goals_against, 2},
      {"shots for", &MatchFigures::shots_for, 2},
      {"shots against", &MatchFigures::shots_against, 2},
      {"passes in play", &MatchFigures::passes, 1},
      {"passes completed (%)", &MatchFigures::pass_completion, 1},
      {"ball in their half (% of play on)", &MatchFigures::territory, 1},
      {"possession (% of play on)", &MatchFigures::possession, 1},
      {"kicks a possession", &MatchFigures::kicks_a_possession, 2},
      {"play-on cycles", &MatchFigures::play_on, 0},
      {"passes said (librcsc's pass part)", &MatchFigures::passes_said, 1},
      {"of them, the receiver's touch next (%)", &MatchFigures::said_received, 1},
      {"of them, the other side's touch next (%)", &MatchFigures::said_taken, 1},
      {"kicks in play met by a teammate's (%)", &MatchFigures::mate_kicks, 1},
      {"kicks in play met by an opponent's (%)", &MatchFigures::opponent_kicks, 1},
      {"contests in play (both sides touched the ball in one cycle)", &MatchFigures::contests, 1},
      {"of them, our kick next (%)", &MatchFigures::contests_won, 1},
      {"passes lost in our third (the other side's touch next)", &MatchFigures::lost_own_third, 1},
      {"passes lost in the middle third", &MatchFigures::lost_middle, 1},
      {"passes lost in their third", &MatchFigures::lost_their_third, 1},
      {"fouls called against us", &MatchFigures::fouls, 2},
      {"our players shown a card", &MatchFigures::cards, 2}};
  std::vector<std::vector<MatchFigures>> figs(series.size());
  for (std::size_t s = 0; s < series.size(); ++s)
    for (const MatchSummary& m : series[s]) figs[s].push_back(figures(m, side));
  std::string out = "| figure, a match |";
  for (std::size_t s = 0; s < series.size(); ++s)
    out += " " + brain::printable(names[s], 64) + " (" + std::to_string(series[s].size()) + " matches) |";
  if (series.size() == 2) out += " difference | Welch t, df, p |";
  out += "\n|---|";
  for (std::size_t s = 0; s < series.size() + (series.size() == 2 ? 2 : 0); ++s) out += "---|";
  out += "\n";
  for (const Row& r : kRows) {
    out += std::string("| ") + r.name + " |";
    std::vector<std::vector<double>> values(series.size());
    for (std::size_t s = 0; s < series.size(); ++s) {
      for (const MatchFigures& f : figs[s]) values[s].push_back(f.*r.field);
      const SampleStats st = describe(values[s]);
      out += " " + number(st.mean, r.digits) + " ± " + number(st.standard_error, r.digits) + " (" +
             number(st.min, r.digits) + "-" + number(st.max, r.digits) + ") |";
    }
    if (series.size() == 2) {
      const Welch w = welch(values[1], values[0]);
      out += " " + number(describe(values[1]).mean - describe(values[0]).mean, r.digits) + " | " +
             (w.df > 0 ? number(w.t, 2) + ", " + number(w.df, 1) + ", " + number(w.p, 3) : "- (no spread)") +
             " |";
    }
    out += "\n";
  }
  return out;
}

}  // namespace view
