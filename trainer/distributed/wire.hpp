// What the ranks of a job send each other, as bytes: the experiment a worker evaluates with,
// chunks of candidates (rule set, seed) and their records. Every decoder checks sizes and
// ranges, so a damaged message is an error naming what was wrong, never a wild read.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "experiment/experiment.hpp"
#include "ga/evaluation.hpp"
#include "rcss/isolation.hpp"
#include "robocup/evaluator.hpp"

namespace distributed {

using Bytes = std::vector<std::uint8_t>;

// The experiment as its four texts (config.yaml as a run folder holds it, membership,
// simulator and server options); `threads` is the evaluation threads each rank is asked for,
// `isolation` how each rank keeps its RoboCup servers off the host's network.
struct Setup {
  std::uint64_t id = 0;
  int threads = 0;
  rcss::Isolation isolation = rcss::Isolation::Off;
  std::string config, membership, simulator, options;
};
Setup setup_of(const experiment::Experiment& e, std::uint64_t id, int threads, rcss::Isolation isolation);
// The experiment again, read the way `--resume` reads a run folder (through a private folder
// of its own that is removed again).
experiment::Experiment experiment_of(const Setup& s);

Bytes encode(const Setup& s);
Setup decode_setup(std::span<const std::uint8_t> bytes);

// A chunk: candidates [first, first + size) of the current batch.
struct Chunk {
  std::uint64_t setup = 0;
  std::uint64_t first = 0;
  std::vector<ga::Chromosome> chromosomes;
  std::vector<std::uint64_t> seeds;
};
Bytes encode_chunk(std::uint64_t setup, std::uint64_t first, std::span<const ga::Candidate> candidates);
Chunk decode_chunk(std::span<const std::uint8_t> bytes);

// A chunk's records, with each candidate's RoboCup episodes (none in SimpleSoccer).
struct Records {
  std::uint64_t first = 0;
  std::vector<ga::Evaluation> evaluations;
  std::vector<std::vector<robocup::EpisodeLog>> episodes;
};
Bytes encode(const Records& r);
Records decode_records(std::span<const std::uint8_t> bytes);

// A worker's answer to a setup: the threads (or servers) it evaluates with, and where its
// servers listen (empty in SimpleSoccer).
struct Ready {
  int threads = 1;
  std::string isolation;
};
Bytes encode(const Ready& r);
Ready decode_ready(std::span<const std::uint8_t> bytes);

// A worker's failure: its error.
Bytes encode_text(const std::string& text);
std::string decode_text(std::span<const std::uint8_t> bytes);

}  // namespace distributed
