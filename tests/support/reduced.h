// Unoptimised and sanitizer builds run Eigen, CGAL and the sweeps some hundred times slower than
// Release: there the slow tests run a reduced set of their cases (the first ones, coarser
// sampling), and Release runs them all. One switch for every test that needs it.
#pragma once

namespace grasp::test {

#if !defined(NDEBUG) || defined(__SANITIZE_ADDRESS__)
inline constexpr bool kReduced = true;
#else
inline constexpr bool kReduced = false;
#endif

}  // namespace grasp::test
