// One arc of a directional blocking graph (thesis §4.1): moving part `moving` collides with still
// part `still` when it travels along a given motion. Found by the sweeps (VALID-MOTION), kept by
// SEPARABLE's answers, read by the blocking-graph methods and the reports.
#pragma once

namespace grasp {

struct BlockingPair {
  int moving = -1;
  int still = -1;
  friend bool operator==(const BlockingPair&, const BlockingPair&) = default;
};

}  // namespace grasp
