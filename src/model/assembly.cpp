#include "grasp/model/assembly.h"

#include <map>
#include <set>
#include <string>

#include "grasp/model/error.h"

namespace grasp {

std::string_view to_string(FixedKind kind) {
  switch (kind) {
    case FixedKind::glued:
      return "glued";
    case FixedKind::press_fit:
      return "press-fit";
    case FixedKind::welded:
      return "welded";
  }
  return "?";
}

FixedKind parse_fixed_kind(std::string_view name) {
  if (name == "glued") return FixedKind::glued;
  if (name == "press-fit") return FixedKind::press_fit;
  if (name == "welded") return FixedKind::welded;
  throw Error("unknown kind '" + std::string(name) +
              "' (expected 'glued', 'press-fit' or 'welded')");
}

namespace {
constexpr UpAxis kUpAxes[] = {UpAxis::plus_x,  UpAxis::minus_x, UpAxis::plus_y,
                              UpAxis::minus_y, UpAxis::plus_z,  UpAxis::minus_z};
}  // namespace

std::string_view to_string(UpAxis up) {
  switch (up) {
    case UpAxis::plus_x:
      return "+x";
    case UpAxis::minus_x:
      return "-x";
    case UpAxis::plus_y:
      return "+y";
    case UpAxis::minus_y:
      return "-y";
    case UpAxis::plus_z:
      return "+z";
    case UpAxis::minus_z:
      return "-z";
  }
  return "?";
}

UpAxis parse_up_axis(std::string_view name) {
  for (UpAxis up : kUpAxes) {
    const std::string_view full = to_string(up);
    // A bare letter is the positive axis: "y" is "+y".
    if (name == full || (full[0] == '+' && name == full.substr(1))) return up;
  }
  std::string known;
  for (UpAxis up : kUpAxes)
    known += std::string(known.empty() ? "" : ", ") + "'" + std::string(to_string(up)) + "'";
  throw Error("unknown up axis '" + std::string(name) + "' (expected one of " + known +
              "; 'x', 'y', 'z' mean '+x', '+y', '+z')");
}

Vec3 up_vector(UpAxis up) {
  const int index = static_cast<int>(up);  // plus_x, minus_x, plus_y, ... in pairs
  Vec3 v = Vec3::Zero();
  v[index / 2] = index % 2 == 0 ? 1.0 : -1.0;
  return v;
}

Box3 Assembly::bounding_box() const {
  Box3 b;
  for (const Part& p : parts) b.extend(p.mesh.bounding_box());
  return b;
}

int Assembly::find_part(const std::string& name) const {
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> make_names_unique(std::vector<Part>& parts) {
  std::vector<std::string> renamed;
  std::set<std::string> taken;
  for (const Part& p : parts) taken.insert(p.name);
  std::set<std::string> seen;
  std::map<std::string, int> next_suffix;
  for (Part& p : parts) {
    if (seen.insert(p.name).second) continue;
    int& k = next_suffix[p.name];
    if (k < 2) k = 2;
    std::string candidate;
    do {
      candidate = p.name + "-" + std::to_string(k++);
    } while (taken.count(candidate) > 0);
    renamed.push_back(p.name + " -> " + candidate);
    p.name = candidate;
    taken.insert(candidate);
    seen.insert(candidate);
  }
  return renamed;
}

}  // namespace grasp
