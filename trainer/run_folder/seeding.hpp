// Seeding a population with the best rule sets of earlier runs (thesis chapter 5, Table 9:
// 20 unique seeds, 1, 3, 5 or 10 copies of each, the rest random).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "brain/skillset.hpp"
#include "ga/chromosome.hpp"

namespace run_folder {

// The rule files a --seed-from path stands for: a run folder gives its trials' best rule sets
// in trial order, another folder its *.rules files by name, a file itself.
std::vector<std::filesystem::path> seed_files(const std::vector<std::string>& paths);

// The first `count` distinct rule sets of `files` (read with `skills`, so a rule that does not
// fit is an error naming its file, line and column), in order.
std::vector<brain::RuleSet> unique_seeds(const std::vector<std::filesystem::path>& files,
                                         const brain::SkillSet& skills, int count);

// Each seed `copies` times, seed by seed.
std::vector<ga::Chromosome> seed_population(const std::vector<brain::RuleSet>& seeds, int copies);

// Writes the seeds into a run folder: seeds/NN.rules, and seeds.txt naming their sources.
void record_seeds(const std::filesystem::path& dir, const std::vector<std::filesystem::path>& files,
                  const std::vector<brain::RuleSet>& seeds, const brain::SkillSet& skills);

// The seeds a run folder recorded, in order (none when it has no seeds/ folder).
std::vector<brain::RuleSet> recorded_seeds(const std::filesystem::path& dir, const brain::SkillSet& skills);

}  // namespace run_folder
