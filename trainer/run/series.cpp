#include "run/series.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>

#include "brain/config_reader.hpp"
#include "brain/text_io.hpp"
#include "cli/progress.hpp"
#include "experiment/experiment.hpp"
#include "run/evolve.hpp"
#include "run_folder/files.hpp"
#include "run_folder/run_folder.hpp"

namespace run {
namespace {

namespace fsys = std::filesystem;

struct Result {
  std::string name;
  double average = 0;  // final-generation population average, mean over trials
  double best = 1;
  double goals = 0;
  long long valid = 0;
  std::array<long long, 10> scoring{};
};

struct Row {
  std::string label;
  std::vector<std::string> experiments;
  std::vector<Result> results;
};

// The run folder's trials.csv and generations.csv files, summarised.
Result summarise(const fsys::path& dir, const std::string& name) {
  Result r;
  r.name = name;
  const std::vector<run_folder::TrialSummary> trials = run_folder::read_trials(dir);
  for (const run_folder::TrialSummary& t : trials) {
    r.best = std::min(r.best, t.best_fitness);
    r.goals = std::max(r.goals, t.best_goals);
    r.average += t.final_average_fitness / static_cast<double>(trials.size());
    for (const ga::GenerationStats& g :
         run_folder::read_generations(dir / run_folder::trial_dir(t.trial) / "generations.csv"))
      for (std::size_t k = 0; k < g.goal_histogram.size(); ++k) {
        r.scoring[k] += g.goal_histogram[k];
        r.valid += g.goal_histogram[k];  // the goal counts are of valid rule sets only
      }
  }
  return r;
}

// A folder name for a row label: "None, Hunt consequent allowed" -> "none-hunt-consequent-allowed".
std::string slug(const std::string& label) {
  std::string out;
  for (char c : label) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "row" : out;
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string num(double v, int digits = 3) { return brain::format_number(v, digits, brain::Notation::Fixed); }

void write_tables(const fsys::path& out, const std::string& name, const std::vector<Row>& rows) {
  std::size_t columns = 0;
  for (const Row& r : rows) columns = std::max(columns, r.results.size());
  std::ostringstream md, csv;
  md << "# " << name
     << ": final average fitness, best fitness and most goals (thesis Table 16)\n\n| series | metric |";
  for (std::size_t c = 0; c < columns; ++c) md << ' ' << c + 1 << " |";
  md << "\n|---|---|";
  for (std::size_t c = 0; c < columns; ++c) md << "---|";
  md << "\n";
  csv << "series,experiment,average,best,goals\n";
  for (const Row& r : rows) {
    for (const char* metric : {"Avg", "Best", "Goals"}) {
      md << "| " << r.label << " | " << metric << " |";
      for (const Result& x : r.results) {
        const std::string metric_s = metric;
        md << ' '
           << (metric_s == "Avg"    ? num(x.average)
               : metric_s == "Best" ? num(x.best)
                                    : num(x.goals, 0))
           << " |";
      }
      md << "\n";
    }
    for (const Result& x : r.results)
      csv << quoted(r.label) << ',' << x.name << ',' << num(x.average, 6) << ',' << num(x.best, 6) << ','
          << num(x.goals, 0) << "\n";
  }
  run_folder::write_atomically(out / (name + ".md"), md.str());
  run_folder::write_atomically(out / (name + ".csv"), csv.str());

  std::ostringstream md15, csv15;
  md15 << "# " << name << ": valid evaluations and evaluations scoring n goals (thesis Table 15)\n\n"
       << "| series | experiment | valid | 0 | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | >8 "
          "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  csv15 << "series,experiment,valid,g0,g1,g2,g3,g4,g5,g6,g7,g8,more_than_8\n";
  for (const Row& r : rows)
    for (const Result& x : r.results) {
      md15 << "| " << r.label << " | " << x.name << " | " << x.valid << " |";
      csv15 << quoted(r.label) << ',' << x.name << ',' << x.valid;
      for (long long n : x.scoring) {
        md15 << ' ' << n << " |";
        csv15 << ',' << n;
      }
      md15 << "\n";
      csv15 << "\n";
    }
  run_folder::write_atomically(out / (name + "-scoring.md"), md15.str());
  run_folder::write_atomically(out / (name + "-scoring.csv"), csv15.str());
}

}  // namespace

int series(const SeriesOptions& o) {
  const brain::ConfigNode root =
      brain::ConfigNode::parse(brain::read_config_text(o.config, "series file"), o.config);
  root.only_keys({"name", "rows"});
  const std::string name = root["name"].text();
  if (!brain::is_plain_name(name))
    root["name"].fail("the series name '" + name + "' " + std::string(brain::kPlainNameRule));
  const fsys::path base = fsys::path(o.config).parent_path();
  std::vector<Row> rows;
  const brain::ConfigNode list = root["rows"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const brain::ConfigNode r = list.at(i);
    r.only_keys({"label", "experiments"});
    Row row{r["label"].text(), {}, {}};
    const brain::ConfigNode ex = r["experiments"];
    for (std::size_t k = 0; k < ex.size(); ++k) {
      const fsys::path p = base / ex.at(k).text();
      if (!fsys::exists(p)) ex.at(k).fail("no such experiment file '" + p.string() + "'");
      row.experiments.push_back(p.string());
    }
    rows.push_back(std::move(row));
  }
  const fsys::path out = o.out.empty() ? fsys::path("runs") / name : fsys::path(o.out);
  std::size_t total = 0, done = 0, started = 0;
  for (const Row& row : rows) total += row.experiments.size();
  const auto start = std::chrono::steady_clock::now();
  for (Row& row : rows)
    for (const std::string& file : row.experiments) {
      const experiment::Experiment e = experiment::load_experiment(file);
      const fsys::path dir = out / slug(row.label) / e.name;
      ++done;
      if (!fsys::exists(dir / "trials.csv")) {
        EvolveOptions eo;
        eo.threads = o.threads;
        // the series' ETA from the experiments run so far in this process (finished ones are kept)
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        eo.label = "experiment " + std::to_string(done) + "/" + std::to_string(total) +
                   (started > 0 ? " (series ETA " +
                                      cli::Progress::clock(seconds / static_cast<double>(started) *
                                                           static_cast<double>(total - done + 1)) +
                                      ")"
                                : "");
        ++started;
        if (fsys::exists(dir / "config.yaml")) {
          eo.resume = dir.string();
        } else {
          eo.config = file;
          eo.out = dir.string();
          eo.trials = o.trials;
          eo.generations = o.generations;
        }
        if (const int status = evolve(eo); status != 0) return status;  // interrupted: resume later
      }
      row.results.push_back(summarise(dir, e.name));
    }
  write_tables(out, name, rows);
  spdlog::info("series tables in {}", out.string());
  return 0;
}

}  // namespace run
