// The counting shell of every SeparabilityTest.
#include "grasp/plan/separability.h"

namespace grasp {

std::string_view to_string(SeparationStage stage) {
  switch (stage) {
    case SeparationStage::fixed_pair:
      return "fixed pair";
    case SeparationStage::constrained:
      return "constrained";
    case SeparationStage::local_freedom:
      return "local freedom";
    case SeparationStage::sweep:
      return "sweep";
    case SeparationStage::rotation_exit:
      return "rotation exit";
    case SeparationStage::path_planner:
      return "path planner";
    case SeparationStage::other:
      return "other";
  }
  return "?";
}

Separation SeparabilityTest::test(const PartSet& first, const PartSet& second) {
  ++counts_.calls;
  Separation s = decide(first, second);
  switch (s.stage) {
    case SeparationStage::fixed_pair:
      ++counts_.fixed_pruned;
      break;
    case SeparationStage::constrained:
      ++counts_.constrained_pruned;
      break;
    case SeparationStage::local_freedom:
      ++counts_.locally_fixed;
      break;
    default:
      break;
  }
  return s;
}

SeparableStats SeparabilityTest::stats() const {
  SeparableStats s;
  extra_stats(s);
  s.calls = counts_.calls;
  s.fixed_pruned = counts_.fixed_pruned;
  s.constrained_pruned = counts_.constrained_pruned;
  s.locally_fixed = counts_.locally_fixed;
  return s;
}

}  // namespace grasp
