#include "run/view.hpp"

#include <cstdio>
#include <filesystem>

#include "run_folder/files.hpp"
#include "view/match.hpp"
#include "view/page.hpp"

namespace run {

namespace fsys = std::filesystem;

int view_game(const ViewOptions& o) {
  const view::GameLog log = view::load_rcg(o.game);
  if (o.summary) {
    const std::string rcl = view::text_log_beside(o.game);  // GAME.rcl, or GAME.rcl.gz
    std::vector<view::RefereeRecord> calls;
    if (!rcl.empty()) calls = view::load_rcl_referee(rcl);
    std::fputs(view::summary_text(view::summarise(log, rcl.empty() ? nullptr : &calls)).c_str(), stdout);
  }
  if (o.out.empty()) return 0;
  std::string cycles = o.cycles;
  if (cycles.empty() && fsys::exists(fsys::path(o.game).parent_path() / "cycles.csv"))
    cycles = (fsys::path(o.game).parent_path() / "cycles.csv").string();
  const std::vector<view::PlayerCycle> rows =
      cycles.empty() ? std::vector<view::PlayerCycle>{} : view::load_cycles(cycles);
  run_folder::write_atomically(o.out, view::game_page(log, rows, fsys::path(o.game).filename().string()));
  std::printf("%s: %zu shows%s\n", o.out.c_str(), log.shows.size(),
              cycles.empty() ? "" : (", our player's log from " + cycles).c_str());
  return 0;
}

void write_game_page(const std::string& dir, const std::string& title) {
  const fsys::path d(dir);
  run_folder::write_atomically(d / "game.html", view::game_page(view::load_rcg((d / "game.rcg").string()),
                                                                view::load_cycles(d / "cycles.csv"), title));
}

}  // namespace run
