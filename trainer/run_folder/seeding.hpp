// Seeding a population with the best rule sets of earlier runs (thesis chapter 5, Table 9:
// 20 unique seeds, 1, 3, 5 or 10 copies of each, the rest random).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ga/chromosome.hpp"
#include "profile/profile.hpp"

namespace run_folder {

// The rule files a --seed-from path stands for: a run folder gives its trials' best rule sets
// in trial order, another folder its *.rules files by name, a file itself.
std::vector<std::filesystem::path> seed_files(const std::vector<std::string>& paths);

// The first `count` distinct rule sets of `files`, in order. Each is read with its own player
// profile (or, without one, as the run's player), and must fit the run's skill set too: a rule
// that does not is an error naming its file, line and column. A seed whose profile differs
// from the run's player is played as the run's: `warnings` gets a line naming the keys.
// Membership functions equal to the shipped ones of `env`, the run's environment, are its
// `default` (seeds from the calibrated SimpleSoccer carry rcssserver's functions inline).
std::vector<brain::RuleSet> unique_seeds(const std::vector<std::filesystem::path>& files,
                                         const profile::Profile& run, brain::Environment env, int count,
                                         std::vector<std::string>& warnings);

// Each seed `copies` times, seed by seed.
std::vector<ga::Chromosome> seed_population(const std::vector<brain::RuleSet>& seeds, int copies);

// Writes the seeds into a run folder: seeds/NN.rules with the run's player profile, and
// seeds.txt naming their sources.
void record_seeds(const std::filesystem::path& dir, const std::vector<std::filesystem::path>& files,
                  const std::vector<brain::RuleSet>& seeds, const profile::Profile& run);

// The seeds a run folder recorded, in order (none when it has no seeds/ folder); files of
// runs from before profiles read as the run's player.
std::vector<brain::RuleSet> recorded_seeds(const std::filesystem::path& dir, const profile::Profile& run);

}  // namespace run_folder
