#include "run/walk.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "brain/text_io.hpp"
#include "cli/progress.hpp"
#include "distributed/farm.hpp"
#include "experiment/experiment.hpp"
#include "landscape/measures.hpp"
#include "landscape/statistics.hpp"
#include "plot/plot.hpp"
#include "run_folder/files.hpp"

namespace run {
namespace {

namespace fsys = std::filesystem;

constexpr int kMaxLag = 100;

using landscape::WalkMeasures;
using plot::Chart;
using run_folder::write_atomically;

std::string num(double v, int digits = 5) { return brain::format_number(v, digits); }

// What a walk's points did: no ball movement, ball movement without a goal, 1..5, >5 goals.
std::array<double, 8> distribution(const landscape::WalkRecord& w) {
  std::array<double, 8> d{};
  for (const landscape::Step& s : w) {
    if (s.goals > 0)
      ++d[static_cast<std::size_t>(std::min(s.goals, 6) + 1)];
    else
      ++d[s.kicks > 0 ? 1 : 0];
  }
  return d;
}

// 0, 0.1, ... below eps*, then eps* itself (where the walk becomes flat).
std::vector<double> epsilons(double eps_star) {
  std::vector<double> e;
  for (int i = 0; i * 0.1 < eps_star - 1e-12; ++i) e.push_back(i * 0.1);
  e.push_back(eps_star);
  return e;
}

std::string isotropy_section(const std::vector<landscape::Series>& series,
                             const std::vector<WalkMeasures>& per_walk, double pooled_r1) {
  std::ostringstream s;
  s << "\n## Isotropy (thesis 7.6.3)\n\nThe walks start at different random points. Each walk's r(1) against "
       "the pooled r(1), "
       "in standard errors estimated from 10 blocks of the walk:\n\n| walk | r(1) | standard error | "
       "difference |\n|---|---|---|---|\n";
  const landscape::Isotropy test = landscape::isotropy(series, per_walk, pooled_r1);
  for (std::size_t w = 0; w < test.walks.size(); ++w) {
    const landscape::IsotropyRow& row = test.walks[w];
    s << "| " << w + 1 << " | " << num(row.r1) << " | " << num(row.standard_error, 3) << " | "
      << num(row.difference, 3) << " |\n";
  }
  s << "\n**Verdict:** "
    << (test.isotropic ? "consistent with statistical isotropy: every walk is within 3 standard errors of "
                         "the pooled r(1)."
                       : "not consistent with statistical isotropy: a walk differs from the pooled r(1) by 3 "
                         "standard errors or more.")
    << "\n";
  return s.str();
}

void write_plots(const fsys::path& dir, const std::string& name, const std::vector<double>& r, std::size_t n,
                 const std::vector<landscape::Series>& series, double eps_star) {
  Chart corr{"Autocorrelation (" + name + ")", "lag k", "r(k)", -0.1, 1, {}};
  plot::Series rk{"r(k)", {}, plot::colour(0), 2};
  for (std::size_t k = 0; k < r.size(); ++k) rk.points.emplace_back(static_cast<double>(k + 1), r[k]);
  const double b = landscape::correlation_bound(n);
  corr.series = {rk,
                 {"+2/sqrt(N)", {{1, b}, {static_cast<double>(r.size()), b}}, "#d62728", 1},
                 {"-2/sqrt(N)", {{1, -b}, {static_cast<double>(r.size()), -b}}, "#d62728", 1}};
  write_atomically(dir / "correlogram.svg", plot::to_svg(corr));

  Chart info{"Information content (" + name + ")", "epsilon", "H, M", 0, 0.5, {}};
  plot::Series h{"H(eps)", {}, plot::colour(0), 2}, m{"M(eps)", {}, plot::colour(1), 2};
  for (int i = 0; i <= 100; ++i) {
    const double eps = eps_star * i / 100.0;
    double sh = 0, sm = 0;
    for (const auto& s : series) {
      sh += landscape::information_content(s, eps);
      sm += landscape::partial_information_content(s, eps);
    }
    h.points.emplace_back(eps, sh / static_cast<double>(series.size()));
    m.points.emplace_back(eps, sm / static_cast<double>(series.size()));
  }
  double top = 0.01;
  for (const auto& p : h.points) top = std::max(top, p.second);
  info.y_max = top * 1.1;
  info.series = {h, m};
  write_atomically(dir / "information.svg", plot::to_svg(info));

  std::vector<double> all;
  for (const auto& s : series) all.insert(all.end(), s.begin(), s.end());
  std::sort(all.begin(), all.end());
  Chart cum{
      "Cumulative fitness distribution (" + name + ")", "fitness", "share of points at or below", 0, 1, {}};
  cum.fixed_x = true;
  plot::Series c{"", {}, plot::colour(0), 2};
  for (std::size_t i = 0; i < all.size(); ++i)
    if (i + 1 == all.size() || all[i + 1] != all[i])
      c.points.emplace_back(all[i], static_cast<double>(i + 1) / static_cast<double>(all.size()));
  cum.series = {c};
  write_atomically(dir / "cumulative.svg", plot::to_svg(cum));

  // A ring of at most 20,000 points, spread over the walks.
  std::vector<double> sample;
  const std::size_t stride = std::max<std::size_t>(1, all.size() / 20000);
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.size(); i += stride) sample.push_back(s[i]);
  write_atomically(dir / "ring.svg", plot::to_svg(plot::fitness_ring(
                                         "Fitness of the points visited (" + name + ")", sample, 1)));
}

}  // namespace

int walk(const WalkOptions& o) {
  experiment::Experiment e = experiment::load_experiment(o.config);
  if (o.walks) e.walk.walks = *o.walks;
  if (o.steps) e.walk.steps = *o.steps;
  if (o.seed) e.seed = *o.seed;
  e.walk.seed = e.seed;
  if (e.environment == brain::Environment::RoboCup)
    distributed::isolate_servers(rcss::Isolation::Preferred);  // before any thread
  const fsys::path dir = o.out.empty() ? run_folder::timestamped_folder(e.name + "-walk") : fsys::path(o.out);
  if (fsys::exists(dir / "summary.md")) throw std::runtime_error(dir.string() + ": already holds a walk");
  fsys::create_directories(dir);
  write_atomically(dir / "membership.yaml", e.membership_text);
  write_atomically(dir / "simplesoccer.yaml", e.simulator_text);
  write_atomically(dir / "config.yaml", experiment::to_yaml(e, "membership.yaml", "simplesoccer.yaml"));

  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<ga::Evaluator> evaluator =
      distributed::evaluator(e, o.threads, rcss::Isolation::Preferred);
  std::vector<landscape::WalkRecord> records;
  {
    cli::Progress progress("walk points", static_cast<std::int64_t>(e.walk.walks) * e.walk.steps);
    ga::CountedEvaluator counted(*evaluator,
                                 [&](std::size_t n) { progress.advance(static_cast<std::int64_t>(n)); });
    records = landscape::random_walks(e.ga, e.skills, counted, e.walk, o.threads);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<landscape::Series> series;
  std::array<double, 8> dist{};
  for (std::size_t w = 0; w < records.size(); ++w) {
    landscape::Series s;
    std::string csv = "step,fitness,goals,kicks\n";
    for (std::size_t i = 0; i < records[w].size(); ++i) {
      s.push_back(records[w][i].fitness);
      csv += std::to_string(i) + "," + num(records[w][i].fitness, 10) + "," +
             std::to_string(records[w][i].goals) + "," + std::to_string(records[w][i].kicks) + "\n";
    }
    char name[32];
    std::snprintf(name, sizeof name, "walk-%02zu.csv", w + 1);
    write_atomically(dir / name, csv);
    const auto d = distribution(records[w]);
    for (std::size_t k = 0; k < d.size(); ++k) dist[k] += d[k] / static_cast<double>(records.size());
    series.push_back(std::move(s));
  }
  const std::size_t n = series.front().size();
  const auto r = landscape::autocorrelation(series, kMaxLag);
  std::vector<WalkMeasures> per_walk;
  WalkMeasures avg;
  for (const auto& s : series) {
    per_walk.push_back(landscape::measure_walk(s, kMaxLag));
    avg.eps_star += per_walk.back().eps_star / static_cast<double>(series.size());
    avg.neutral += per_walk.back().neutral / static_cast<double>(series.size());
  }

  std::ostringstream md, csv;
  md << "# Landscape walk: " << e.name << "\n\n"
     << records.size() << " walks of " << n << " points, seed " << e.seed << ", " << num(seconds, 3)
     << " s.\nAutocorrelation is pooled over the walks around one grand mean; H, M and eps* are "
     << "means over the walks; neutral means a fitness difference of at most eps.\n\n";
  md << "| measure | value |\n|---|---|\n";
  md << "| mean fitness | " << num(landscape::mean(series)) << " |\n| fitness variance | "
     << num(landscape::variance(series)) << " |\n| r(1) | " << num(r[0]) << " |\n| correlation length | "
     << landscape::correlation_length(r, n) << " |\n| 2/sqrt(N) | " << num(landscape::correlation_bound(n))
     << " |\n| eps* | " << num(avg.eps_star) << " |\n| neutral steps (eps = 0) | "
     << num(100 * avg.neutral, 4) << "% |\n\n";
  static const char* bins[] = {"no ball movement", "ball movement", "1 goal",  "2 goals",
                               "3 goals",          "4 goals",       "5 goals", "more than 5 goals"};
  md << "Points per walk (mean over walks):\n\n| outcome | points |\n|---|---|\n";
  for (std::size_t k = 0; k < dist.size(); ++k) md << "| " << bins[k] << " | " << num(dist[k], 7) << " |\n";
  md << "\n| eps | H(eps) | M(eps) |\n|---|---|---|\n";
  csv << "measure,eps,value\n";
  for (double eps : epsilons(avg.eps_star)) {
    double h = 0, m = 0;
    for (const auto& s : series) {
      h += landscape::information_content(s, eps) / static_cast<double>(series.size());
      m += landscape::partial_information_content(s, eps) / static_cast<double>(series.size());
    }
    md << "| " << num(eps, 4) << " | " << num(h) << " | " << num(m) << " |\n";
    csv << "H," << num(eps, 6) << "," << num(h, 8) << "\nM," << num(eps, 6) << "," << num(m, 8) << "\n";
  }
  md << "\nPer walk:\n\n| walk | mean | variance | r(1) | CL | eps* | H(0) | M(0) | neutral "
        "|\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t w = 0; w < per_walk.size(); ++w) {
    const WalkMeasures& m = per_walk[w];
    md << "| " << w + 1 << " | " << num(m.mean) << " | " << num(m.variance) << " | " << num(m.r1) << " | "
       << m.cl << " | " << num(m.eps_star) << " | " << num(m.h0) << " | " << num(m.m0) << " | "
       << num(100 * m.neutral, 4) << "% |\n";
  }
  if (o.isotropy) md << isotropy_section(series, per_walk, r[0]);
  csv << "mean,," << num(landscape::mean(series), 10) << "\nvariance,,"
      << num(landscape::variance(series), 10) << "\nr1,," << num(r[0], 10) << "\ncorrelation_length,,"
      << landscape::correlation_length(r, n) << "\neps_star,," << num(avg.eps_star, 10) << "\nneutral_share,,"
      << num(avg.neutral, 10) << "\n";
  for (std::size_t k = 0; k < r.size(); ++k) csv << "r," << k + 1 << "," << num(r[k], 10) << "\n";
  for (std::size_t k = 0; k < dist.size(); ++k)
    csv << "points," << bins[k] << "," << num(dist[k], 10) << "\n";
  write_atomically(dir / "summary.md", md.str());
  write_atomically(dir / "measures.csv", csv.str());
  write_plots(dir, e.name, r, n, series, avg.eps_star);
  std::printf("%s", md.str().c_str());  // the result, as play and correlate print theirs
  std::fflush(stdout);
  if (const std::string report = evaluator->report(); !report.empty()) spdlog::info("last batch: {}", report);
  spdlog::info("walk folder: {}", dir.string());
  return 0;
}

}  // namespace run
