#include "run/view.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "run_folder/files.hpp"
#include "view/match.hpp"
#include "view/page.hpp"
#include "view/passes.hpp"
#include "view/series.hpp"

namespace run {

namespace fsys = std::filesystem;

namespace {
std::string cycles_of(const ViewOptions& o) {
  if (!o.cycles.empty()) return o.cycles;
  const fsys::path beside = fsys::path(o.game).parent_path() / "cycles.csv";
  return fsys::exists(beside) ? beside.string() : std::string();
}
}  // namespace

std::string out_overwrites_input(const ViewOptions& o) {
  if (o.out.empty() || !fsys::exists(o.out)) return {};
  const std::pair<std::string, const char*> inputs[] = {{o.game, "the game log"},
                                                        {cycles_of(o), "the per-cycle log"},
                                                        {view::text_log_beside(o.game), "the text log"}};
  for (const auto& [file, what] : inputs) {
    std::error_code ec;
    if (!file.empty() && fsys::equivalent(o.out, file, ec))
      return "--out " + o.out + " is " + what + " this command reads; name another page";
  }
  return {};
}

int view_game(const ViewOptions& o) {
  const view::GameLog log = view::load_rcg(o.game);
  const std::string rcl = view::text_log_beside(o.game);  // GAME.rcl, or GAME.rcl.gz
  if (o.passes && rcl.empty())
    throw std::invalid_argument(o.game + ": no text log (.rcl) beside it, where the passes said are");
  const std::string text =
      (o.summary || o.passes) && !rcl.empty() ? view::read_log_text(rcl, "text log") : "";
  if (o.summary) {
    const std::vector<view::RefereeRecord> calls =
        rcl.empty() ? std::vector<view::RefereeRecord>{} : view::parse_rcl_referee(text, rcl);
    std::fputs(view::summary_text(view::summarise(log, rcl.empty() ? nullptr : &calls)).c_str(), stdout);
  }
  if (o.passes) std::fputs(view::passes_text(log, view::audit_passes(log, text, rcl)).c_str(), stdout);
  if (o.out.empty()) return 0;
  if (const std::string why = out_overwrites_input(o); !why.empty()) throw std::invalid_argument(why);
  const std::string cycles = cycles_of(o);
  const std::vector<view::PlayerCycle> rows =
      cycles.empty() ? std::vector<view::PlayerCycle>{} : view::load_cycles(cycles);
  run_folder::write_atomically(o.out, view::game_page(log, rows, fsys::path(o.game).filename().string()));
  std::printf("%s: %zu shows%s\n", o.out.c_str(), log.shows.size(),
              cycles.empty() ? "" : (", our player's log from " + cycles).c_str());
  return 0;
}

int matches(const MatchesOptions& o) {
  std::vector<std::vector<view::MatchSummary>> series;
  std::vector<std::string> names;
  for (const std::string& dir : o.series) {
    series.push_back(view::load_series(dir));
    names.push_back(fsys::path(dir).lexically_normal().filename().string());
    if (names.back().empty()) names.back() = dir;
  }
  const std::string table = view::series_table(series, names, o.side);
  std::fputs(table.c_str(), stdout);
  if (!o.out.empty()) {
    std::string page = "# " + std::string(o.side == 'l' ? "The left" : "The right") + " team's figures\n\n";
    page += "Each figure is the mean a match, ± its standard error, and its range";
    if (series.size() == 2) page += "; the Welch test is of the second series against the first";
    page += ".\n\n" + table;
    run_folder::write_atomically(o.out, page);
  }
  return 0;
}

void write_game_page(const std::string& dir, const std::string& title) {
  const fsys::path d(dir);
  run_folder::write_atomically(d / "game.html", view::game_page(view::load_rcg((d / "game.rcg").string()),
                                                                view::load_cycles(d / "cycles.csv"), title));
}

}  // namespace run
