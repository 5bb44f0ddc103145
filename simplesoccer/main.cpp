// simplesoccer: try the simulator without the GA (demo) and watch replays (watch, html).
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "cli/cli.hpp"
#include "simplesoccer/render.hpp"
#include "simplesoccer/replay.hpp"

namespace ss = simplesoccer;

namespace {

void watch(const std::string& path, double fps) {
  const ss::Replay r = ss::load_replay(path);
  const bool tty = isatty(STDOUT_FILENO) != 0;
  const auto pause = std::chrono::duration<double>(1.0 / fps);
  if (tty) std::cout << "\x1b[2J";
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    if (tty) {  // frames have the same size, so homing the cursor redraws without flicker
      std::cout << "\x1b[H" << ss::render_frame(r, i, true) << std::flush;
      std::this_thread::sleep_for(pause);
    } else {
      std::cout << ss::render_frame(r, i, false) << '\n';
    }
  }
}

void html(const std::string& path, const std::string& out_path) {
  const ss::Replay r = ss::load_replay(path);
  std::ofstream out(out_path);
  out << ss::html_page(r);
  if (!out) throw ss::ReplayError(out_path + ": cannot write the page");
  std::cout << "wrote " << out_path << " (" << r.frames.size() << " frames)\n";
}

void demo(const std::string& config_path, std::uint64_t seed, int west, int east,
          const std::string& replay_path) {
  const ss::Config cfg = config_path.empty() ? ss::default_config() : ss::load_config(config_path);
  const ss::Replay r = ss::play_demo(cfg, west, east, seed);
  ss::save_replay(replay_path, r);
  const ss::Frame& last = r.frames.back();
  std::cout << "ticks " << last.tick << ", west " << last.score[0] << " - " << last.score[1]
            << " east, ended by " << r.end_reason << "; replay written to " << replay_path << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"SimpleSoccer: the embedded grid soccer simulator (thesis chapter 3)"};
  app.require_subcommand(1);
  cli::add_version(app, "simplesoccer");

  std::string replay_path, out_path, config_path;
  double fps = 10.0;
  std::uint64_t seed = 1;
  int west = 1, east = 0;

  auto* w =
      app.add_subcommand("watch", "Animate a replay in the terminal (plain frames when not a terminal)");
  w->add_option("replay", replay_path, "Replay file")->required()->transform(cli::data_file());
  w->add_option("--fps", fps, "Ticks per second")->check(CLI::Range(0.1, 1000.0));

  auto* h = app.add_subcommand("html", "Write a self-contained HTML player for a replay");
  h->add_option("replay", replay_path, "Replay file")->required()->transform(cli::data_file());
  h->add_option("--out", out_path, "Page to write")->required();

  auto* d = app.add_subcommand("demo", "Play one game with scripted ball chasers and write its replay");
  d->add_option("--config", config_path, "SimpleSoccer YAML config (default: the shipped default.yaml)")
      ->transform(cli::data_file());
  d->add_option("--seed", seed, "Random seed")->check(cli::seed())->capture_default_str();
  d->add_option("--west", west, "West team size")->check(CLI::Range(0, ss::kMaxTeamSize));
  d->add_option("--east", east, "East team size")->check(CLI::Range(0, ss::kMaxTeamSize));
  d->add_option("--replay", replay_path, "Replay file to write")->required();

  if (const auto status = cli::parse(app, "simplesoccer", argc, argv)) return *status;
  cli::set_up_logging("simplesoccer", "info");
  try {
    if (w->parsed()) watch(replay_path, fps);
    if (h->parsed()) html(replay_path, out_path);
    if (d->parsed()) demo(config_path, seed, west, east, replay_path);
  } catch (const std::exception& e) {
    std::cerr << "simplesoccer: error: " << e.what() << '\n';
    return cli::kFailure;
  }
  return 0;
}
