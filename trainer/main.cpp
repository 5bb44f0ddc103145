// The trainer command line.
#include <CLI/CLI.hpp>

#include <iostream>

#include "rules_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Evolve, play and study fuzzy rule-based soccer players"};
  app.require_subcommand(1);

  trainer::RulesOptions rules;
  CLI::App* rules_cmd = app.add_subcommand("rules", "Read a rule set: print it, export it, or try it");
  rules_cmd->add_option("action", rules.action, "print | fll | decide")
      ->required()
      ->check(CLI::IsMember({"print", "fll", "decide"}));
  rules_cmd->add_option("file", rules.file, "rule set file")->required();
  rules_cmd->add_option("--skillset", rules.skillset, "YAML skill set the rules must fit");
  rules_cmd->add_flag("--native", rules.native, "native mode (Dash and Kick take a direction)");
  rules_cmd->add_option("--membership", rules.membership, "YAML membership functions");
  rules_cmd->add_flag("--robocup", rules.robocup, "use the RoboCup (metres) membership defaults");
  rules_cmd->add_option("--ball", rules.ball, "decide: ball DISTANCE,DIRECTION or none")->default_str("none");
  rules_cmd->add_option("--goal", rules.goal, "decide: goal DISTANCE,DIRECTION or none")->default_str("none");

  CLI11_PARSE(app, argc, argv);
  try {
    if (rules_cmd->parsed()) return trainer::run_rules(rules);
  } catch (const std::exception& e) {
    std::cerr << "trainer: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
