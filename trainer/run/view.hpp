// `trainer view GAME.rcg [--cycles cycles.csv] --out PAGE.html`: a self-contained page that plays
// back an rcssserver game log in the browser (view/page.hpp), with our player's per-cycle log
// when one is given or lies beside the game log. `--summary` prints what happened in the match.
#pragma once

#include <string>
#include <vector>

namespace run {

struct ViewOptions {
  std::string game;      // .rcg
  std::string cycles;    // cycles.csv; empty: the one beside the game log, if any
  std::string out;       // the page; empty: none
  bool summary = false;  // print the match summary (view/match.hpp)
  bool passes = false;   // print the passes said against what the ball did (view/passes.hpp)
};

int view_game(const ViewOptions& options);

// Empty, or why `--out` may not be written: it is one of the files the command reads (the game
// log, the per-cycle log, the text log beside the game log), which the page would overwrite.
std::string out_overwrites_input(const ViewOptions& options);

// `trainer matches DIR [DIR2] [--side l|r] [--out FILE.md]`: the figures of a series of full
// matches (tools/matches's folders), or of two series with Welch's test (view/series.hpp),
// printed and, with --out, written as Markdown.
struct MatchesOptions {
  std::vector<std::string> series;  // one or two folders of matches
  char side = 'l';                  // whose figures: the left team's (tools/matches: ours)
  std::string out;
};
int matches(const MatchesOptions& options);

// The page of a game folder of `trainer play --log-dir` (game.rcg, cycles.csv), as game.html.
void write_game_page(const std::string& dir, const std::string& title);

}  // namespace run
