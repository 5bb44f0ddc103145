// The run folder's tables and rule files, written and read in one place (the layout is in
// run/evolve.hpp and the README): trial-NN/generations.csv, trials.csv, trial-NN/episodes.csv
// and the best.rules files. Tables are read back by header name, never by column position.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ga/evolution.hpp"
#include "profile/profile.hpp"
#include "robocup/evaluator.hpp"

namespace run_folder {

// "trial-NN", the folder of trial `t` (from 1).
std::string trial_dir(int t);

// A comma-separated table with a header line. Errors name the file, the line and the column.
class Table {
 public:
  static Table read(const std::filesystem::path& path);
  std::size_t rows() const { return cells_.size(); }
  bool has(const std::string& column) const { return columns_.count(column) > 0; }
  const std::string& text(std::size_t row, const std::string& column) const;
  double number(std::size_t row, const std::string& column) const;
  long long integer(std::size_t row, const std::string& column) const;
  std::uint64_t seed(std::size_t row, const std::string& column) const;  // 0 .. 2^64 - 1
  // As number and integer, failing (file:line: column) outside [lo, hi]; NaN is outside.
  double number(std::size_t row, const std::string& column, double lo, double hi) const;
  long long integer(std::size_t row, const std::string& column, long long lo, long long hi) const;
  const std::string& line(std::size_t row) const { return lines_[row]; }  // as it stands in the file
  std::size_t line_number(std::size_t row) const { return numbers_[row]; }

 private:
  [[noreturn]] void fail(std::size_t row, const std::string& column, const std::string& what) const;
  std::string source_;
  std::map<std::string, std::size_t> columns_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<std::string> lines_;
  std::vector<std::size_t> numbers_;  // each row's line in the file
};

// trial-NN/generations.csv: one row per generation.
std::string generations_csv(const std::vector<ga::GenerationStats>& history);
std::vector<ga::GenerationStats> read_generations(const std::filesystem::path& file);

// trials.csv: one row per finished trial.
struct TrialSummary {
  int trial = 0, generations = 0;  // trial from 1
  double best_fitness = 1, best_goals = 0,
         final_average_fitness = 1;  // of the trial's best and last population
};
std::string trials_csv(const std::vector<TrialSummary>& trials);
std::vector<TrialSummary> read_trials(const std::filesystem::path& dir);

// trial-NN/episodes.csv of a RoboCup run: every episode of every generation, enough to play
// any of them again. Rows of `generation` and later (left by an interrupted run) are replaced.
void write_episodes(const std::filesystem::path& file, int generation,
                    const std::vector<std::vector<robocup::EpisodeLog>>& batch);
// Reads an episode log through (if there is one), so that a damaged one stops a resume at once,
// naming the line, instead of after a generation of play.
void check_episodes(const std::filesystem::path& file);

// What a trial's checkpoint belongs to: the trial, and the run folder's settings files
// (config.yaml, membership.yaml, simplesoccer.yaml, server.options) as `settings_record` reads
// them when a run starts. Stored in every checkpoint; a resume compares it with the folder and
// refuses a mismatch, naming it.
std::string settings_record(const std::filesystem::path& dir);
std::string checkpoint_provenance(int trial, const std::string& settings);
// Throws std::runtime_error naming `checkpoint` and the first difference (a copied checkpoint,
// an edited setting). An empty `recorded` (checkpoints before provenance) passes.
void check_provenance(const std::string& recorded, const std::string& current,
                      const std::filesystem::path& checkpoint);

// An exclusive lock on a run folder for as long as the object lives (released by the kernel
// when the process dies), so two trainers never write one folder.
class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// A best.rules file: its provenance and score as comments, the player profile it was evolved
// as, then the rule text.
std::string rules_file(const ga::Individual& best, const std::string& provenance,
                       const profile::Profile& player);

}  // namespace run_folder
