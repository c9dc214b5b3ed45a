// Standard screw threads, for recognising cosmetic threads: CAD models draw a bolt at its
// nominal diameter D and the tapped hole or nut at the tap-drill diameter D − P, so the two
// cylinders overlap radially by about half the pitch P (docs/contacts.md, "Cosmetic threads").
//
//   if (auto t = grasp::cosmetic_thread(2 * shaft_radius, shaft_radius - hole_radius, 0.01))
//     use(t->name, t->pitch);  // "M6", 1
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace grasp {

struct ThreadSize {
  std::string_view name;  // "M6", "M8x1", "1/4-20 UNC"
  double diameter = 0.0;  // nominal (major) diameter, mm
  double pitch = 0.0;     // mm
};

// ISO metric coarse and fine (ISO 261 / 262, preferred sizes M1.6–M36) and unified UNC/UNF
// (ASME B1.1, #4–1/2"), in millimetres; coarse pitches first for each diameter.
[[nodiscard]] std::span<const ThreadSize> standard_threads();

// The radial overlap of a cosmetic thread lies in [kCosmeticOverlapMin, kCosmeticOverlapMax] ×
// pitch: ½P for a tap drill of D − P, up to 0.54P for a hole at the minor diameter D − 1.083P,
// with room for rounded drill sizes.
inline constexpr double kCosmeticOverlapMin = 0.4;
inline constexpr double kCosmeticOverlapMax = 0.65;

// The standard thread a shaft of diameter `diameter` overlapping a coaxial hole by `overlap`
// (radially) would be, if any: the diameter within `slack` of a nominal one (mm; a model in
// millimetres), and the overlap within the range above of its pitch. Coarse before fine.
[[nodiscard]] std::optional<ThreadSize> cosmetic_thread(double diameter, double overlap,
                                                        double slack);

}  // namespace grasp
