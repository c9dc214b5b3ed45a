// Precedence expressions (thesis ch. 6, Def. 6.1): why a part could or could not be removed,
// as a formula over the propositions "part i is present" in the three-valued calculus of
// Table 6.1 (T, F and ? for "maybe"), so that later subassemblies reuse a geometric answer
// instead of asking the geometry again.
//
//   grasp::PrecedenceExpression e(cargo);                      // E = (? ∧ ¬B) ∨ S, form (6.1)
//   e.add_blocking_clause(PartSet::of(n, {box}));              // B: box present ...
//   e.add_blocking_clause(PartSet::of(n, {lid}));              //    ... and lid present
//   e.add_sufficient(PartSet::of(n, {lid}), Motion::translation({-1, 0, 0}));  // S: lid absent
//   grasp::PeValue v = e.evaluate(subassembly);                // T (with the motion), F or ?
//   std::string text = e.to_string(names);  // "(? ∧ ¬(P[box] ∧ P[lid])) ∨ ¬P[lid]"
//
// Every expression is kept in the standard form (6.1), E = (? ∧ N) ∨ S, with the necessary
// condition N = ¬B and B, the "blocked" condition, a conjunction of clauses "one of these parts
// is present" and of "none of these parts is present", and the sufficient condition S a
// disjunction of terms "none of these parts is present, all of those are, and one of a third
// set is", each with the motion it certifies.
// Evaluation is a few word operations per clause on the part sets (no allocation): T when some
// sufficient term holds, F when B holds, ? otherwise. A missing B (no necessary condition known)
// is N = T: the expression is never F.
//
// The general formulas of Def. 6.1 (atoms, ?, ¬, ∧, ∨) are here too, evaluated by Table 6.1
// directly: the standard form's to_formula() is the test oracle of its bit evaluation, and the
// readable text of the emitted expressions.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "grasp/model/motion.h"
#include "grasp/model/part_set.h"

namespace grasp {

// A truth value of Table 6.1.
enum class Truth : std::uint8_t { f, maybe, t };
[[nodiscard]] Truth truth_and(Truth a, Truth b);
[[nodiscard]] Truth truth_or(Truth a, Truth b);
[[nodiscard]] Truth truth_not(Truth a);
[[nodiscard]] std::string_view to_string(Truth t);  // "T", "?", "F"

// A formula of Def. 6.1: an atom P_i, the constant ?, or ¬, ∧, ∨ of formulas (∧ and ∨ of any
// number of operands; the empty ∧ is T and the empty ∨ is F, as in (6.1)). Immutable, shared.
class PeFormula {
 public:
  enum class Kind : std::uint8_t { atom, maybe, negation, conjunction, disjunction };
  [[nodiscard]] static PeFormula atom(int part);
  [[nodiscard]] static PeFormula maybe();
  [[nodiscard]] static PeFormula negation(PeFormula f);
  [[nodiscard]] static PeFormula conjunction(std::vector<PeFormula> operands);
  [[nodiscard]] static PeFormula disjunction(std::vector<PeFormula> operands);

  [[nodiscard]] Kind kind() const;
  [[nodiscard]] int part() const;  // the atom's part
  [[nodiscard]] const std::vector<PeFormula>& operands() const;
  // The value under the truth assignment of a subassembly: P_i is T exactly when i ∈ present.
  [[nodiscard]] Truth evaluate(const PartSet& present) const;
  // "P[name]", "?", "¬…", "(… ∧ …)", "(… ∨ …)"; an empty ∧ prints "T", an empty ∨ "F".
  [[nodiscard]] std::string to_string(const std::vector<std::string>& names) const;

 private:
  struct Node;
  explicit PeFormula(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
  std::shared_ptr<const Node> node_;
};

// What evaluating a precedence expression in a subassembly says.
struct PeValue {
  Truth truth = Truth::maybe;
  // When T: the sufficient term that holds (its index), whose motion removes the part.
  int sufficient = -1;
};

class PrecedenceExpression {
 public:
  // One sufficient term: when none of `absent` is present, all of `all_of` are, and (unless it
  // is empty) one of `one_of` is, the part leaves by `motion` (`part_moves`: the motion is the
  // part's; otherwise it is the rest's, away from the part).
  struct Sufficient {
    PartSet absent;
    Motion motion;
    bool part_moves = true;
    PartSet all_of;
    PartSet one_of;
    [[nodiscard]] bool holds(const PartSet& present) const {
      return !absent.intersects(present) && all_of.is_subset_of(present) &&
             (one_of.empty() || one_of.intersects(present));
    }
  };

  // The expression for `part`, over `universe` parts: ? until conditions are added.
  PrecedenceExpression(int part, int universe);

  // B gains the clause "one of `parts` is present" (and the expression a necessary condition).
  void add_blocking_clause(PartSet parts);
  // B gains "none of `parts` is present".
  void add_blocking_absence(const PartSet& parts);
  // Marks B present with no clause yet: B = T, the expression is F unless a sufficient term
  // holds (a part fixed to the rest in every subassembly would be this).
  void set_blocking();
  // S gains a term "none of `absent` present" (all_of and one_of empty).
  void add_sufficient(PartSet absent, Motion motion, bool part_moves = true);
  void add_sufficient(Sufficient term);

  [[nodiscard]] int part() const { return part_; }
  [[nodiscard]] bool has_blocking() const { return has_blocking_; }
  [[nodiscard]] const std::vector<PartSet>& blocking_clauses() const { return clauses_; }
  [[nodiscard]] const PartSet& blocking_absent() const { return absent_; }
  [[nodiscard]] const std::vector<Sufficient>& sufficient() const { return sufficient_; }

  // The value in the subassembly `present` (a set over the same universe): T when a sufficient
  // term holds, else F when B holds, else ?. Word operations only.
  [[nodiscard]] PeValue evaluate(const PartSet& present) const;
  // The same expression as a general formula, (? ∧ ¬B) ∨ S1 ∨ S2 ∨ …, with B and each Si
  // spelled out in atoms.
  [[nodiscard]] PeFormula to_formula() const;
  [[nodiscard]] std::string to_string(const std::vector<std::string>& names) const;

 private:
  int part_;
  bool has_blocking_ = false;
  std::vector<PartSet> clauses_;
  PartSet absent_;
  std::vector<Sufficient> sufficient_;
};

}  // namespace grasp
