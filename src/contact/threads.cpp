#include "grasp/contact/threads.h"

#include <array>
#include <cmath>

namespace grasp {
namespace {

constexpr double kInch = 25.4;

constexpr std::array kThreads = {
    // ISO metric, coarse then fine pitches.
    ThreadSize{"M1.6", 1.6, 0.35},       ThreadSize{"M2", 2.0, 0.4},
    ThreadSize{"M2.5", 2.5, 0.45},       ThreadSize{"M3", 3.0, 0.5},
    ThreadSize{"M4", 4.0, 0.7},          ThreadSize{"M5", 5.0, 0.8},
    ThreadSize{"M6", 6.0, 1.0},          ThreadSize{"M8", 8.0, 1.25},
    ThreadSize{"M8x1", 8.0, 1.0},        ThreadSize{"M10", 10.0, 1.5},
    ThreadSize{"M10x1.25", 10.0, 1.25},  ThreadSize{"M10x1", 10.0, 1.0},
    ThreadSize{"M12", 12.0, 1.75},       ThreadSize{"M12x1.5", 12.0, 1.5},
    ThreadSize{"M12x1.25", 12.0, 1.25},  ThreadSize{"M14", 14.0, 2.0},
    ThreadSize{"M14x1.5", 14.0, 1.5},    ThreadSize{"M16", 16.0, 2.0},
    ThreadSize{"M16x1.5", 16.0, 1.5},    ThreadSize{"M20", 20.0, 2.5},
    ThreadSize{"M20x1.5", 20.0, 1.5},    ThreadSize{"M24", 24.0, 3.0},
    ThreadSize{"M24x2", 24.0, 2.0},      ThreadSize{"M30", 30.0, 3.5},
    ThreadSize{"M30x2", 30.0, 2.0},      ThreadSize{"M36", 36.0, 4.0},
    ThreadSize{"M36x3", 36.0, 3.0},
    // Unified (UNC, then UNF), diameters and pitches converted from inches.
    ThreadSize{"#4-40 UNC", 0.112 * kInch, kInch / 40},
    ThreadSize{"#4-48 UNF", 0.112 * kInch, kInch / 48},
    ThreadSize{"#6-32 UNC", 0.138 * kInch, kInch / 32},
    ThreadSize{"#6-40 UNF", 0.138 * kInch, kInch / 40},
    ThreadSize{"#8-32 UNC", 0.164 * kInch, kInch / 32},
    ThreadSize{"#8-36 UNF", 0.164 * kInch, kInch / 36},
    ThreadSize{"#10-24 UNC", 0.190 * kInch, kInch / 24},
    ThreadSize{"#10-32 UNF", 0.190 * kInch, kInch / 32},
    ThreadSize{"1/4-20 UNC", 0.25 * kInch, kInch / 20},
    ThreadSize{"1/4-28 UNF", 0.25 * kInch, kInch / 28},
    ThreadSize{"5/16-18 UNC", 0.3125 * kInch, kInch / 18},
    ThreadSize{"5/16-24 UNF", 0.3125 * kInch, kInch / 24},
    ThreadSize{"3/8-16 UNC", 0.375 * kInch, kInch / 16},
    ThreadSize{"3/8-24 UNF", 0.375 * kInch, kInch / 24},
    ThreadSize{"1/2-13 UNC", 0.5 * kInch, kInch / 13},
    ThreadSize{"1/2-20 UNF", 0.5 * kInch, kInch / 20},
};

}  // namespace

std::span<const ThreadSize> standard_threads() { return kThreads; }

std::optional<ThreadSize> cosmetic_thread(double diameter, double overlap, double slack) {
  for (const ThreadSize& t : kThreads) {
    if (std::abs(diameter - t.diameter) > slack) continue;
    if (overlap >= kCosmeticOverlapMin * t.pitch - slack &&
        overlap <= kCosmeticOverlapMax * t.pitch + slack)
      return t;
  }
  return std::nullopt;
}

}  // namespace grasp
