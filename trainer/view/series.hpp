// A series of full matches (the folders tools/matches writes: DIR/1, DIR/2, ...), told from one
// side's view, and two series compared: the mean, standard error and range of each figure, and
// Welch's t-test of the difference (trainer matches). One match's goals vary by 1.6-2.6, so a
// change of half a goal needs well over 100 matches a side: screen on 40, confirm on 80.
#pragma once

#include <string>
#include <vector>

#include "view/match.hpp"

namespace view {

// The figures of one match for `side` ('l' or 'r'), those a team is judged by.
struct MatchFigures {
  double goals_for = 0, goals_against = 0, shots_for = 0, shots_against = 0;
  double passes = 0, pass_completion = 0;  // passes in play a match, and the share completed (%)
  double territory = 0;                    // play-on cycles with the ball in the other half (%)
  double possession = 0;                   // play-on cycles after this side's kick (%)
  double kicks_a_possession = 0;           // this side's kicks over its possessions
  double play_on = 0;                      // play-on cycles
  double passes_said = 0, said_received = 0, said_taken = 0;  // said passes, and who played next (%)
  double mate_kicks = 0, opponent_kicks = 0;  // kicks in play met by a teammate's or opponent's (%)
  double contests = 0, contests_won = 0;  // contests in play, and the share with this side's kick next (%)
  // passes in play from this side's own third, the middle and the other side's third that the
  // other side played next (a match: a share would be undefined where a match has none)
  double lost_own_third = 0, lost_middle = 0, lost_their_third = 0;
  double fouls = 0, cards = 0;  // fouls called against this side, and its players shown a card
};
MatchFigures figures(const MatchSummary& m, char side);

// Every match folder of `dir` (its subfolders with a game log, .rcg or .rcg.gz, and the text
// log beside it), in the order of their names' numbers; throws naming the folder when there is
// none, or a log that does not read.
std::vector<MatchSummary> load_series(const std::string& dir);

struct SampleStats {
  int n = 0;
  double mean = 0, standard_error = 0, min = 0, max = 0;
};
SampleStats describe(const std::vector<double>& x);

// Welch's unequal-variance t-test of mean(a) - mean(b): t, the Welch-Satterthwaite degrees of
// freedom and the two-sided p-value (1 when either sample has fewer than 2 values or both have
// no spread).
struct Welch {
  double t = 0, df = 0, p = 1;
};
Welch welch(const std::vector<double>& a, const std::vector<double>& b);

// A Markdown table of the figures of each series (named by `names`), with the Welch test
// against the first series when there are two.
std::string series_table(const std::vector<std::vector<MatchSummary>>& series,
                         const std::vector<std::string>& names, char side);

}  // namespace view
