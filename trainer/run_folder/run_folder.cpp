#include "run_folder/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "brain/rule_text.hpp"
#include "brain/text_io.hpp"
#include "profile/rule_file.hpp"
#include "run_folder/files.hpp"

namespace run_folder {
namespace {

namespace fsys = std::filesystem;
using brain::format_number;

constexpr const char* kEpisodeHeader =
    "generation,individual,seed,fitness,goals,kicks,cycles,end,start_x,start_y,shots,closest\n";

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string generation_row(const ga::GenerationStats& s) {
  std::string r = std::to_string(s.generation) + "," + format_number(s.average_fitness, 10) + "," +
                  format_number(s.best_fitness, 10);
  for (int g : s.goal_histogram) r += "," + std::to_string(g);
  r += "," + format_number(s.average_length, 6) + "," + format_number(s.average_rules, 6) + "," +
       format_number(s.average_valid_rules, 6) + "," + std::to_string(s.premise_pool) + "," +
       std::to_string(s.consequent_pool) + "," + std::to_string(s.invalid) + "\n";
  return r;
}

// The goal-histogram columns: goals_0 .. goals_8, goals_more_than_8.
std::string goal_column(std::size_t k) {
  return k + 1 < ga::GenerationStats{}.goal_histogram.size() ? "goals_" + std::to_string(k)
                                                             : "goals_more_than_8";
}

}  // namespace

std::string trial_dir(int t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "trial-%02d", t);
  return buf;
}

Table Table::read(const fsys::path& path) {
  Table t;
  t.source_ = path.string();
  std::istringstream in(brain::read_text_file(path, "table"));
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(t.source_ + ": empty, no header line");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split(line);
  for (std::size_t c = 0; c < header.size(); ++c) t.columns_[header[c]] = c;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    t.cells_.push_back(split(line));
    t.lines_.push_back(line);
    t.numbers_.push_back(number);
    if (t.cells_.back().size() != header.size())
      throw std::runtime_error(t.source_ + ":" + std::to_string(number) + ": " +
                               std::to_string(t.cells_.back().size()) + " cells, the header has " +
                               std::to_string(header.size()));
  }
  return t;
}

void Table::fail(std::size_t row, const std::string& column, const std::string& what) const {
  throw std::runtime_error(source_ + ":" + std::to_string(numbers_.at(row)) + ": column '" + column +
                           "': " + what);
}

const std::string& Table::text(std::size_t row, const std::string& column) const {
  const auto c = columns_.find(column);
  if (c == columns_.end()) fail(row, column, "no such column");
  return cells_.at(row)[c->second];
}

double Table::number(std::size_t row, const std::string& column) const {
  const std::string& s = text(row, column);
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  fail(row, column, "not a number: '" + s + "'");
}

long long Table::integer(std::size_t row, const std::string& column) const {
  const std::string& s = text(row, column);
  long long v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) fail(row, column, "not an integer: '" + s + "'");
  return v;
}

double Table::number(std::size_t row, const std::string& column, double lo, double hi) const {
  const double v = number(row, column);
  if (!(v >= lo && v <= hi))
    fail(row, column,
         text(row, column) + " is outside " + format_number(lo, 6) + " to " + format_number(hi, 6));
  return v;
}

long long Table::integer(std::size_t row, const std::string& column, long long lo, long long hi) const {
  const long long v = integer(row, column);
  if (v < lo || v > hi)
    fail(row, column, text(row, column) + " is outside " + std::to_string(lo) + " to " + std::to_string(hi));
  return v;
}

std::uint64_t Table::seed(std::size_t row, const std::string& column) const {
  const std::string& s = text(row, column);
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) fail(row, column, "not a seed: '" + s + "'");
  return v;
}

std::string generations_csv(const std::vector<ga::GenerationStats>& history) {
  std::string s = "generation,average_fitness,best_fitness";
  for (std::size_t k = 0; k < ga::GenerationStats{}.goal_histogram.size(); ++k) s += "," + goal_column(k);
  s += ",average_length,average_rules,average_valid_rules,premise_pool,consequent_pool,invalid\n";
  for (const auto& h : history) s += generation_row(h);
  return s;
}

std::vector<ga::GenerationStats> read_generations(const fsys::path& file) {
  const Table t = Table::read(file);
  if (t.rows() == 0) throw std::runtime_error(file.string() + ": no generation (only a header)");
  // Counts fit an int; fitness is minimised in (0, 1]; generations run 0, 1, 2, ... in order.
  constexpr long long kCount = std::numeric_limits<int>::max();
  constexpr double kSize = 1e9, kLeastFitness = std::numeric_limits<double>::min();
  std::vector<ga::GenerationStats> out(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    ga::GenerationStats& s = out[r];
    const auto g = static_cast<long long>(r);
    s.generation = static_cast<int>(t.integer(r, "generation", g, g));
    s.average_fitness = t.number(r, "average_fitness", kLeastFitness, 1);
    s.best_fitness = t.number(r, "best_fitness", kLeastFitness, 1);
    for (std::size_t k = 0; k < s.goal_histogram.size(); ++k)
      s.goal_histogram[k] = static_cast<int>(t.integer(r, goal_column(k), 0, kCount));
    s.average_length = t.number(r, "average_length", 0, kSize);
    s.average_rules = t.number(r, "average_rules", 0, kSize);
    s.average_valid_rules = t.number(r, "average_valid_rules", 0, kSize);
    s.premise_pool = static_cast<int>(t.integer(r, "premise_pool", 0, kCount));
    s.consequent_pool = static_cast<int>(t.integer(r, "consequent_pool", 0, kCount));
    s.invalid = static_cast<int>(t.integer(r, "invalid", 0, kCount));
  }
  return out;
}

std::string trials_csv(const std::vector<TrialSummary>& trials) {
  std::string csv = "trial,generations,best_fitness,best_goals,final_average_fitness\n";
  for (const TrialSummary& t : trials)
    csv += std::to_string(t.trial) + "," + std::to_string(t.generations) + "," +
           format_number(t.best_fitness, 10) + "," + format_number(t.best_goals, 6) + "," +
           format_number(t.final_average_fitness, 10) + "\n";
  return csv;
}

std::vector<TrialSummary> read_trials(const fsys::path& dir) {
  const Table t = Table::read(dir / "trials.csv");
  std::vector<TrialSummary> out(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r)
    out[r] = {static_cast<int>(t.integer(r, "trial")), static_cast<int>(t.integer(r, "generations")),
              t.number(r, "best_fitness"), t.number(r, "best_goals"), t.number(r, "final_average_fitness")};
  return out;
}

void write_episodes(const fsys::path& file, int generation,
                    const std::vector<std::vector<robocup::EpisodeLog>>& batch) {
  std::string rows = kEpisodeHeader;
  if (fsys::exists(file)) {
    const Table kept = Table::read(file);
    // a file of 1.0.0 lacks the last two columns: they stay empty in its rows
    const std::string missing = kept.has("closest") ? "" : ",,";
    for (std::size_t r = 0; r < kept.rows(); ++r)
      if (kept.integer(r, "generation") < generation) rows += kept.line(r) + missing + "\n";
  }
  for (std::size_t i = 0; i < batch.size(); ++i)
    for (const robocup::EpisodeLog& l : batch[i])
      rows += std::to_string(generation) + "," + std::to_string(i) + "," + std::to_string(l.seed) + "," +
              format_number(l.fitness, 10) + "," + std::to_string(l.result.goals) + "," +
              std::to_string(l.result.kicks) + "," + std::to_string(l.result.cycles) + "," +
              std::string(robocup::word(l.result.end)) + "," + format_number(l.result.start_x, 6) + "," +
              format_number(l.result.start_y, 6) + "," + std::to_string(l.result.shots) + "," +
              format_number(l.result.closest_to_goal, 6) + "\n";
  write_atomically(file, rows);
}

std::string settings_record(const fsys::path& dir) {
  std::string p;
  for (const char* name : {"config.yaml", "membership.yaml", "simplesoccer.yaml", "server.options"}) {
    if (!fsys::exists(dir / name)) continue;
    std::istringstream in(brain::read_text_file(dir / name, "run settings file"));
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    p += "file " + std::string(name) + " " + std::to_string(lines.size()) + "\n";
    for (const std::string& l : lines) p += "| " + l + "\n";
  }
  return p;
}

std::string checkpoint_provenance(int trial, const std::string& settings) {
  return "trial " + std::to_string(trial) + "\n" + settings;
}

namespace {

// A provenance text split into its trial line and, per settings file, its lines.
struct Provenance {
  std::string trial;
  std::map<std::string, std::vector<std::string>> files;
};

Provenance split_provenance(const std::string& text) {
  Provenance p;
  std::istringstream in(text);
  std::getline(in, p.trial);
  std::vector<std::string>* file = nullptr;
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("file ", 0) == 0)
      file = &p.files[l.substr(5, l.rfind(' ') - 5)];
    else if (file && l.rfind("| ", 0) == 0)
      file->push_back(l.substr(2));
  }
  return p;
}

}  // namespace

void check_provenance(const std::string& recorded, const std::string& current, const fsys::path& checkpoint) {
  if (recorded.empty() || recorded == current) return;
  const Provenance was = split_provenance(recorded), is = split_provenance(current);
  const std::string refuse = "; refusing to resume a mixed run";
  if (was.trial != is.trial)
    throw std::runtime_error(checkpoint.string() + ": belongs to " + was.trial + " of its run, not " +
                             is.trial + " (copied from another trial?); refusing to resume");
  const auto quoted = [](const std::vector<std::string>& lines, std::size_t i) {
    return i < lines.size() ? "'" + brain::printable(lines[i], 120) + "'" : std::string("nothing");
  };
  for (const auto& [name, lines] : was.files) {
    const auto now = is.files.find(name);
    if (now == is.files.end())
      throw std::runtime_error(checkpoint.string() + ": the run's " + name +
                               " is gone since this checkpoint" + refuse);
    for (std::size_t i = 0; i < std::max(lines.size(), now->second.size()); ++i)
      if (i >= lines.size() || i >= now->second.size() || lines[i] != now->second[i])
        throw std::runtime_error(
            checkpoint.string() + ": the run's settings changed since this checkpoint: " + name + " line " +
            std::to_string(i + 1) + " had " + quoted(lines, i) + ", now " + quoted(now->second, i) + refuse);
  }
  for (const auto& [name, lines] : is.files)
    if (!was.files.count(name))
      throw std::runtime_error(checkpoint.string() + ": the run has a " + name +
                               " it did not have at this checkpoint" + refuse);
}

FolderLock::FolderLock(const fsys::path& dir) {
  const fsys::path file = dir / ".lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);  // a link is refused
  if (fd_ < 0)
    throw std::runtime_error(file.string() + ": cannot open the lock file: " +
                             (errno == ELOOP ? std::string("it is a symbolic link") : std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    std::string holder(32, '\0');
    const ssize_t n = ::pread(fd_, holder.data(), holder.size(), 0);
    holder.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) holder.pop_back();
    ::close(fd_);
    throw std::runtime_error(dir.string() + ": in use by another trainer" +
                             (holder.empty() ? std::string() : " (pid " + holder + ")") +
                             "; two runs must not write one folder");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // the lock holds without the pid; only the message of a second trainer is poorer
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

void check_episodes(const fsys::path& file) {
  if (!fsys::exists(file)) return;
  const Table t = Table::read(file);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (const char* column : {"generation", "individual", "goals", "kicks", "cycles"}) t.integer(r, column);
    t.seed(r, "seed");
    for (const char* column : {"fitness", "start_x", "start_y"}) t.number(r, column);
    if (t.has("shots") && !t.text(r, "shots").empty()) t.integer(r, "shots");  // empty in 1.0.0's rows
    if (t.has("closest") && !t.text(r, "closest").empty()) t.number(r, "closest");
    if (!robocup::kEpisodeEndWords.parse(t.text(r, "end")))
      throw std::runtime_error(file.string() + ":" + std::to_string(t.line_number(r)) + ": column 'end': '" +
                               brain::printable(t.text(r, "end"), 40) + "' is none of " +
                               robocup::kEpisodeEndWords.list());
  }
}

std::string rules_file(const ga::Individual& best, const std::string& provenance,
                       const profile::Profile& player) {
  profile::RuleFile f{{"# " + provenance, "# fitness " + format_number(best.evaluation.fitness, 10) +
                                              ", goals " + format_number(best.evaluation.goals, 6) +
                                              ", kicks " + format_number(best.evaluation.kicks, 6)},
                      true,
                      player,
                      ga::decode(best.chromosome)};
  return profile::to_text(f);
}

}  // namespace run_folder
