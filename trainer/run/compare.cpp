#include "run/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "plot/plot.hpp"
#include "run_folder/files.hpp"
#include "run_folder/run_folder.hpp"

namespace run {
namespace {

namespace fsys = std::filesystem;

// Every trial's history of a run folder, trial-01 onward.
std::vector<std::vector<ga::GenerationStats>> trials_of(const fsys::path& run) {
  std::vector<std::vector<ga::GenerationStats>> trials;
  for (int t = 1;; ++t) {
    const fsys::path file = run / run_folder::trial_dir(t) / "generations.csv";
    if (!fsys::exists(file)) break;
    trials.push_back(run_folder::read_generations(file));
  }
  if (trials.empty())
    throw std::runtime_error(run.string() + ": no trial-01/generations.csv: not a run folder");
  return trials;
}

void describe(const std::vector<double>& v, double& mean, double& sd, double& lo, double& hi) {
  mean = 0;
  for (const double x : v) mean += x / static_cast<double>(v.size());
  double ss = 0;
  for (const double x : v) ss += (x - mean) * (x - mean);
  sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0;
  lo = *std::min_element(v.begin(), v.end());
  hi = *std::max_element(v.begin(), v.end());
}

std::vector<ArmGeneration> arm(const std::vector<std::vector<ga::GenerationStats>>& trials) {
  std::size_t generations = trials.front().size();
  for (const auto& t : trials) generations = std::min(generations, t.size());
  std::vector<ArmGeneration> out(generations);
  for (std::size_t g = 0; g < generations; ++g) {
    std::vector<double> average, best;
    for (const auto& t : trials) {
      average.push_back(t[g].average_fitness);
      best.push_back(t[g].best_fitness);
    }
    ArmGeneration& a = out[g];
    a.trials = static_cast<int>(trials.size());
    describe(average, a.average_mean, a.average_sd, a.average_min, a.average_max);
    describe(best, a.best_mean, a.best_sd, a.best_min, a.best_max);
  }
  return out;
}

// A run folder's name in a CSV cell (quoted when it holds a comma, quote or line break) and in
// a Markdown table cell (| escaped, control characters shown as ?), so no name breaks the tables.
std::string csv_cell(const std::string& name) {
  if (name.find_first_of(",\"\r\n") == std::string::npos) return name;
  std::string q = "\"";
  for (const char c : name) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
std::string md_cell(const std::string& name) {
  std::string out;
  for (const char c : name) {
    if (c == '|')
      out += "\\|";
    else
      out += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
  }
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

// Each run's trials as thin lines and their mean as a thick one, in the run's colour.
plot::Chart chart(const std::string& what, const std::vector<std::string>& names,
                  const std::vector<std::vector<std::vector<ga::GenerationStats>>>& runs,
                  const std::vector<std::vector<ArmGeneration>>& arms, bool best) {
  plot::Chart c{what + " (thin: each trial; thick: their mean)", "generation", what, 0, 1, {}};
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::vector<ArmGeneration>& a = arms[r];
    for (const auto& t : runs[r]) {
      plot::Series s{"", {}, plot::colour(r), 0.6};
      for (std::size_t g = 0; g < a.size(); ++g)
        s.points.emplace_back(static_cast<double>(g), best ? t[g].best_fitness : t[g].average_fitness);
      c.series.push_back(std::move(s));
    }
    plot::Series mean{names[r] + ", " + std::to_string(runs[r].size()) + " trials", {}, plot::colour(r), 2.5};
    for (std::size_t g = 0; g < a.size(); ++g)
      mean.points.emplace_back(static_cast<double>(g), best ? a[g].best_mean : a[g].average_mean);
    c.series.push_back(std::move(mean));
  }
  return c;
}

}  // namespace

std::vector<std::vector<ArmGeneration>> compare(const CompareOptions& o) {
  if (o.runs.size() < 2) throw std::runtime_error("compare: give at least two run folders");
  std::vector<std::vector<std::vector<ga::GenerationStats>>> runs;
  std::vector<std::string> names;
  std::vector<std::vector<ArmGeneration>> arms;
  for (const std::string& r : o.runs) {
    runs.push_back(trials_of(r));
    names.push_back(fsys::path(r).lexically_normal().filename().string());
    if (names.back().empty())
      names.back() = fsys::path(r).lexically_normal().parent_path().filename().string();
    arms.push_back(arm(runs.back()));
  }
  std::string csv =
      "run,generation,trials,average_mean,average_sd,average_min,average_max,best_mean,best_sd,"
      "best_min,best_max\n";
  std::string md =
      "# Runs compared, generation by generation\n\nPopulation average and best fitness over each "
      "run's trials: mean ± standard deviation [range].\n\n| generation |";
  for (const std::string& n : names) md += " " + md_cell(n) + " average | " + md_cell(n) + " best |";
  md += "\n|---|";
  for (std::size_t r = 0; r < names.size(); ++r) md += "---|---|";
  md += "\n";
  std::size_t generations = 0;
  for (const auto& a : arms) generations = std::max(generations, a.size());
  for (std::size_t g = 0; g < generations; ++g) {
    md += "| " + std::to_string(g) + " |";
    for (std::size_t r = 0; r < arms.size(); ++r) {
      if (g >= arms[r].size()) {
        md += " | |";
        continue;
      }
      const ArmGeneration& a = arms[r][g];
      md += " " + number(a.average_mean) + " ± " + number(a.average_sd) + " [" + number(a.average_min) +
            ", " + number(a.average_max) + "] | " + number(a.best_mean) + " ± " + number(a.best_sd) + " [" +
            number(a.best_min) + ", " + number(a.best_max) + "] |";
      csv += csv_cell(names[r]) + "," + std::to_string(g) + "," + std::to_string(a.trials) + "," +
             number(a.average_mean) + "," + number(a.average_sd) + "," + number(a.average_min) + "," +
             number(a.average_max) + "," + number(a.best_mean) + "," + number(a.best_sd) + "," +
             number(a.best_min) + "," + number(a.best_max) + "\n";
    }
    md += "\n";
  }
  md += "\nGeneration 0's average of each run as a share of the first run's: ";
  for (std::size_t r = 1; r < arms.size(); ++r)
    md += (r > 1 ? ", " : "") + md_cell(names[r]) + " " +
          number(arms[r][0].average_mean / arms[0][0].average_mean);
  md += ".\n";
  const fsys::path out(o.out);
  fsys::create_directories(out);
  run_folder::write_atomically(out / "compare.md", md);
  run_folder::write_atomically(out / "compare.csv", csv);
  run_folder::write_atomically(out / "average.svg",
                               plot::to_svg(chart("population average fitness", names, runs, arms, false)));
  run_folder::write_atomically(out / "best.svg",
                               plot::to_svg(chart("best fitness", names, runs, arms, true)));
  std::printf("%s", md.c_str());
  return arms;
}

}  // namespace run
