// An experiment: everything a `trainer evolve` run depends on, read from one YAML file.
// Paths in it (a base experiment, membership functions, simulator configuration) are relative
// to that file. With `base: FILE` an experiment starts from another and changes some keys.
#pragma once

#include <string>

#include "brain/skillset.hpp"
#include "evaluation/simplesoccer_evaluator.hpp"
#include "ga/evolution.hpp"
#include "landscape/walk.hpp"
#include "profile/profile.hpp"
#include "robocup/evaluator.hpp"

namespace experiment {

// Evaluation on rcssserver (`environment: robocup`, thesis chapter 5).
struct RoboCupSettings {
  std::string server;           // rcssserver binary; empty: $RCSSSERVER
  int servers = 0;              // servers in parallel; 0: one per core
  robocup::EpisodeRules rules;  // Table 8
  int watchdog_ms = 1500;       // a server silent this long is restarted
  std::string options_text;     // server options, server-configs/training.options by default
};

struct Experiment {
  std::string name;  // from the file name
  int trials = 20;
  std::uint64_t seed = 1;
  ga::GaConfig ga;
  brain::SkillSet skills = brain::SkillSet::chapter4();
  brain::Environment environment = brain::Environment::SimpleSoccer;
  evaluation::SimpleSoccerSetup setup;  // simulator, player, fitness function, games
  RoboCupSettings robocup;
  std::vector<int> snapshots;      // generations whose population fitness ring is drawn
  int seed_copies = 1;             // copies of each seed rule set in the first population
  landscape::WalkSettings walk;    // trainer walk: walks, steps (the seed is `seed`)
  std::string membership_text;     // the YAML the membership functions came from
  bool default_membership = true;  // the shipped functions of the environment
  std::string simulator_text;      // the YAML the simulator configuration came from
};

// The chapter 4 defaults: Table 5 GA settings, the ten Table 2 skills in emulation mode,
// shipped membership functions and simulator configuration.
Experiment default_experiment();

// Switches the environment; shipped membership functions follow it, and on rcssserver the
// SimpleSoccer fitness (Eq 7) becomes the RoboCup one (Eq 6).
void set_environment(Experiment& e, brain::Environment env);

// The player profile of the experiment's player section, as rule files the run writes carry it,
// with the SimpleSoccer it evolves in (world None for an experiment on rcssserver).
profile::Profile player_profile(const Experiment& e);
// Plays `p`, the profile of rule file `source`, instead of the experiment's player section;
// returns a warning line for each key on which they differed.
std::vector<std::string> apply_profile(Experiment& e, const profile::Profile& p, const std::string& source);

// The evaluator setup of a RoboCup experiment; `servers` > 0 overrides the experiment's.
robocup::RoboCupSetup robocup_setup(const Experiment& e, int servers = 0);

// Throws brain::ConfigError (or simplesoccer::ConfigError) naming the file, key and line.
Experiment load_experiment(const std::string& path);
// The same from the file's text; `path` places its relative file names and gives its name.
Experiment parse_experiment(std::string_view text, const std::string& path);

// The resolved experiment as YAML, with every key explicit; it refers to the membership and
// simulator files (and for RoboCup the server options file) by the given names, written beside it.
// Written by YAML::Emitter, so that every string (the server's path, the file names) reads back
// as it was, whatever YAML syntax it holds.
std::string to_yaml(const Experiment& e, const std::string& membership_file,
                    const std::string& simulator_file, const std::string& options_file = "server.options");

}  // namespace experiment
