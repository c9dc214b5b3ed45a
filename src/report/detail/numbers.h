// Printed numbers shared by the report writers: tidied to the assembly's scale, so that the same
// geometry prints the same text on every platform and round-off (1e-17) prints as 0.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "grasp/geom/types.h"
#include "grasp/model/assembly.h"
#include "grasp/model/part_set.h"

namespace grasp::report_detail {

// Length scale for tidying: the assembly's bounding-box diagonal rounded up to a power of ten, so
// that tidy's grid (a fixed fraction of the scale) is a decimal one.
[[nodiscard]] double output_scale(const Assembly& assembly);

// A tidied number as JSON: integers stay integers ("1", not "1.0"); other values go through 12
// significant digits so that the shortest round-trip form nlohmann prints is short as well.
[[nodiscard]] nlohmann::ordered_json number(double x, double scale);
[[nodiscard]] nlohmann::ordered_json vec(const Vec3& v, double scale);
// Unit vectors are tidied on their own scale (1), not the model's.
[[nodiscard]] nlohmann::ordered_json direction(const Vec3& v);

// The same numbers for text: "%.6g" of the tidied value ("-0" printed as "0").
[[nodiscard]] std::string text_number(double x, double scale);
[[nodiscard]] std::string text_vec(const Vec3& v, double scale);  // "(1, 0, 2.5)"

// Numbers for people (the plan in words): tidied, then rounded to 3 significant digits and
// written without an exponent ("0.0698", "12.3", "1230", "0").
[[nodiscard]] std::string people_number(double x, double scale);
[[nodiscard]] std::string people_vec(const Vec3& v, double scale);  // "(12.3, 0, 5)"
// A duration: "69.8 ms" below a second, else "1.23 s".
[[nodiscard]] std::string people_seconds(double seconds);

// A set of parts as the JSON array of its indices, ascending.
[[nodiscard]] nlohmann::ordered_json indices(const PartSet& s);

}  // namespace grasp::report_detail
