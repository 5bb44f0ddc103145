#include "distributed/wire.hpp"

#include <stdlib.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace distributed {
namespace {

namespace fsys = std::filesystem;

// Limits no honest message reaches: a damaged length fails here, not in an allocation.
constexpr std::uint64_t kMaxCandidates = 10'000'000;
constexpr std::uint64_t kMaxGenes = 1'000'000;
constexpr std::uint64_t kMaxEpisodes = 1'000'000;
constexpr std::uint64_t kMaxText = 64u << 20;

class Writer {
 public:
  explicit Writer(std::size_t expected = 64) { bytes_.reserve(expected); }
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void text(const std::string& s) {
    u64(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  Bytes take() { return std::move(bytes_); }

 private:
  Bytes bytes_;
};

class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, const char* what) : bytes_(bytes), what_(what) {}
  std::uint8_t u8() {
    need(1);
    return bytes_[at_++];
  }
  // A byte that must be below `limit` (an enumeration's value).
  std::uint8_t below(std::uint8_t limit) {
    const std::uint8_t v = u8();
    if (v >= limit) fail("value " + std::to_string(v) + " out of range");
    return v;
  }
  std::uint64_t u64() {
    need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(bytes_[at_++]) << (8 * i);
    return v;
  }
  std::uint64_t count(std::uint64_t limit) {
    const std::uint64_t n = u64();
    if (n > limit) fail("count " + std::to_string(n) + " above " + std::to_string(limit));
    return n;
  }
  double f64() { return std::bit_cast<double>(u64()); }
  std::string text() {
    const std::uint64_t n = count(kMaxText);
    need(n);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + at_), n);
    at_ += n;
    return s;
  }
  void end() const {
    if (at_ != bytes_.size()) fail(std::to_string(bytes_.size() - at_) + " bytes left over");
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::runtime_error(std::string("damaged ") + what_ + " message (" + std::to_string(bytes_.size()) +
                             " bytes): " + why + " at byte " + std::to_string(at_));
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) fail("it ends early");
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
  const char* what_;
};

// A gene in five bytes: its kind, then object, negation, term, connector (a premise) or action,
// direction and power, each +1 so that 0 says none (a consequent).
void put(Writer& w, const ga::Gene& g) {
  if (const auto* p = std::get_if<brain::Premise>(&g)) {
    w.u8(0);
    w.u8(static_cast<std::uint8_t>(p->object));
    w.u8(p->negated ? 1 : 0);
    w.u8(static_cast<std::uint8_t>(p->term));
    w.u8(static_cast<std::uint8_t>(p->next));
    return;
  }
  const auto& c = std::get<brain::Consequent>(g);
  w.u8(1);
  w.u8(static_cast<std::uint8_t>(c.action));
  w.u8(c.direction ? static_cast<std::uint8_t>(static_cast<int>(*c.direction) + 1) : 0);
  w.u8(c.power ? static_cast<std::uint8_t>(static_cast<int>(*c.power) + 1) : 0);
  w.u8(0);
}

ga::Gene gene(Reader& r) {
  using namespace brain;
  if (r.below(2) == 0) {
    Premise p;
    p.object = static_cast<Object>(r.below(kObjectCount));
    p.negated = r.below(2) == 1;
    p.term = static_cast<Term>(r.below(kTermCount));
    p.next = static_cast<Connector>(r.below(2));
    return p;
  }
  Consequent c;
  c.action = static_cast<Action>(r.below(kActionCount));
  if (const int d = r.below(kConsequentDirectionCount + 1)) c.direction = static_cast<Direction>(d - 1);
  if (const int p = r.below(kPowerCount + 1)) c.power = static_cast<Power>(p - 1);
  r.below(1);
  return c;
}

void put(Writer& w, const ga::Evaluation& e) {
  w.f64(e.fitness);
  w.u8(e.valid ? 1 : 0);
  w.f64(e.goals);
  w.f64(e.kicks);
  w.f64(e.ticks);
  w.f64(e.min_ball_goal_distance);
}

ga::Evaluation evaluation(Reader& r) {
  ga::Evaluation e;
  e.fitness = r.f64();
  e.valid = r.below(2) == 1;
  e.goals = r.f64();
  e.kicks = r.f64();
  e.ticks = r.f64();
  e.min_ball_goal_distance = r.f64();
  return e;
}

void put(Writer& w, const robocup::EpisodeLog& e) {
  w.u64(e.seed);
  w.u64(static_cast<std::uint64_t>(e.result.goals));
  w.u64(static_cast<std::uint64_t>(e.result.kicks));
  w.u64(static_cast<std::uint64_t>(e.result.cycles));
  w.u8(static_cast<std::uint8_t>(e.result.end));
  w.f64(e.result.start_x);
  w.f64(e.result.start_y);
  w.u64(static_cast<std::uint64_t>(e.result.shots));
  w.f64(e.result.start_to_goal);
  w.f64(e.result.closest_to_goal);
  w.f64(e.fitness);
}

robocup::EpisodeLog episode(Reader& r) {
  robocup::EpisodeLog e;
  e.seed = r.u64();
  e.result.goals = static_cast<int>(r.count(1u << 30));
  e.result.kicks = static_cast<int>(r.count(1u << 30));
  e.result.cycles = static_cast<int>(r.count(1u << 30));
  e.result.end = static_cast<robocup::EpisodeEnd>(
      r.below(static_cast<std::uint8_t>(robocup::kEpisodeEndWords.words.size())));
  e.result.start_x = r.f64();
  e.result.start_y = r.f64();
  e.result.shots = static_cast<int>(r.count(1u << 30));
  e.result.start_to_goal = r.f64();
  e.result.closest_to_goal = r.f64();
  e.fitness = r.f64();
  return e;
}

// A folder of this process's own under the temporary folder, removed with the object.
class PrivateFolder {
 public:
  PrivateFolder() {
    std::string name = (fsys::temp_directory_path() / "trainer-setup-XXXXXX").string();
    if (!::mkdtemp(name.data())) throw std::runtime_error("cannot make a temporary folder " + name);
    path_ = name;
  }
  PrivateFolder(const PrivateFolder&) = delete;
  PrivateFolder& operator=(const PrivateFolder&) = delete;
  ~PrivateFolder() {
    std::error_code ignored;
    fsys::remove_all(path_, ignored);
  }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream out(path_ / name, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + (path_ / name).string());
  }
  const fsys::path& path() const { return path_; }

 private:
  fsys::path path_;
};

}  // namespace

Setup setup_of(const experiment::Experiment& e, std::uint64_t id, int threads, rcss::Isolation isolation) {
  return {id,
          threads,
          isolation,
          experiment::to_yaml(e, "membership.yaml", "simplesoccer.yaml", "server.options"),
          e.membership_text,
          e.simulator_text,
          e.robocup.options_text};
}

experiment::Experiment experiment_of(const Setup& s) {
  const PrivateFolder folder;
  folder.write("membership.yaml", s.membership);
  folder.write("simplesoccer.yaml", s.simulator);
  folder.write("server.options", s.options);
  return experiment::parse_experiment(s.config, (folder.path() / "config.yaml").string());
}

Bytes encode(const Setup& s) {
  Writer w;
  w.u64(s.id);
  w.u64(static_cast<std::uint64_t>(s.threads));
  w.u8(static_cast<std::uint8_t>(s.isolation));
  for (const std::string* t : {&s.config, &s.membership, &s.simulator, &s.options}) w.text(*t);
  return w.take();
}

Setup decode_setup(std::span<const std::uint8_t> bytes) {
  Reader r(bytes, "setup");
  Setup s;
  s.id = r.u64();
  s.threads = static_cast<int>(r.count(1u << 20));
  s.isolation = static_cast<rcss::Isolation>(r.below(rcss::kIsolationWords.words.size()));
  for (std::string* t : {&s.config, &s.membership, &s.simulator, &s.options}) *t = r.text();
  r.end();
  return s;
}

Bytes encode_chunk(std::uint64_t setup, std::uint64_t first, std::span<const ga::Candidate> candidates) {
  std::size_t genes = 0;
  for (const ga::Candidate& c : candidates) genes += c.chromosome->size();
  Writer w(24 + 16 * candidates.size() + 5 * genes);
  w.u64(setup);
  w.u64(first);
  w.u64(candidates.size());
  for (const ga::Candidate& c : candidates) {
    w.u64(c.seed);
    w.u64(c.chromosome->size());
    for (const ga::Gene& g : *c.chromosome) put(w, g);
  }
  return w.take();
}

Chunk decode_chunk(std::span<const std::uint8_t> bytes) {
  Reader r(bytes, "chunk");
  Chunk c;
  c.setup = r.u64();
  c.first = r.u64();
  const std::uint64_t n = r.count(kMaxCandidates);
  c.chromosomes.resize(n);
  c.seeds.resize(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    c.seeds[i] = r.u64();
    const std::uint64_t genes = r.count(kMaxGenes);
    c.chromosomes[i].reserve(genes);
    for (std::uint64_t k = 0; k < genes; ++k) c.chromosomes[i].push_back(gene(r));
  }
  r.end();
  return c;
}

Bytes encode(const Records& records) {
  Writer w(24 + 49 * records.evaluations.size());
  w.u64(records.first);
  w.u64(records.evaluations.size());
  for (const ga::Evaluation& e : records.evaluations) put(w, e);
  w.u64(records.episodes.size());
  for (const auto& list : records.episodes) {
    w.u64(list.size());
    for (const robocup::EpisodeLog& e : list) put(w, e);
  }
  return w.take();
}

Records decode_records(std::span<const std::uint8_t> bytes) {
  Reader r(bytes, "records");
  Records out;
  out.first = r.u64();
  out.evaluations.resize(r.count(kMaxCandidates));
  for (ga::Evaluation& e : out.evaluations) e = evaluation(r);
  out.episodes.resize(r.count(kMaxCandidates));
  for (auto& list : out.episodes) {
    list.resize(r.count(kMaxEpisodes));
    for (robocup::EpisodeLog& e : list) e = episode(r);
  }
  r.end();
  return out;
}

Bytes encode(const Ready& ready) {
  Writer w;
  w.u64(static_cast<std::uint64_t>(ready.threads));
  w.text(ready.isolation);
  return w.take();
}

Ready decode_ready(std::span<const std::uint8_t> bytes) {
  Reader r(bytes, "ready");
  Ready ready;
  ready.threads = std::max(1, static_cast<int>(r.count(1u << 20)));
  ready.isolation = r.text();
  r.end();
  return ready;
}

Bytes encode_text(const std::string& text) {
  Writer w;
  w.text(text);
  return w.take();
}

std::string decode_text(std::span<const std::uint8_t> bytes) {
  Reader r(bytes, "failure");
  std::string s = r.text();
  r.end();
  return s;
}

}  // namespace distributed
