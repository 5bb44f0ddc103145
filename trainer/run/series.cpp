#include "run/series.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "brain/config_reader.hpp"
#include "run/evolve.hpp"
#include "run/experiment.hpp"
#include "run/files.hpp"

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

std::vector<std::vector<std::string>> read_csv(const fsys::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// The run folder's trials.csv and generations.csv files, summarised.
Result summarise(const fsys::path& dir, const std::string& name) {
  Result r;
  r.name = name;
  const auto trials = read_csv(dir / "trials.csv");
  for (std::size_t t = 1; t < trials.size(); ++t) {
    r.best = std::min(r.best, std::stod(trials[t].at(2)));
    r.goals = std::max(r.goals, std::stod(trials[t].at(3)));
    r.average += std::stod(trials[t].at(4)) / static_cast<double>(trials.size() - 1);
    char trial[32];
    std::snprintf(trial, sizeof trial, "trial-%02zu", t);
    const auto gens = read_csv(dir / trial / "generations.csv");
    for (std::size_t g = 1; g < gens.size(); ++g) {
      for (std::size_t k = 0; k < 10; ++k) {
        const long long n = std::stoll(gens[g].at(3 + k));
        r.scoring[k] += n;
        r.valid += n;  // the goal counts are of valid rule sets only
      }
    }
  }
  return r;
}

// A folder name for a row label: "None, Hunt consequent allowed" -> "none-hunt-consequent-allowed".
std::string slug(const std::string& label) {
  std::string out;
  for (char c : label) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "row" : out;
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string num(double v, int digits = 3) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void write_tables(const fsys::path& out, const std::string& name, const std::vector<Row>& rows) {
  std::size_t columns = 0;
  for (const Row& r : rows) columns = std::max(columns, r.results.size());
  std::ostringstream md, csv;
  md << "# " << name << ": final average fitness, best fitness and most goals (thesis Table 16)\n\n| series | metric |";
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
        md << ' ' << (metric_s == "Avg" ? num(x.average) : metric_s == "Best" ? num(x.best) : num(x.goals, 0)) << " |";
      }
      md << "\n";
    }
    for (const Result& x : r.results)
      csv << quoted(r.label) << ',' << x.name << ',' << num(x.average, 6) << ',' << num(x.best, 6) << ',' << num(x.goals, 0) << "\n";
  }
  write_atomically(out / (name + ".md"), md.str());
  write_atomically(out / (name + ".csv"), csv.str());

  std::ostringstream md15, csv15;
  md15 << "# " << name << ": valid evaluations and evaluations scoring n goals (thesis Table 15)\n\n"
       << "| series | experiment | valid | 0 | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 | >8 |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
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
  write_atomically(out / (name + "-scoring.md"), md15.str());
  write_atomically(out / (name + "-scoring.csv"), csv15.str());
}

}  // namespace

int series(const SeriesOptions& o) {
  std::ifstream in(o.config, std::ios::binary);
  if (!in) throw brain::ConfigError(o.config + ": cannot open series file");
  std::ostringstream text;
  text << in.rdbuf();
  const brain::ConfigNode root = brain::ConfigNode::parse(text.str(), o.config);
  root.only_keys({"name", "rows"});
  const std::string name = root["name"].text();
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
  for (Row& row : rows)
    for (const std::string& file : row.experiments) {
      const Experiment e = load_experiment(file);
      const fsys::path dir = out / slug(row.label) / e.name;
      if (!fsys::exists(dir / "trials.csv")) {
        EvolveOptions eo;
        eo.threads = o.threads;
        if (fsys::exists(dir / "config.yaml")) {
          eo.resume = dir.string();
        } else {
          eo.config = file;
          eo.out = dir.string();
          eo.trials = o.trials;
          eo.generations = o.generations;
        }
        evolve(eo);
      }
      row.results.push_back(summarise(dir, e.name));
    }
  write_tables(out, name, rows);
  std::fprintf(stderr, "series tables in %s\n", out.string().c_str());
  return 0;
}

}  // namespace run
