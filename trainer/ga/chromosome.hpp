// The messy-coded chromosome (thesis 4.5, Figures 27-28): a variable-length vector of premise
// and consequent genes. A consequent gene ends a rule; premises after the last consequent
// belong to no rule; a rule without premises is invalid and dropped.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "brain/rule.hpp"
#include "brain/skillset.hpp"
#include "ga/random.hpp"

namespace ga {

using Gene = std::variant<brain::Premise, brain::Consequent>;
using Chromosome = std::vector<Gene>;

inline bool is_consequent(const Gene& g) { return std::holds_alternative<brain::Consequent>(g); }

// The alleles a skill set allows (thesis 4.5 value ranges, restricted as in Table 13).
struct Alphabet {
  std::vector<brain::Premise> premises;  // connector left And; drawn separately
  std::vector<brain::Consequent> consequents;
  explicit Alphabet(const brain::SkillSet& skills);
};

brain::Premise random_premise(Rng& rng, const Alphabet& alphabet);
brain::Consequent random_consequent(Rng& rng, const Alphabet& alphabet);

// Random initialisation of thesis 7.3: length uniform in [2, max_length], each gene a premise
// with probability `premise_probability`, the last gene forced to be a consequent.
Chromosome random_chromosome(Rng& rng, const Alphabet& alphabet, int max_length,
                             double premise_probability = 0.95);

brain::RuleSet decode(const Chromosome& chromosome);

// The chromosome of a rule set: each rule's premises, then its consequent (decode inverts it).
Chromosome encode(const brain::RuleSet& rules);

// Rule-set facts of a chromosome: rules (consequent genes) and valid rules (with premises).
struct Shape {
  int rules = 0;
  int valid_rules = 0;
};
Shape shape(const Chromosome& chromosome);

// One gene as a line of text, for checkpoints: "P Ball not Near or" or "C Dash - Low".
std::string gene_text(const Gene& gene);
// Throws std::runtime_error naming `where` on a malformed line.
Gene parse_gene(const std::string& line, const std::string& where);

}  // namespace ga
