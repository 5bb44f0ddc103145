#include "run/evolve.hpp"

#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>

#include "brain/config_reader.hpp"
#include "brain/text_io.hpp"
#include "cli/progress.hpp"
#include "distributed/farm.hpp"
#include "experiment/experiment.hpp"
#include "ga/random.hpp"
#include "plot/plot.hpp"
#include "rcss/interrupt.hpp"
#include "robocup/evaluator.hpp"
#include "run_folder/files.hpp"
#include "run_folder/run_folder.hpp"
#include "run_folder/seeding.hpp"

namespace run {
namespace {

namespace fsys = std::filesystem;
using Clock = std::chrono::steady_clock;

// How often a trial's checkpoint is written, besides after its first and last generations and when
// stopping. A 500-rule-set SimpleSoccer generation takes milliseconds, and writing its half-megabyte
// checkpoint (formatted, synced and renamed, while the other threads wait) took about a third of a
// thesis-scale run's wall time; a killed run now loses at most this much work. RoboCup runs, whose
// episodes.csv grows every generation, still save every generation.
constexpr auto kCheckpointInterval = std::chrono::seconds(10);

using brain::format_number;
using experiment::Experiment;
using plot::Chart;
using plot::Series;
using run_folder::trial_dir;
using run_folder::write_atomically;

// Passes batches on and keeps the episodes of the first one since `start()`: a generation's
// population. Its leaders' further evaluations (GaConfig::leaders) come after and are not logged.
class PopulationEpisodes : public ga::Evaluator {
 public:
  explicit PopulationEpisodes(ga::Evaluator& inner) : inner_(inner) {}
  void start() { kept_.reset(); }
  void evaluate(std::span<const ga::Candidate> batch, std::span<ga::Evaluation> out) override {
    inner_.evaluate(batch, out);
    if (const auto* e = distributed::episodes(inner_); e && !kept_) kept_ = *e;
  }
  std::string report() const override { return inner_.report(); }
  const std::vector<std::vector<robocup::EpisodeLog>>* episodes() const { return kept_ ? &*kept_ : nullptr; }

 private:
  ga::Evaluator& inner_;
  std::optional<std::vector<std::vector<robocup::EpisodeLog>>> kept_;
};

// Progress: a line rewritten in place on a terminal, plain log lines otherwise.
class Progress {
 public:
  Progress(int trials, int generations) : trials_(trials), generations_(generations), tty_(::isatty(2)) {}
  void generation(int trial, const ga::GenerationStats& s, int evaluations, double seconds,
                  int done_generations, const std::string& report) {
    total_evaluations_ += evaluations;
    total_seconds_ += seconds;
    const double rate = total_seconds_ > 0 ? total_evaluations_ / total_seconds_ : 0;
    const double per_generation = done_generations > 0 ? total_seconds_ / done_generations : 0;
    const int left = trials_ * generations_ - (((trial - 1) * generations_) + s.generation + 1);
    char line[400];
    std::snprintf(
        line, sizeof line,
        "%s%strial %d/%d  generation %d/%d  best %.4f  average %.4f  %.0f evaluations/s  ETA %s%s%s",
        label_.c_str(), label_.empty() ? "" : "  ", trial, trials_, s.generation + 1, generations_,
        s.best_fitness, s.average_fitness, rate, cli::Progress::clock(per_generation * left).c_str(),
        report.empty() ? "" : "  ", report.c_str());
    if (tty_)
      std::fprintf(stderr, "\r%-110.110s", line);
    else
      spdlog::info("{}", line);
  }
  void set_label(std::string label) { label_ = std::move(label); }
  void message(const std::string& m) {
    if (tty_) std::fprintf(stderr, "\r%-110s\r", "");
    spdlog::info("{}", m);
  }

 private:
  std::string label_;
  int trials_, generations_;
  bool tty_;
  double total_evaluations_ = 0, total_seconds_ = 0;
};

struct TrialResult {
  ga::Individual best;
  std::vector<ga::GenerationStats> history;
  int generations = 0;
};

class Run {
 public:
  Run(const Experiment& e, fsys::path dir, int threads, rcss::Isolation isolation, int stop_after,
      std::vector<ga::Chromosome> seeds)
      : e_(e),
        dir_(std::move(dir)),
        stop_after_(stop_after),
        seeds_(std::move(seeds)),
        settings_(run_folder::settings_record(dir_)),
        progress_(e.trials, e.ga.generations) {
    evaluator_ = distributed::evaluator(e, threads, isolation);
  }

  // False when stopped early by stop_after.
  bool run_trial(int t, TrialResult& result) {
    const fsys::path tdir = dir_ / trial_dir(t);
    fsys::create_directories(tdir);
    const fsys::path checkpoint = tdir / "checkpoint.txt";
    ga::Evolution evo =
        fsys::exists(checkpoint)
            ? load(checkpoint, t)
            : ga::Evolution(e_.ga, e_.skills, ga::mix_seed(e_.seed, static_cast<std::uint64_t>(t)), seeds_);
    if (fsys::exists(checkpoint)) check_best(evo, checkpoint);
    if (fsys::exists(checkpoint) && !evo.finished()) evo.breed();
    if (distributed::episodes(*evaluator_))  // before any episode is played
      run_folder::check_episodes(tdir / "episodes.csv");
    std::optional<Clock::time_point> saved;  // this process's last checkpoint of the trial
    std::optional<ga::Evolution> unsaved;    // the last finished generation, when not saved yet
    PopulationEpisodes population(*evaluator_);
    while (!evo.finished()) {
      const auto start = Clock::now();
      population.start();
      try {
        evo.evaluate(population);
      } catch (const robocup::Interrupted&) {  // a signal during play: keep the last finished generation
        if (unsaved) save(tdir, t, *unsaved);
        throw;
      }
      const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
      if (const auto* episodes = population.episodes())
        run_folder::write_episodes(tdir / "episodes.csv", evo.generation(), *episodes);
      ++generations_run_;
      const bool interrupted = rcss::stop_requested();  // read once: a signal may come at any time
      const bool stopping = (stop_after_ > 0 && generations_run_ >= stop_after_) || interrupted;
      if (rcss::take_save_request() && !save_every_generation_) {  // mpirun may be ending the job
        save_every_generation_ = true;
        progress_.message(
            "SIGCONT, which mpirun sends before it ends a job: saving every generation from "
            "generation " +
            std::to_string(evo.generation() + 1) + " of " + trial_dir(t) +
            " on; if the job ends, continue it with --resume " + dir_.string());
      }
      // episodes.csv has this generation's rows already: its checkpoint must not lag behind
      const bool due = !saved || evo.finished() || stopping || distributed::episodes(*evaluator_) ||
                       save_every_generation_ || Clock::now() - *saved >= kCheckpointInterval;
      if (due) {
        save(tdir, t, evo);
        saved = Clock::now();
        unsaved.reset();
      } else {
        unsaved = evo;
      }
      progress_.generation(t, evo.history().back(), e_.ga.population, seconds, generations_run_,
                           evaluator_->report());
      snapshot(tdir, t, evo);
      if (interrupted && !evo.finished()) throw robocup::Interrupted("interrupted");
      if (stopping && !evo.finished()) return false;
      if (!evo.finished()) evo.breed();
    }
    result.best = evo.best();
    result.history = evo.history();
    result.generations = evo.generation() + 1;
    write_atomically(tdir / "best.rules",
                     run_folder::rules_file(result.best,
                                            "best of " + trial_dir(t) + " of experiment " + e_.name +
                                                ", seed " + std::to_string(e_.seed),
                                            experiment::player_profile(e_)));
    return true;
  }

  // A forged checkpoint can pass every range check, so the stored best is evaluated again (one
  // evaluation) and must score what it claims. rcssserver's noise has no seed: a RoboCup best
  // cannot be repeated, and is checked on its ranges alone.
  void check_best(const ga::Evolution& evo, const fsys::path& checkpoint) const {
    if (!evo.best_seed() || e_.environment != brain::Environment::SimpleSoccer) return;
    // a leader's best is the mean of its evaluations (GaConfig::leaders)
    const int n = evo.config().judges_leaders() ? evo.config().leader_evaluations : 1;
    std::vector<ga::Candidate> batch;
    for (int k = 0; k < n; ++k)
      batch.push_back(
          {&evo.best().chromosome, k == 0 ? *evo.best_seed() : ga::leader_seed(*evo.best_seed(), k)});
    std::vector<ga::Evaluation> each(batch.size());
    evaluator_->evaluate(batch, each);
    const ga::Evaluation again = ga::mean_evaluation(each);
    const ga::Evaluation& claimed = evo.best().evaluation;
    if (again.fitness != claimed.fitness || again.valid != claimed.valid || again.goals != claimed.goals ||
        again.kicks != claimed.kicks || again.ticks != claimed.ticks ||
        again.min_ball_goal_distance != claimed.min_ball_goal_distance)
      throw std::runtime_error(checkpoint.string() +
                               ": its best rule set, evaluated again with its seed, scores fitness " +
                               format_number(again.fitness, 6) + " and " + format_number(again.goals, 3) +
                               " goals, not the fitness " + format_number(claimed.fitness, 6) + " and " +
                               format_number(claimed.goals, 3) +
                               " goals it claims: the checkpoint was edited, or written by a trainer whose "
                               "SimpleSoccer plays differently");
  }

  // The resume point: the GA state and its history, as of the generation just evaluated.
  void save(const fsys::path& tdir, int t, const ga::Evolution& evo) const {
    std::ostringstream cp;
    evo.save(cp, run_folder::checkpoint_provenance(t, settings_));
    write_atomically(tdir / "checkpoint.txt", cp.str());
    write_atomically(tdir / "generations.csv", run_folder::generations_csv(evo.history()));
  }

  // The population's fitness ring graph (thesis 7.6.1) at the generations asked for.
  void snapshot(const fsys::path& tdir, int t, const ga::Evolution& evo) const {
    const int g = evo.generation() + 1;
    if (std::find(e_.snapshots.begin(), e_.snapshots.end(), g) == e_.snapshots.end()) return;
    std::vector<double> fitness;
    for (const auto& i : evo.population()) fitness.push_back(i.evaluation.fitness);
    char name[40];
    std::snprintf(name, sizeof name, "ring-%04d.svg", g);
    write_atomically(
        tdir / name,
        plot::to_svg(plot::fitness_ring(
            e_.name + ", " + trial_dir(t) + ", generation " + std::to_string(g), fitness,
            ga::mix_seed(e_.seed, static_cast<std::uint64_t>(t), static_cast<std::uint64_t>(g)))));
  }
  Progress& progress() { return progress_; }

 private:
  ga::Evolution load(const fsys::path& checkpoint, int t) {
    std::istringstream in(brain::read_text_file(checkpoint, "checkpoint"));
    return ga::Evolution::load(in, e_.ga, e_.skills, checkpoint.string(), [&](const std::string& recorded) {
      run_folder::check_provenance(recorded, run_folder::checkpoint_provenance(t, settings_), checkpoint);
    });
  }

  const Experiment& e_;
  fsys::path dir_;
  std::unique_ptr<ga::Evaluator> evaluator_;
  int stop_after_;
  std::vector<ga::Chromosome> seeds_;
  std::string settings_;  // the run's settings files as the run started: every checkpoint records them
  bool save_every_generation_ = false;  // after a SIGCONT under mpirun
  int generations_run_ = 0;
  Progress progress_;
};

// The mean over trials, generation by generation (trials that stopped early drop out).
Series mean_of(const std::vector<Series>& trials) {
  std::vector<std::pair<double, int>> sums;
  for (const Series& s : trials)
    for (std::size_t g = 0; g < s.points.size(); ++g) {
      if (sums.size() <= g) sums.resize(g + 1);
      sums[g].first += s.points[g].second;
      ++sums[g].second;
    }
  Series mean{"mean of trials", {}, "#000000", 2.5};
  for (std::size_t g = 0; g < sums.size(); ++g)
    mean.points.emplace_back(static_cast<double>(g), sums[g].first / sums[g].second);
  return mean;
}

void write_plots(const fsys::path& dir, const Experiment& e, const std::vector<TrialResult>& trials) {
  Chart average{"Average fitness per generation (" + e.name + ")",
                "generation",
                "population average fitness",
                0,
                1,
                {}};
  Chart best{"Best fitness per generation (" + e.name + ")", "generation", "best fitness", 0, 1, {}};
  Chart goals{"Players scoring goals, all trials (" + e.name + ")", "generation", "players", 0, 1, {}};
  std::array<std::vector<std::pair<double, double>>, 5> bins;
  for (std::size_t t = 0; t < trials.size(); ++t) {
    Series a{trials.size() <= 10 ? trial_dir(static_cast<int>(t + 1)) : "", {}, plot::colour(t), 1.0};
    Series b = a;
    for (const auto& h : trials[t].history) {
      a.points.emplace_back(h.generation, h.average_fitness);
      b.points.emplace_back(h.generation, h.best_fitness);
      for (std::size_t k = 0; k < 5; ++k) {
        if (bins[k].size() <= static_cast<std::size_t>(h.generation))
          bins[k].resize(static_cast<std::size_t>(h.generation) + 1, {h.generation, 0});
        int players = h.goal_histogram[k + 1];
        if (k == 4)  // the last bin of the plot is "more than 4"
          for (std::size_t more = 6; more < h.goal_histogram.size(); ++more)
            players += h.goal_histogram[more];
        bins[k][static_cast<std::size_t>(h.generation)].second += players;
      }
    }
    average.series.push_back(std::move(a));
    best.series.push_back(std::move(b));
  }
  for (Chart* chart : {&average, &best}) chart->series.push_back(mean_of(chart->series));
  static const char* names[] = {"1 goal", "2 goals", "3 goals", "4 goals", "more than 4"};
  double top = 1;
  for (std::size_t k = 0; k < 5; ++k) {
    for (const auto& [x, y] : bins[k]) top = std::max(top, y);
    goals.series.push_back({names[k], bins[k], plot::colour(k), 2.0});
  }
  goals.y_max = top * 1.05;
  write_atomically(dir / "average.svg", plot::to_svg(average));
  write_atomically(dir / "best.svg", plot::to_svg(best));
  write_atomically(dir / "goals.svg", plot::to_svg(goals));
}

void write_summary(const fsys::path& dir, const Experiment& e, const std::vector<TrialResult>& trials) {
  std::vector<run_folder::TrialSummary> rows;
  std::size_t overall = 0;
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const TrialResult& r = trials[t];
    rows.push_back({static_cast<int>(t + 1), r.generations, r.best.evaluation.fitness,
                    r.best.evaluation.goals, r.history.back().average_fitness});
    if (r.best.evaluation.fitness < trials[overall].best.evaluation.fitness) overall = t;
  }
  write_atomically(dir / "trials.csv", run_folder::trials_csv(rows));
  write_atomically(dir / "best.rules",
                   run_folder::rules_file(trials[overall].best,
                                          "best of all trials of experiment " + e.name + " (" +
                                              trial_dir(static_cast<int>(overall + 1)) + "), seed " +
                                              std::to_string(e.seed),
                                          experiment::player_profile(e)));
}

}  // namespace

int evolve(const EvolveOptions& o) {
  fsys::path dir;
  Experiment e;
  std::optional<run_folder::FolderLock> lock;  // held until the run ends
  std::string isolation;                       // RoboCup: what isolate_servers did
  if (!o.resume.empty()) {
    dir = o.resume;
    if (!fsys::exists(dir / "config.yaml"))
      throw std::runtime_error(dir.string() + ": not a run folder (no config.yaml)");
    lock.emplace(dir);
    run_folder::refuse_links(dir);
    run_folder::remove_unfinished_writes(dir);  // of a trainer killed while it saved
    e = experiment::load_experiment((dir / "config.yaml").string());
    if (e.environment == brain::Environment::RoboCup)
      distributed::isolate_servers(o.isolation);  // before any thread
  } else {
    e = experiment::load_experiment(o.config);
    if (o.environment) experiment::set_environment(e, *o.environment);
    if (o.trials) e.trials = *o.trials;
    if (o.generations) e.ga.generations = *o.generations;
    if (o.seed) e.seed = *o.seed;
    // Before any thread, and before the folder is made (a refusal leaves nothing behind).
    if (e.environment == brain::Environment::RoboCup) isolation = distributed::isolate_servers(o.isolation);
    dir = o.out.empty() ? run_folder::timestamped_folder(e.name) : fsys::path(o.out);
    if (fsys::exists(dir / "config.yaml"))
      throw std::runtime_error(dir.string() + ": already holds a run; use --resume to continue it");
    fsys::create_directories(dir);
    lock.emplace(dir);
    if (fsys::exists(dir / "config.yaml"))  // another trainer got here first
      throw std::runtime_error(dir.string() + ": already holds a run; use --resume to continue it");
    write_atomically(dir / "membership.yaml", e.membership_text);
    write_atomically(dir / "simplesoccer.yaml", e.simulator_text);
    if (e.environment == brain::Environment::RoboCup) {
      const std::string binary = rcss::server_binary(e.robocup.server);
      write_atomically(dir / "server.options", e.robocup.options_text);
      YAML::Emitter server;  // quoted where the binary's path needs it
      server << YAML::BeginMap << YAML::Key << "binary" << YAML::Value << binary << YAML::Key << "version"
             << YAML::Value << rcss::server_version(binary) << YAML::Key << "isolation" << YAML::Value
             << isolation << YAML::EndMap;
      write_atomically(dir / "rcssserver.txt", brain::emitted_text(server));
    }
    if (!o.seed_from.empty()) {
      const auto files = run_folder::seed_files(o.seed_from);
      const profile::Profile player = experiment::player_profile(e);
      std::vector<std::string> warnings;
      const auto seeds = run_folder::unique_seeds(files, player, e.environment, o.seed_count, warnings);
      for (const std::string& w : warnings) spdlog::warn("{}", w);
      run_folder::record_seeds(dir, files, seeds, player);
      if (o.copies > 0) e.seed_copies = o.copies;  // else the experiment's seeding.copies
    }
    write_atomically(dir / "config.yaml", experiment::to_yaml(e, "membership.yaml", "simplesoccer.yaml"));
  }
  // Ctrl-C or SIGTERM stops the run with a resume hint and its last finished generation saved
  // (RoboCup runs stop their servers too; mpirun ends MPI runs so).
  rcss::catch_interrupts();
  if (distributed::job_size() > 1) rcss::catch_continue();
  Run run(e, dir, o.threads, o.isolation, o.stop_after,
          run_folder::seed_population(run_folder::recorded_seeds(dir, experiment::player_profile(e)),
                                      e.seed_copies));
  // The resume hint comes first too: a job that mpirun ends may lose its last words.
  run.progress().set_label(o.label);
  run.progress().message("run folder: " + dir.string() + " (if stopped, continue it with --resume " +
                         dir.string() + ")");
  std::vector<TrialResult> results;
  for (int t = 1; t <= e.trials; ++t) {
    TrialResult r;
    try {
      if (!run.run_trial(t, r)) {
        run.progress().message("stopped after " + std::to_string(o.stop_after) +
                               " generations; resume with --resume " + dir.string());
        return 0;
      }
    } catch (const robocup::Interrupted& stop) {
      run.progress().message(std::string(stop.what()) +
                             "; the last finished generation is kept; resume with --resume " + dir.string());
      return 130;
    }
    results.push_back(std::move(r));
  }
  write_summary(dir, e, results);
  write_plots(dir, e, results);
  double best = 1;
  for (const auto& r : results) best = std::min(best, r.best.evaluation.fitness);
  run.progress().message("done: best fitness " + format_number(best, 6) + "; best rule set in " +
                         (dir / "best.rules").string());
  return 0;
}

}  // namespace run
