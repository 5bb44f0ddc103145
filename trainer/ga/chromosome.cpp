#include "ga/chromosome.hpp"

#include <sstream>
#include <stdexcept>

namespace ga {

Alphabet::Alphabet(const brain::SkillSet& skills) {
  using namespace brain;
  for (Object o : {Object::Ball, Object::Goal, Object::Opponent})
    for (bool negated : {false, true})
      for (int t = 0; t < kTermCount; ++t) {
        const auto term = static_cast<Term>(t);
        if (!skills.allows(o) || (term == Term::Visible && (o != Object::Ball || !skills.allows(term))))
          continue;
        premises.push_back({o, negated, term, Connector::And});
      }
  for (int a = 0; a < kActionCount; ++a) {
    const auto action = static_cast<Action>(a);
    if (!skills.allows(action)) continue;
    const Signature sig = signature(action, skills.mode);
    std::vector<std::optional<Direction>> directions{std::nullopt};
    if (sig.direction) {
      directions.clear();
      for (int d = 0; d < kConsequentDirectionCount; ++d)
        if (skills.allows(static_cast<Direction>(d))) directions.push_back(static_cast<Direction>(d));
    }
    std::vector<std::optional<Power>> powers{std::nullopt};
    if (sig.power) {
      powers.clear();
      for (int p = 0; p < kPowerCount; ++p) powers.push_back(static_cast<Power>(p));
    }
    for (const auto& d : directions)
      for (const auto& p : powers) consequents.push_back({action, d, p});
  }
}

brain::Premise random_premise(Rng& rng, const Alphabet& alphabet) {
  brain::Premise p = alphabet.premises[uniform_below(rng, alphabet.premises.size())];
  p.next = chance(rng, 0.5) ? brain::Connector::And : brain::Connector::Or;
  return p;
}

brain::Consequent random_consequent(Rng& rng, const Alphabet& alphabet) {
  return alphabet.consequents[uniform_below(rng, alphabet.consequents.size())];
}

Chromosome random_chromosome(Rng& rng, const Alphabet& alphabet, int max_length, double premise_probability) {
  const int length = uniform_int(rng, 2, max_length);
  Chromosome c;
  c.reserve(static_cast<std::size_t>(length));
  for (int i = 0; i + 1 < length; ++i) {
    if (chance(rng, premise_probability))
      c.emplace_back(random_premise(rng, alphabet));
    else
      c.emplace_back(random_consequent(rng, alphabet));
  }
  c.emplace_back(random_consequent(rng, alphabet));
  return c;
}

brain::RuleSet decode(const Chromosome& chromosome) {
  brain::RuleSet out;
  brain::Rule rule;
  for (const Gene& g : chromosome) {
    if (const auto* p = std::get_if<brain::Premise>(&g)) {
      rule.premises.push_back(*p);
      continue;
    }
    if (!rule.premises.empty()) {
      rule.premises.back().next = brain::Connector::And;  // the connector before THEN is unused
      rule.consequent = std::get<brain::Consequent>(g);
      out.rules.push_back(std::move(rule));
    }
    rule = {};
  }
  return out;
}

Chromosome encode(const brain::RuleSet& rules) {
  Chromosome c;
  for (const brain::Rule& r : rules.rules) {
    for (const brain::Premise& p : r.premises) c.emplace_back(p);
    c.emplace_back(r.consequent);
  }
  return c;
}

Shape shape(const Chromosome& chromosome) {
  Shape s;
  bool premises = false;
  for (const Gene& g : chromosome) {
    if (!is_consequent(g)) {
      premises = true;
      continue;
    }
    ++s.rules;
    if (premises) ++s.valid_rules;
    premises = false;
  }
  return s;
}

std::string gene_text(const Gene& gene) {
  using namespace brain;
  std::string s;
  if (const auto* p = std::get_if<Premise>(&gene)) {
    s = "P " + std::string(word(p->object)) + (p->negated ? " not " : " is ") + std::string(word(p->term)) +
        " " + std::string(word(p->next));
    return s;
  }
  const auto& c = std::get<Consequent>(gene);
  s = "C " + std::string(word(c.action));
  s += " " + (c.direction ? std::string(word(*c.direction)) : std::string("-"));
  s += " " + (c.power ? std::string(word(*c.power)) : std::string("-"));
  return s;
}

Gene parse_gene(const std::string& line, const std::string& where) {
  using namespace brain;
  std::istringstream in(line);
  std::vector<std::string> t;
  for (std::string word; in >> word;) t.push_back(word);
  const auto bad = [&] { return std::runtime_error(where + ": malformed gene '" + line + "'"); };
  if (t.size() == 5 && t[0] == "P") {
    const auto object = parse_object(t[1]);
    const auto term = parse_term(t[3]);
    if (!object || !term || (t[2] != "is" && t[2] != "not") || (t[4] != "and" && t[4] != "or")) throw bad();
    return Premise{*object, t[2] == "not", *term, t[4] == "and" ? Connector::And : Connector::Or};
  }
  if (t.size() != 4 || t[0] != "C") throw bad();
  const auto action = parse_action(t[1]);
  const auto direction = t[2] == "-" ? std::optional<Direction>() : parse_direction(t[2]);
  const auto power = t[3] == "-" ? std::optional<Power>() : parse_power(t[3]);
  if (!action || (t[2] != "-" && !direction) || (t[3] != "-" && !power)) throw bad();
  return Consequent{*action, direction, power};
}

}  // namespace ga
