// A bounded s-expression reader for rcssserver messages. It never recurses, never reads past
// the text it is given and never allocates once its node buffer has grown to the largest
// message seen, so any datagram (hostile or truncated) is either parsed or rejected.
// Nodes hold views into the parsed text: they are valid while that text and this reader live
// and until the next parse().
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace rcss {

class Sexp;

// One node of a parsed message: a list, an atom (`dash`, `-0.352`) or a quoted string.
class Node {
 public:
  enum class Kind : std::uint8_t { List, Atom, String };
  Node() = default;
  Node(const Sexp* s, std::uint32_t index) : sexp_(s), index_(index) {}

  bool valid() const { return sexp_ != nullptr; }
  Kind kind() const;  // of a valid node
  bool is_list() const { return valid() && kind() == Kind::List; }
  bool is_atom() const { return valid() && kind() == Kind::Atom; }
  bool is_atom(std::string_view word) const { return is_atom() && text() == word; }
  std::string_view text() const;         // atom or string contents (without quotes); empty for lists
  Node first() const;                    // first child of a list, or invalid
  Node next() const;                     // next sibling, or invalid
  Node child(int i) const;               // i-th child, or invalid
  int size() const;                      // number of children
  std::optional<double> number() const;  // an atom that is entirely a number
  std::optional<int> integer() const;    // an atom that is entirely an integer

 private:
  const Sexp* sexp_ = nullptr;
  std::uint32_t index_ = 0;
};

class Sexp {
 public:
  static constexpr int kMaxDepth = 32;
  static constexpr std::size_t kMaxText = 65536;

  // Parses `text` (one datagram; trailing NULs and whitespace are ignored). On success the
  // top-level expressions are the children of root(). On failure error() says why.
  bool parse(std::string_view text);
  Node root() const { return Node(this, 0); }
  Node message() const { return root().first(); }  // the first top-level expression
  std::string_view error() const { return error_; }

 private:
  friend class Node;
  struct Entry {
    Node::Kind kind;
    std::uint32_t first = 0, next = 0, last = 0;  // child/sibling links, 0 = none
    std::string_view text;
  };
  std::uint32_t add(Node::Kind kind, std::string_view text, std::uint32_t parent);
  bool fail(std::string_view why) {
    error_ = why;
    return false;
  }

  std::vector<Entry> nodes_;
  std::string_view error_;
};

// The node accessors are inline: decoders call them for every atom of every message.
inline Node::Kind Node::kind() const { return sexp_->nodes_[index_].kind; }
inline std::string_view Node::text() const {
  return valid() ? sexp_->nodes_[index_].text : std::string_view{};
}

inline Node Node::first() const {
  if (!valid()) return {};
  const std::uint32_t f = sexp_->nodes_[index_].first;
  return f ? Node(sexp_, f) : Node{};
}

inline Node Node::next() const {
  if (!valid()) return {};
  const std::uint32_t n = sexp_->nodes_[index_].next;
  return n ? Node(sexp_, n) : Node{};
}

inline Node Node::child(int i) const {
  Node n = first();
  for (; i > 0 && n.valid(); --i) n = n.next();
  return n;
}

}  // namespace rcss
