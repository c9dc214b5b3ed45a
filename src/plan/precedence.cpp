// Precedence expressions: Table 6.1, the general formulas and the standard form (6.1).
#include "grasp/plan/precedence.h"

#include <utility>
#include <vector>

#include "grasp/model/error.h"

namespace grasp {

// Table 6.1, with F < ? < T: ∧ is the minimum, ∨ the maximum, ¬ swaps T and F.
Truth truth_and(Truth a, Truth b) { return a < b ? a : b; }
Truth truth_or(Truth a, Truth b) { return a < b ? b : a; }
Truth truth_not(Truth a) {
  return a == Truth::t ? Truth::f : a == Truth::f ? Truth::t : Truth::maybe;
}
std::string_view to_string(Truth t) {
  return t == Truth::t ? "T" : t == Truth::f ? "F" : "?";
}

struct PeFormula::Node {
  Kind kind = Kind::maybe;
  int part = -1;
  std::vector<PeFormula> operands;
};

PeFormula PeFormula::atom(int part) {
  auto n = std::make_shared<Node>();
  n->kind = Kind::atom;
  n->part = part;
  return PeFormula(std::move(n));
}
PeFormula PeFormula::maybe() {
  auto n = std::make_shared<Node>();
  n->kind = Kind::maybe;
  return PeFormula(std::move(n));
}
PeFormula PeFormula::negation(PeFormula f) {
  auto n = std::make_shared<Node>();
  n->kind = Kind::negation;
  n->operands.push_back(std::move(f));
  return PeFormula(std::move(n));
}
PeFormula PeFormula::conjunction(std::vector<PeFormula> operands) {
  auto n = std::make_shared<Node>();
  n->kind = Kind::conjunction;
  n->operands = std::move(operands);
  return PeFormula(std::move(n));
}
PeFormula PeFormula::disjunction(std::vector<PeFormula> operands) {
  auto n = std::make_shared<Node>();
  n->kind = Kind::disjunction;
  n->operands = std::move(operands);
  return PeFormula(std::move(n));
}

PeFormula::Kind PeFormula::kind() const { return node_->kind; }
int PeFormula::part() const { return node_->part; }
const std::vector<PeFormula>& PeFormula::operands() const { return node_->operands; }

Truth PeFormula::evaluate(const PartSet& present) const {
  switch (node_->kind) {
    case Kind::atom:
      return present.contains(node_->part) ? Truth::t : Truth::f;
    case Kind::maybe:
      return Truth::maybe;
    case Kind::negation:
      return truth_not(node_->operands[0].evaluate(present));
    case Kind::conjunction: {
      Truth v = Truth::t;
      for (const PeFormula& f : node_->operands) v = truth_and(v, f.evaluate(present));
      return v;
    }
    case Kind::disjunction: {
      Truth v = Truth::f;
      for (const PeFormula& f : node_->operands) v = truth_or(v, f.evaluate(present));
      return v;
    }
  }
  return Truth::maybe;
}

std::string PeFormula::to_string(const std::vector<std::string>& names) const {
  switch (node_->kind) {
    case Kind::atom: {
      const int i = node_->part;
      return "P[" + (i >= 0 && i < static_cast<int>(names.size()) ? names[i] : std::to_string(i)) +
             "]";
    }
    case Kind::maybe:
      return "?";
    case Kind::negation:
      return "¬" + node_->operands[0].to_string(names);
    case Kind::conjunction:
    case Kind::disjunction: {
      const bool conj = node_->kind == Kind::conjunction;
      if (node_->operands.empty()) return conj ? "T" : "F";
      if (node_->operands.size() == 1) return node_->operands[0].to_string(names);
      std::string out = "(";
      for (std::size_t k = 0; k < node_->operands.size(); ++k) {
        if (k > 0) out += conj ? " ∧ " : " ∨ ";
        out += node_->operands[k].to_string(names);
      }
      return out + ")";
    }
  }
  return "?";
}

PrecedenceExpression::PrecedenceExpression(int part, int universe)
    : part_(part), absent_(universe) {
  if (part < 0 || part >= universe) throw Error("precedence expression: part out of range");
}

void PrecedenceExpression::add_blocking_clause(PartSet parts) {
  if (parts.universe() != absent_.universe())
    throw Error("precedence expression: part set of another assembly");
  has_blocking_ = true;
  // Absorption, (a ∨ b) ∧ a = a: a clause that holds whenever another does is dropped, so that
  // the text and the evaluation carry each condition once. The value never changes.
  for (const PartSet& c : clauses_)
    if (c.is_subset_of(parts)) return;
  std::erase_if(clauses_, [&](const PartSet& c) { return parts.is_subset_of(c); });
  clauses_.push_back(std::move(parts));
}

void PrecedenceExpression::add_blocking_absence(const PartSet& parts) {
  if (parts.universe() != absent_.universe())
    throw Error("precedence expression: part set of another assembly");
  has_blocking_ = true;
  absent_ |= parts;
}

void PrecedenceExpression::set_blocking() { has_blocking_ = true; }

void PrecedenceExpression::add_sufficient(PartSet absent, Motion motion, bool part_moves) {
  const int n = absent_.universe();
  add_sufficient({std::move(absent), std::move(motion), part_moves, PartSet(n), PartSet(n)});
}

void PrecedenceExpression::add_sufficient(Sufficient term) {
  const int n = absent_.universe();
  if (term.absent.universe() != n || term.all_of.universe() != n || term.one_of.universe() != n)
    throw Error("precedence expression: part set of another assembly");
  // "one of" is implied when one of its parts is required anyway.
  if (term.one_of.intersects(term.all_of)) term.one_of = PartSet(n);
  // A term with the condition of an earlier one is never the one that holds first: dropped.
  for (const Sufficient& t : sufficient_)
    if (t.absent == term.absent && t.all_of == term.all_of && t.one_of == term.one_of) return;
  sufficient_.push_back(std::move(term));
}

PeValue PrecedenceExpression::evaluate(const PartSet& present) const {
  for (std::size_t k = 0; k < sufficient_.size(); ++k)
    if (sufficient_[k].holds(present)) return {Truth::t, static_cast<int>(k)};
  if (!has_blocking_ || absent_.intersects(present)) return {};
  for (const PartSet& c : clauses_)
    if (!c.intersects(present)) return {};
  return {Truth::f, -1};
}

PeFormula PrecedenceExpression::to_formula() const {
  std::vector<PeFormula> terms;
  if (has_blocking_) {
    // B = ∧ clauses (∨ of atoms) ∧ ∧ ¬P_x for the parts that must be absent.
    std::vector<PeFormula> b;
    for (const PartSet& c : clauses_) {
      std::vector<PeFormula> atoms;
      c.for_each([&](int i) { atoms.push_back(PeFormula::atom(i)); });
      b.push_back(PeFormula::disjunction(std::move(atoms)));
    }
    absent_.for_each([&](int i) { b.push_back(PeFormula::negation(PeFormula::atom(i))); });
    terms.push_back(PeFormula::conjunction(
        {PeFormula::maybe(), PeFormula::negation(PeFormula::conjunction(std::move(b)))}));
  } else {
    terms.push_back(PeFormula::maybe());  // (? ∧ T)
  }
  for (const Sufficient& s : sufficient_) {
    // ∧ P_k (all_of) ∧ ∨ P_j (one_of, when given) ∧ ¬∨ P_i (absent); one factor alone unwrapped.
    std::vector<PeFormula> factors;
    s.all_of.for_each([&](int i) { factors.push_back(PeFormula::atom(i)); });
    if (!s.one_of.empty()) {
      std::vector<PeFormula> any;
      s.one_of.for_each([&](int i) { any.push_back(PeFormula::atom(i)); });
      factors.push_back(PeFormula::disjunction(std::move(any)));
    }
    std::vector<PeFormula> atoms;
    s.absent.for_each([&](int i) { atoms.push_back(PeFormula::atom(i)); });
    PeFormula none = PeFormula::negation(PeFormula::disjunction(std::move(atoms)));
    if (factors.empty()) {
      terms.push_back(std::move(none));
    } else {
      if (!s.absent.empty()) factors.push_back(std::move(none));
      terms.push_back(PeFormula::conjunction(std::move(factors)));
    }
  }
  return PeFormula::disjunction(std::move(terms));
}

std::string PrecedenceExpression::to_string(const std::vector<std::string>& names) const {
  return to_formula().to_string(names);
}

}  // namespace grasp
