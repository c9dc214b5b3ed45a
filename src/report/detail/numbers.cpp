// Printed numbers shared by the report writers (report/detail/numbers.h).
#include "report/detail/numbers.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace grasp::report_detail {

using ordered_json = nlohmann::ordered_json;

// Length scale for tidying printed numbers: the assembly's size, so that a coordinate of 1e-17 in
// a 100 mm model prints as 0 while one of 1e-3 in a 1 mm model survives. Rounded up to a power of
// ten so that tidy's grid (a fixed fraction of the scale) is a decimal one: on a grid of
// 2.345e-7 (the simple assembly's diagonal × 1e-9) 50 itself would become 49.9999999166.
double output_scale(const Assembly& assembly) {
  const double d = assembly.bounding_box().diagonal();
  if (!std::isfinite(d) || !(d > 0.0)) return 1.0;
  return std::pow(10.0, std::ceil(std::log10(d)));
}

// A tidied number as JSON: integers stay integers ("1", not "1.0"); other values go through 12
// significant digits so that the shortest round-trip form nlohmann prints is short as well.
ordered_json number(double x, double scale) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", tidy(x, scale));
  const double t = std::strtod(buf, nullptr);
  if (std::abs(t) < 1e15 && t == std::floor(t)) return static_cast<std::int64_t>(t);
  return t;
}

ordered_json vec(const Vec3& v, double scale) {
  return ordered_json::array({number(v.x(), scale), number(v.y(), scale), number(v.z(), scale)});
}

// Unit vectors are tidied on their own scale (1), not the model's.
ordered_json direction(const Vec3& v) { return vec(v, 1.0); }

std::string text_number(double x, double scale) {
  double t = tidy(x, scale);
  if (std::abs(t) < 1e-6 * scale) t = 0.0;  // text shows 6 digits; hide what they cannot show
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", t);
  return buf;
}

std::string text_vec(const Vec3& v, double scale) {
  return "(" + text_number(v.x(), scale) + ", " + text_number(v.y(), scale) + ", " +
         text_number(v.z(), scale) + ")";
}

std::string people_number(double x, double scale) {
  double t = tidy(x, scale);
  if (!(std::abs(t) >= 1e-6 * scale)) return "0";  // also NaN: no digits worth showing
  // Round to 3 significant digits, then print as many decimals as the rounding keeps: the
  // exponent is taken again after rounding (999.7 becomes 1000, which needs none).
  int e = static_cast<int>(std::floor(std::log10(std::abs(t))));
  const double unit = std::pow(10.0, e - 2);
  t = std::round(t / unit) * unit;
  e = static_cast<int>(std::floor(std::log10(std::abs(t))));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, 2 - e), t);
  std::string out = buf;
  if (out.find('.') != std::string::npos) {  // "5.00" is 5: trailing zeros add nothing
    out.erase(out.find_last_not_of('0') + 1);
    if (out.back() == '.') out.pop_back();
  }
  return out == "-0" ? "0" : out;
}

std::string people_vec(const Vec3& v, double scale) {
  return "(" + people_number(v.x(), scale) + ", " + people_number(v.y(), scale) + ", " +
         people_number(v.z(), scale) + ")";
}

std::string people_seconds(double seconds) {
  if (seconds < 1.0) return people_number(seconds * 1000.0, 1000.0) + " ms";
  return people_number(seconds, seconds) + " s";
}

nlohmann::ordered_json indices(const PartSet& s) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (int i : s.members()) j.push_back(i);
  return j;
}

}  // namespace grasp::report_detail
