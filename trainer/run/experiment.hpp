// An experiment: everything a `trainer evolve` run depends on, read from one YAML file.
// Paths in it (a base experiment, membership functions, simulator configuration) are relative
// to that file. With `base: FILE` an experiment starts from another and changes some keys.
#pragma once

#include <string>

#include "brain/skillset.hpp"
#include "evaluation/simplesoccer_evaluator.hpp"
#include "ga/evolution.hpp"
#include "landscape/walk.hpp"

namespace run {

struct Experiment {
  std::string name;         // from the file name
  int trials = 20;
  std::uint64_t seed = 1;
  ga::GaConfig ga;
  brain::SkillSet skills = brain::SkillSet::chapter4();
  evaluation::SimpleSoccerSetup setup;  // simulator, player, fitness function, games
  std::vector<int> snapshots;           // generations whose population fitness ring is drawn
  int seed_copies = 1;                  // copies of each seed rule set in the first population
  landscape::WalkSettings walk;         // trainer walk: walks, steps (the seed is `seed`)
  std::string membership_text;          // the YAML the membership functions came from
  std::string simulator_text;           // the YAML the simulator configuration came from
};

// The chapter 4 defaults: Table 5 GA settings, the ten Table 2 skills in emulation mode,
// shipped membership functions and simulator configuration.
Experiment default_experiment();

// Throws brain::ConfigError (or simplesoccer::ConfigError) naming the file, key and line.
Experiment load_experiment(const std::string& path);

// The resolved experiment as YAML, with every key explicit; it refers to the membership and
// simulator files by the given names, written beside it.
std::string to_yaml(const Experiment& e, const std::string& membership_file,
                    const std::string& simulator_file);

}  // namespace run
