#include "ga/evolution.hpp"

#include <algorithm>
#include <cstdio>
#include <istream>
#include <limits>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "brain/text_io.hpp"
#include "ga/random.hpp"

namespace ga {

Evolution::Evolution(const GaConfig& config, const brain::SkillSet& skills, std::uint64_t seed,
                     const std::vector<Chromosome>& seeds)
    : config_(config), alphabet_(skills), seed_(seed), rng_(mix_seed(seed, 0x6761)) {
  if (config_.population < 2) throw std::invalid_argument("ga: the population needs at least 2 individuals");
  if (config_.max_length < 2) throw std::invalid_argument("ga: the maximum length must be at least 2");
  for (const Chromosome& c : seeds) {
    if (population_.size() == static_cast<std::size_t>(config_.population)) break;
    Chromosome copy = c;
    if (copy.size() > static_cast<std::size_t>(config_.max_length))
      copy.resize(static_cast<std::size_t>(config_.max_length));
    population_.push_back({std::move(copy), {}});
  }
  while (population_.size() < static_cast<std::size_t>(config_.population))
    population_.push_back({fresh(rng_), {}});
}

void Evolution::evaluate(Evaluator& evaluator) {
  std::vector<Candidate> batch;
  batch.reserve(population_.size());
  for (std::size_t i = 0; i < population_.size(); ++i)
    batch.push_back(
        {&population_[i].chromosome, mix_seed(seed_, static_cast<std::uint64_t>(generation_) + 1, i)});
  std::vector<Evaluation> out(population_.size());
  evaluator.evaluate(batch, out);
  std::vector<std::size_t> judged;  // who may become the run's best
  if (config_.judges_leaders()) {
    judged = evaluate_leaders(evaluator, batch, out);
  } else {
    for (std::size_t i = 0; i < population_.size(); ++i) judged.push_back(i);
  }
  for (std::size_t i = 0; i < population_.size(); ++i) population_[i].evaluation = out[i];
  for (std::size_t i : judged) {
    if (!has_best_ || out[i].fitness < best_.evaluation.fitness) {
      best_ = population_[i];
      best_seed_ = batch[i].seed;
      has_best_ = true;
    }
  }
  evaluated_ = true;
  history_.push_back(measure(judged));
}

std::uint64_t leader_seed(std::uint64_t first, int k) {
  return mix_seed(first, 0x6c656164, static_cast<std::uint64_t>(k));  // "lead"
}

Evaluation mean_evaluation(std::span<const Evaluation> evaluations) {
  Evaluation m = evaluations.front();
  m.fitness = m.goals = m.kicks = m.ticks = m.min_ball_goal_distance = 0;
  for (const Evaluation& e : evaluations) {
    m.fitness += e.fitness;
    m.goals += e.goals;
    m.kicks += e.kicks;
    m.ticks += e.ticks;
    m.min_ball_goal_distance += e.min_ball_goal_distance;
  }
  const double n = static_cast<double>(evaluations.size());
  m.fitness /= n;
  m.goals /= n;
  m.kicks /= n;
  m.ticks /= n;
  m.min_ball_goal_distance /= n;
  return m;
}

// The generation's fittest by one evaluation, evaluated again (one batch for all), their `out`
// replaced by the mean; returns their indices in population order.
std::vector<std::size_t> Evolution::evaluate_leaders(Evaluator& evaluator, std::span<const Candidate> batch,
                                                     std::span<Evaluation> out) const {
  std::vector<std::size_t> order(out.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return out[a].fitness < out[b].fitness; });
  order.resize(std::min(order.size(), static_cast<std::size_t>(config_.leaders)));
  std::sort(order.begin(), order.end());
  const int more = config_.leader_evaluations - 1;
  std::vector<Candidate> again;
  for (std::size_t i : order)
    for (int k = 1; k <= more; ++k) again.push_back({batch[i].chromosome, leader_seed(batch[i].seed, k)});
  std::vector<Evaluation> extra(again.size());
  evaluator.evaluate(again, extra);
  for (std::size_t j = 0; j < order.size(); ++j) {
    std::vector<Evaluation> all{out[order[j]]};
    const auto first = extra.begin() + static_cast<std::ptrdiff_t>(j * static_cast<std::size_t>(more));
    all.insert(all.end(), first, first + more);
    out[order[j]] = mean_evaluation(all);
  }
  return order;
}

bool Evolution::finished() const {
  if (!evaluated_) return false;
  if (generation_ + 1 >= config_.generations) return true;
  return config_.target_fitness > 0 && history_.back().best_fitness <= config_.target_fitness;
}

void Evolution::breed() {
  if (!evaluated_) throw std::logic_error("ga: breed() before evaluate()");
  std::vector<Individual> next;
  next.reserve(population_.size());
  if (config_.random_search) {
    while (next.size() < population_.size()) next.push_back({fresh(rng_), {}});
  } else {
    std::vector<double> fitness;
    for (const Individual& i : population_) fitness.push_back(i.evaluation.fitness);
    for (std::size_t e : elites(fitness, config_.selection)) next.push_back({population_[e].chromosome, {}});
    const Selector selector(fitness, config_.selection);
    while (next.size() < population_.size()) {
      const Chromosome& a = population_[selector.pick(rng_)].chromosome;
      const Chromosome& b = population_[selector.pick(rng_)].chromosome;
      std::pair<Chromosome, Chromosome> children{a, b};
      if (chance(rng_, config_.crossover_probability))
        children = crossover(rng_, a, b, config_.crossover, config_.max_length);
      for (Chromosome* child : {&children.first, &children.second}) {
        if (next.size() == population_.size()) break;
        maybe_mutate(rng_, *child, alphabet_, config_.mutation);
        next.push_back({std::move(*child), {}});
      }
    }
  }
  population_ = std::move(next);
  ++generation_;
  evaluated_ = false;
}

GenerationStats Evolution::measure(const std::vector<std::size_t>& judged) const {
  GenerationStats s;
  s.generation = generation_;
  std::set<std::string> premises, consequents;
  double fitness = 0, length = 0, rules = 0, valid = 0;
  s.best_fitness = 1.0;
  for (std::size_t j : judged) s.best_fitness = std::min(s.best_fitness, population_[j].evaluation.fitness);
  for (const Individual& i : population_) {
    fitness += i.evaluation.fitness;
    const int goals = static_cast<int>(i.evaluation.goals + 0.5);
    if (i.evaluation.valid) ++s.goal_histogram[static_cast<std::size_t>(std::clamp(goals, 0, 9))];
    length += static_cast<double>(i.chromosome.size());
    const Shape sh = shape(i.chromosome);
    rules += sh.rules;
    valid += sh.valid_rules;
    if (sh.valid_rules == 0) ++s.invalid;
    for (const Gene& g : i.chromosome) (is_consequent(g) ? consequents : premises).insert(gene_text(g));
  }
  const double n = static_cast<double>(population_.size());
  s.average_fitness = fitness / n;
  s.average_length = length / n;
  s.average_rules = rules / n;
  s.average_valid_rules = valid / n;
  s.premise_pool = static_cast<int>(premises.size());
  s.consequent_pool = static_cast<int>(consequents.size());
  return s;
}

// ---- checkpoints --------------------------------------------------------------------------

namespace {

constexpr const char* kMagic = "fuzzy-soccer-checkpoint 3";
constexpr const char* kMagicWithoutProvenance = "fuzzy-soccer-checkpoint 2";  // still read

std::string num(double v) { return brain::format_number(v); }  // round-trips

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

void write_evaluation(std::ostream& out, const Evaluation& e) {
  out << num(e.fitness) << ' ' << e.valid << ' ' << num(e.goals) << ' ' << num(e.kicks) << ' ' << num(e.ticks)
      << ' ' << num(e.min_ball_goal_distance);
}

void write_individual(std::ostream& out, const Individual& i) {
  out << "individual " << i.chromosome.size() << ' ';
  write_evaluation(out, i.evaluation);
  out << '\n';
  for (const Gene& g : i.chromosome) out << gene_text(g) << '\n';
}

class Reader {
 public:
  Reader(std::istream& in, std::string source) : source_(std::move(source)) {
    std::ostringstream all;
    all << in.rdbuf();
    const std::string text = all.str();
    const auto tail = text.rfind("checksum ");
    if (tail == std::string::npos) fail("truncated: no checksum line");
    const std::string body = text.substr(0, tail);
    if (std::to_string(fnv1a(body)) + "\n" != text.substr(tail + 9))
      fail("checksum mismatch: the file is corrupt or was edited");
    lines_.str(body);
  }
  std::istringstream line(const std::string& keyword) {
    std::string l;
    ++number_;
    if (!std::getline(lines_, l)) fail("ends early, expected '" + keyword + "'");
    std::istringstream s(l);
    std::string k;
    if (!(s >> k) || k != keyword) fail("line " + std::to_string(number_) + ": expected '" + keyword + "'");
    return s;
  }
  std::string raw() {
    std::string l;
    ++number_;
    if (!std::getline(lines_, l)) fail("ends early");
    return l;
  }
  std::string where() const { return source_ + ":" + std::to_string(number_); }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(source_ + ": bad checkpoint: " + why);
  }
  template <typename T>
  T get(std::istringstream& s, const char* what) {
    T v{};
    if (!(s >> v)) fail("line " + std::to_string(number_) + ": expected " + what);
    return v;
  }

 private:
  std::string source_;
  std::istringstream lines_;
  int number_ = 0;
};

// What no run writes: a fitness outside (0, 1] (it is minimised there), a count or distance that
// is negative, not finite or beyond any episode. The checksum finds damage; these find forgery.
constexpr double kMostPerEpisode = 1e7;
double in_range(Reader& r, double v, double lo, double hi, const char* what) {
  if (!(v >= lo && v <= hi))
    r.fail(r.where() + ": " + what + " " + brain::format_number(v) + " is outside " +
           brain::format_number(lo) + " to " + brain::format_number(hi));
  return v;
}

Evaluation read_evaluation(Reader& r, std::istringstream& s) {
  Evaluation e;
  e.fitness = in_range(r, r.get<double>(s, "fitness"), std::numeric_limits<double>::min(), 1, "fitness");
  e.valid = r.get<int>(s, "valid flag") != 0;
  e.goals = in_range(r, r.get<double>(s, "goals"), 0, kMostPerEpisode, "goals");
  e.kicks = in_range(r, r.get<double>(s, "kicks"), 0, kMostPerEpisode, "kicks");
  e.ticks = in_range(r, r.get<double>(s, "ticks"), 0, kMostPerEpisode, "ticks");
  e.min_ball_goal_distance = in_range(r, r.get<double>(s, "distance"), 0, kMostPerEpisode, "distance");
  return e;
}

Individual read_individual(Reader& r, int max_length) {
  std::istringstream s = r.line("individual");
  const auto n = r.get<std::size_t>(s, "gene count");
  if (n > static_cast<std::size_t>(max_length))
    r.fail(r.where() + ": a chromosome of " + std::to_string(n) + " genes, longer than the run's maximum " +
           std::to_string(max_length));
  Individual i;
  i.evaluation = read_evaluation(r, s);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string l = r.raw();
    i.chromosome.push_back(parse_gene(l, r.where()));
  }
  return i;
}

}  // namespace

void Evolution::save(std::ostream& out, const std::string& provenance) const {
  std::ostringstream body;
  body << kMagic << '\n';
  std::istringstream lines(provenance);
  std::vector<std::string> kept;
  for (std::string l; std::getline(lines, l);) kept.push_back(l);
  body << "provenance " << kept.size() << '\n';
  for (const std::string& l : kept) body << l << '\n';
  body << "seed " << seed_ << '\n';
  body << "generation " << generation_ << ' ' << evaluated_ << '\n';
  body << "rng " << rng_ << '\n';
  body << "best " << has_best_;
  if (has_best_ && best_seed_) body << ' ' << *best_seed_;
  body << '\n';
  if (has_best_) write_individual(body, best_);
  body << "population " << population_.size() << '\n';
  for (const Individual& i : population_) write_individual(body, i);
  body << "history " << history_.size() << '\n';
  for (const GenerationStats& h : history_) {
    body << "stats " << h.generation << ' ' << num(h.average_fitness) << ' ' << num(h.best_fitness);
    for (int g : h.goal_histogram) body << ' ' << g;
    body << ' ' << num(h.average_length) << ' ' << num(h.average_rules) << ' ' << num(h.average_valid_rules)
         << ' ' << h.premise_pool << ' ' << h.consequent_pool << ' ' << h.invalid << '\n';
  }
  const std::string text = body.str();
  out << text << "checksum " << fnv1a(text) << '\n';
}

Evolution Evolution::load(std::istream& in, const GaConfig& config, const brain::SkillSet& skills,
                          const std::string& source, const std::function<void(const std::string&)>& check) {
  Reader r(in, source);
  const std::string magic = r.raw();
  if (magic != kMagic && magic != kMagicWithoutProvenance) r.fail("not a checkpoint (bad first line)");
  std::string provenance;
  if (magic == kMagic) {
    std::istringstream p = r.line("provenance");
    const auto lines = r.get<std::size_t>(p, "line count");
    for (std::size_t i = 0; i < lines; ++i) provenance += r.raw() + "\n";
  }
  if (check) check(provenance);
  std::istringstream seed_line = r.line("seed");
  const auto seed = r.get<std::uint64_t>(seed_line, "seed");
  Evolution e(config, skills, seed);
  e.population_.clear();
  std::istringstream gen = r.line("generation");
  e.generation_ = r.get<int>(gen, "generation");
  e.evaluated_ = r.get<int>(gen, "evaluated flag") != 0;
  if (e.generation_ < 0 || e.generation_ >= config.generations)
    r.fail("generation " + std::to_string(e.generation_) + " is outside 0.." +
           std::to_string(config.generations - 1) + " (the run has " + std::to_string(config.generations) +
           " generations)");
  std::istringstream rng = r.line("rng");
  if (!(rng >> e.rng_)) r.fail("bad random engine state");
  std::istringstream best = r.line("best");
  e.has_best_ = r.get<int>(best, "best flag") != 0;
  if (std::uint64_t s = 0; e.has_best_ && best >> s) e.best_seed_ = s;  // absent from 1.0.0 checkpoints
  if (e.has_best_) e.best_ = read_individual(r, config.max_length);
  std::istringstream pop = r.line("population");
  const auto n = r.get<std::size_t>(pop, "population size");
  if (n != static_cast<std::size_t>(config.population))
    r.fail("population of " + std::to_string(n) + " does not match the configuration's " +
           std::to_string(config.population));
  for (std::size_t i = 0; i < n; ++i) e.population_.push_back(read_individual(r, config.max_length));
  std::istringstream hist = r.line("history");
  const auto h = r.get<std::size_t>(hist, "history size");
  // One row per evaluated generation: generations before this one, and this one once evaluated.
  if (h != static_cast<std::size_t>(e.generation_) + (e.evaluated_ ? 1 : 0))
    r.fail("history of " + std::to_string(h) + " generations does not fit generation " +
           std::to_string(e.generation_) + (e.evaluated_ ? " (evaluated)" : ""));
  if (e.has_best_ != (h > 0))
    r.fail("a best individual must be there exactly when a generation was evaluated");
  for (std::size_t i = 0; i < h; ++i) {
    std::istringstream s = r.line("stats");
    GenerationStats g;
    g.generation = r.get<int>(s, "generation");
    if (g.generation != static_cast<int>(i))
      r.fail("history row " + std::to_string(i) + " is of generation " + std::to_string(g.generation));
    const double least = std::numeric_limits<double>::min(), length = config.max_length,
                 population = config.population;
    g.average_fitness = in_range(r, r.get<double>(s, "average"), least, 1, "average fitness");
    g.best_fitness = in_range(r, r.get<double>(s, "best"), least, 1, "best fitness");
    for (int& k : g.goal_histogram)
      k = static_cast<int>(in_range(r, r.get<int>(s, "histogram"), 0, population, "goal histogram count"));
    g.average_length = in_range(r, r.get<double>(s, "length"), 0, length, "average length");
    g.average_rules = in_range(r, r.get<double>(s, "rules"), 0, length, "average rules");
    g.average_valid_rules = in_range(r, r.get<double>(s, "valid rules"), 0, length, "average valid rules");
    g.premise_pool =
        static_cast<int>(in_range(r, r.get<int>(s, "premise pool"), 0, length * population, "premise pool"));
    g.consequent_pool = static_cast<int>(
        in_range(r, r.get<int>(s, "consequent pool"), 0, length * population, "consequent pool"));
    g.invalid = static_cast<int>(in_range(r, r.get<int>(s, "invalid"), 0, population, "invalid count"));
    e.history_.push_back(g);
  }
  return e;
}

}  // namespace ga
