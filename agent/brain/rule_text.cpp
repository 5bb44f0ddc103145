#include "brain/rule_text.hpp"

#include <cctype>
#include <sstream>

#include "brain/text_io.hpp"

namespace brain {
namespace {

struct Token {
  std::string_view text;  // empty at the end of the input
  int line = 1;
  int column = 1;
  bool end() const { return text.empty(); }
};

class Lexer {
 public:
  explicit Lexer(std::string_view text) : text_(text) { advance(); }
  const Token& peek() const { return current_; }
  Token take() {
    Token t = current_;
    advance();
    return t;
  }

 private:
  void advance() {
    skip_space_and_comments();
    current_ = Token{{}, line_, column_};
    if (pos_ >= text_.size()) return;
    const std::size_t start = pos_;
    if (text_[pos_] == '(' || text_[pos_] == ')') {
      step();
    } else if (is_word_char(text_[pos_])) {
      while (pos_ < text_.size() && is_word_char(text_[pos_])) step();
    } else {
      step();  // a stray character is a token of its own, reported by the parser
    }
    current_.text = text_.substr(start, pos_ - start);
  }
  void skip_space_and_comments() {
    while (pos_ < text_.size()) {
      if (text_[pos_] == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') step();
      } else if (std::isspace(static_cast<unsigned char>(text_[pos_]))) {
        step();
      } else {
        return;
      }
    }
  }
  static bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
  void step() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
  Token current_;
};

bool is_keyword(const Token& t, std::string_view keyword) {
  if (t.text.size() != keyword.size()) return false;
  for (std::size_t i = 0; i < keyword.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(t.text[i])) != keyword[i]) return false;
  return true;
}

std::string describe(const Token& t) {
  return t.end() ? std::string("the end of the file") : "'" + printable(t.text, 60) + "'";
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& source, const SkillSet& skills)
      : lexer_(text), source_(source), skills_(skills) {}

  RuleSet rule_set() {
    RuleSet out;
    std::size_t premises = 0;
    while (!lexer_.peek().end()) {
      const Token start = lexer_.peek();
      out.rules.push_back(rule());
      premises += out.rules.back().premises.size();
      if (premises > kMaxPremises)
        fail(start, "the rule set grows past " + std::to_string(kMaxPremises) +
                        " premises, the most a player takes");
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const Token& at, const std::string& message) const {
    throw ParseError(source_, at.line, at.column, message);
  }
  void expect(std::string_view keyword, const std::string& what) {
    Token t = lexer_.take();
    if (!is_keyword(t, keyword)) fail(t, "expected " + what + ", got " + describe(t));
  }

  Rule rule() {
    expect("if", "'if' to start a rule");
    Rule r;
    disjunction(r.premises);
    expect("then", "'and', 'or' or 'then'");
    r.consequent = consequent();
    return r;
  }

  // disjunction := conjunction ('or' conjunction)*
  void disjunction(std::vector<Premise>& out) {
    conjunction(out, 0);
    while (is_keyword(lexer_.peek(), "or")) {
      lexer_.take();
      out.back().next = Connector::Or;
      conjunction(out, 0);
    }
  }

  // conjunction := item ('and' item)*,  item := premise | '(' conjunction ')'
  void conjunction(std::vector<Premise>& out, int depth) {
    item(out, depth);
    while (is_keyword(lexer_.peek(), "and")) {
      lexer_.take();
      out.back().next = Connector::And;
      item(out, depth);
    }
  }

  void item(std::vector<Premise>& out, int depth) {
    if (lexer_.peek().text != "(") {
      out.push_back(premise());
      return;
    }
    const Token open = lexer_.take();
    if (depth >= kMaxNesting) fail(open, "parentheses nested deeper than " + std::to_string(kMaxNesting));
    conjunction(out, depth + 1);
    Token close = lexer_.take();
    if (is_keyword(close, "or"))
      fail(close,
           "'or' inside parentheses cannot be written as a flat rule: parentheses may "
           "only group premises joined by 'and'");
    if (close.text != ")") fail(close, "expected 'and' or ')', got " + describe(close));
  }

  Premise premise() {
    Premise p;
    Token object = lexer_.take();
    auto o = parse_object(object.text);
    if (!o) fail(object, "expected a premise object (Ball or Goal), got " + describe(object));
    p.object = *o;
    expect("is", "'is' after " + describe(object));
    if (is_keyword(lexer_.peek(), "not")) {
      lexer_.take();
      p.negated = true;
    }
    Token set = lexer_.take();
    auto t = parse_term(set.text);
    if (!t)
      fail(set,
           "expected a distance set (At ... VeryFar), a direction set (Left180 ... "
           "Right180) or Visible, got " +
               describe(set));
    if (*t == Term::Visible && p.object != Object::Ball) fail(set, "only the Ball can be Visible or not");
    if (!skills_.allows(*t)) fail(set, "the Visible premise is not in this skill set");
    p.term = *t;
    return p;
  }

  Consequent consequent() {
    Token action = lexer_.take();
    auto a = parse_action(action.text);
    if (!a) fail(action, "expected an action (Turn, Dash, Kick, ...), got " + describe(action));
    Consequent c;
    c.action = *a;
    if (auto d = parse_direction(lexer_.peek().text)) {
      c.direction = d;
      Token t = lexer_.take();
      if (!skills_.allows(*d)) fail(t, "the direction " + describe(t) + " is not in this skill set");
    }
    if (auto p = parse_power(lexer_.peek().text)) {
      c.power = p;
      lexer_.take();
    }
    if (std::string why = violation(c, skills_); !why.empty()) fail(action, why);
    return c;
  }

  Lexer lexer_;
  const std::string& source_;
  const SkillSet& skills_;
};

// A premise list split into its AND-groups (the terms of the sum of products).
std::vector<std::vector<Premise>> disjuncts(const std::vector<Premise>& premises) {
  std::vector<std::vector<Premise>> out(1);
  for (std::size_t i = 0; i < premises.size(); ++i) {
    out.back().push_back(premises[i]);
    if (premises[i].next == Connector::Or && i + 1 < premises.size()) out.emplace_back();
  }
  return out;
}

std::string conjunction_text(const std::vector<Premise>& group) {
  std::string s;
  for (std::size_t i = 0; i < group.size(); ++i) {
    if (i) s += " and ";
    s += to_text(group[i]);
  }
  return s;
}

}  // namespace

ParseError::ParseError(const std::string& source, int line, int column, const std::string& message)
    : std::runtime_error(source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message),
      line_(line),
      column_(column) {}

RuleSet parse_rules(std::string_view text, const std::string& source, const SkillSet& skills) {
  return Parser(text, source, skills).rule_set();
}

RuleSet load_rules(const std::string& path, const SkillSet& skills) {
  return parse_rules(read_text_file(path, "rule set file", kMaxRuleFileBytes), path, skills);
}

std::string to_text(const Premise& p) {
  std::string s(word(p.object));
  s += p.negated ? " is not " : " is ";
  s += word(p.term);
  return s;
}

std::string to_text(const Consequent& c) {
  std::string s(word(c.action));
  if (c.direction) (s += ' ') += word(*c.direction);
  if (c.power) (s += ' ') += word(*c.power);
  return s;
}

std::string to_text(const Rule& rule) {
  const auto groups = disjuncts(rule.premises);
  if (groups.size() == 1)
    return "if " + conjunction_text(groups[0]) + " then " + to_text(rule.consequent) + "\n";
  std::string s;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string body = conjunction_text(groups[i]);
    s += (i == 0 ? "if " : "   ");
    s += groups[i].size() > 1 ? "(" + body + ")" : body;
    s += (i + 1 < groups.size() ? " or\n" : "\n");
  }
  return s + "then " + to_text(rule.consequent) + "\n";
}

std::string to_text(const RuleSet& rules) {
  std::string s;
  for (std::size_t i = 0; i < rules.rules.size(); ++i) {
    if (i) s += '\n';
    s += to_text(rules.rules[i]);
  }
  return s;
}

}  // namespace brain
