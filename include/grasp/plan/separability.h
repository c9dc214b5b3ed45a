// The test of one proposed disassembly operation (SEPARABLE, thesis §3.2.4 fig. 3.10), as an
// interface so that the planner core needs no geometry: the geometric implementation lives
// with the motion and sweep modules; tests use mocks.
//
//   grasp::FunctionSeparability sep([](const grasp::PartSet& a, const grasp::PartSet& b) {
//     return grasp::Separation::yes(grasp::Motion::translation({0, 0, 1}), grasp::MovingSide::first);
//   });
#pragma once

#include <functional>
#include <string>
#include <utility>

#include "grasp/model/part_set.h"
#include "grasp/motion/motion.h"

namespace grasp {

enum class MovingSide { first, second };

// The answer for one partitioning: separable with a motion of one side, or not, with a reason.
struct Separation {
  bool separable = false;
  Motion motion;               // when separable: the motion of `moving`
  MovingSide moving = MovingSide::first;   // which of the two sets travels away
  std::string reason;          // why not (or how it was decided)

  [[nodiscard]] static Separation yes(Motion m, MovingSide moving, std::string reason = {}) {
    return {true, std::move(m), moving, std::move(reason)};
  }
  [[nodiscard]] static Separation no(std::string reason) {
    return {false, Motion{}, MovingSide::first, std::move(reason)};
  }
};

class SeparabilityTest {
 public:
  virtual ~SeparabilityTest() = default;
  // Can `first` and `second` (disjoint, non-empty) be taken apart in one operation?
  [[nodiscard]] virtual Separation test(const PartSet& first, const PartSet& second) = 0;
};

// Adapts a function object.
class FunctionSeparability final : public SeparabilityTest {
 public:
  using Function = std::function<Separation(const PartSet&, const PartSet&)>;
  explicit FunctionSeparability(Function f) : f_(std::move(f)) {}
  [[nodiscard]] Separation test(const PartSet& first, const PartSet& second) override {
    return f_(first, second);
  }

 private:
  Function f_;
};

}  // namespace grasp
