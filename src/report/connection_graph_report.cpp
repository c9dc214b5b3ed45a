#include "grasp/report/connection_graph_report.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "report/detail/numbers.h"

namespace grasp {
namespace {

using ordered_json = nlohmann::ordered_json;
using report_detail::direction;
using report_detail::number;
using report_detail::output_scale;
using report_detail::vec;

bool has_axis(ContactType t) { return t == ContactType::cylindrical || t == ContactType::threaded; }

// "sphere", "torus", ...: the surface as the name of a shape, for a curved contact's pair.
std::string_view surface_word(SurfaceType t) {
  switch (t) {
    case SurfaceType::plane: return "plane";
    case SurfaceType::cylinder: return "cylinder";
    case SurfaceType::cone: return "cone";
    case SurfaceType::sphere: return "sphere";
    case SurfaceType::torus: return "torus";
    case SurfaceType::freeform: return "freeform";
  }
  return "freeform";
}

ordered_json contact_json(const Contact& c, const Link& link, double scale) {
  ordered_json j;
  j["type"] = std::string(to_string(c.type));
  if (c.type == ContactType::interference) {  // a record of a reported overlap, not a contact
    j["depth"] = number(c.depth, scale);
    return j;
  }
  if (c.type == ContactType::curved) {
    j["surfaces"] = {std::string(surface_word(c.surfaces[0])),
                     std::string(surface_word(c.surfaces[1]))};
  } else if (!has_axis(c.type)) {
    j["normal"] = direction(c.normal);
  }
  ordered_json points = ordered_json::array();
  for (const Vec3& p : c.points) points.push_back(vec(p, scale));
  j["points"] = std::move(points);
  if (c.type == ContactType::curved) {
    ordered_json normals = ordered_json::array();
    for (const Vec3& n : c.normals) normals.push_back(direction(n));
    j["normals"] = std::move(normals);
  }
  if (has_axis(c.type)) {
    j["axis_point"] = vec(c.axis_point, scale);
    j["axis"] = direction(c.axis);
    j["radius"] = number(c.radius, scale);
    j["shaft"] = c.a_is_shaft ? link.a : link.b;
  }
  if (c.type == ContactType::threaded) {
    j["pitch"] = number(c.pitch, scale);
    j["hand"] = c.hand == Hand::right ? "right" : "left";
  }
  if (c.type == ContactType::planar) j["area"] = number(c.area, scale * scale);
  if (c.type == ContactType::clearance) j["gap"] = number(c.gap, scale);
  return j;
}

// ---- text ----------------------------------------------------------------------------------

std::string fmt(double x, double scale) { return report_detail::text_number(x, scale); }
std::string fmt(const Vec3& v, double scale) { return report_detail::text_vec(v, scale); }

// One contact in words, seen from part `self` of the link (normals are outward normals of self's
// surface, so the contact of the link's second part is flipped).
std::string describe(const Contact& c, const Link& link, int self, const Assembly& assembly,
                     double scale) {
  const bool flip = self != link.a;
  const Vec3 n = flip ? Vec3(-c.normal) : c.normal;
  const auto ends = [&] {
    return c.points.size() == 2
               ? ", from " + fmt(c.points[0], scale) + " to " + fmt(c.points[1], scale)
               : std::string();
  };
  const auto at = [&] {
    return c.points.empty() ? std::string() : ", at " + fmt(c.points[0], scale);
  };
  std::string s = std::string(to_string(c.type)) + " contact";
  switch (c.type) {
    case ContactType::planar:
      s += ", normal " + fmt(n, 1.0) + ", " + std::to_string(c.points.size()) + " hull point" +
           (c.points.size() == 1 ? "" : "s") + ", area " + fmt(c.area, scale * scale);
      break;
    case ContactType::cylindrical:
    case ContactType::threaded: {
      s += ", axis " + fmt(c.axis, 1.0) + " through " + fmt(c.axis_point, scale) + ", radius " +
           fmt(c.radius, scale);
      if (c.type == ContactType::threaded) {
        s += ", pitch " + fmt(c.pitch, scale) +
             (c.hand == Hand::right ? " right-hand" : " left-hand");
      }
      s += ends();
      const int shaft = c.a_is_shaft ? link.a : link.b;
      s += ", " + (shaft == self ? std::string("shaft") : assembly.parts[shaft].name + " inside");
      break;
    }
    case ContactType::cylinder_plane:
    case ContactType::edge:
      s += ", normal " + fmt(n, 1.0) + ends();
      break;
    case ContactType::sphere_plane:
    case ContactType::point:
      s += ", normal " + fmt(n, 1.0) + at();
      break;
    case ContactType::curved:
      s = std::string(surface_word(c.surfaces[flip ? 1 : 0])) + "–" +
          std::string(surface_word(c.surfaces[flip ? 0 : 1])) + " contact, " +
          std::to_string(c.points.size()) + " point" + (c.points.size() == 1 ? "" : "s") +
          (c.points.size() == 1 ? at() : std::string());
      break;
    case ContactType::clearance:
      s = "clearance of " + fmt(c.gap, scale) + " (no contact; linked for connectivity only)";
      if (c.points.size() == 2)
        s += ", closest points " + fmt(c.points[flip ? 1 : 0], scale) + " and " +
             fmt(c.points[flip ? 0 : 1], scale);
      break;
    case ContactType::interference:
      s = "interference of about " + fmt(c.depth, scale) +
          " (the parts overlap; planned anyway, the overlap is a contact region in the sweeps)";
      break;
  }
  return s;
}

// ---- JSON layout -----------------------------------------------------------------------------

constexpr std::size_t kLineWidth = 100;

bool is_scalar(const ordered_json& j) { return !j.is_structured(); }

// Arrays of scalars (coordinates, names) are always written on one line; an array of such arrays
// (a point list) joins them when the result fits the line; objects always spread out.
void write_compact(std::string& out, const ordered_json& j);

bool one_line(const ordered_json& j, std::size_t indent, std::size_t prefix) {
  if (!j.is_array()) return false;
  bool nested = false;
  for (const ordered_json& e : j) {
    if (is_scalar(e)) continue;
    if (!e.is_array()) return false;
    for (const ordered_json& f : e) {
      if (!is_scalar(f)) return false;
    }
    nested = true;
  }
  if (!nested) return true;
  std::string compact;
  write_compact(compact, j);
  // +1 for the comma that may follow.
  return indent + prefix + compact.size() + 1 <= kLineWidth;
}

void write_compact(std::string& out, const ordered_json& j) {
  if (!j.is_array()) {
    out += j.dump();
    return;
  }
  out += '[';
  bool first = true;
  for (const ordered_json& e : j) {
    if (!first) out += ", ";
    first = false;
    write_compact(out, e);
  }
  out += ']';
}

void write(std::string& out, const ordered_json& j, std::size_t indent, std::size_t prefix) {
  if (is_scalar(j)) {
    out += j.dump();
    return;
  }
  if (j.empty()) {
    out += j.is_array() ? "[]" : "{}";
    return;
  }
  if (one_line(j, indent, prefix)) {
    write_compact(out, j);
    return;
  }
  const std::string pad(indent + 2, ' ');
  out += j.is_array() ? "[\n" : "{\n";
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!first) out += ",\n";
    first = false;
    out += pad;
    std::size_t key_len = 0;
    if (j.is_object()) {
      const std::string key = ordered_json(it.key()).dump() + ": ";
      out += key;
      key_len = key.size();
    }
    write(out, it.value(), indent + 2, key_len);
  }
  out += '\n';
  out += std::string(indent, ' ');
  out += j.is_array() ? ']' : '}';
}

}  // namespace

ordered_json connection_graph_json(const Assembly& assembly, const ConnectionGraph& graph) {
  const double scale = output_scale(assembly);
  ordered_json j;
  j["assembly"] = assembly.name;
  ordered_json parts = ordered_json::array();
  for (const Part& p : assembly.parts) parts.push_back(p.name);
  j["parts"] = std::move(parts);
  // The tolerance is a parameter, not a measured coordinate: written as it was used.
  j["tolerance"] = graph.tolerance;
  ordered_json links = ordered_json::array();
  for (const Link& link : graph.links) {
    ordered_json l;
    l["parts"] = ordered_json::array({link.a, link.b});
    l["constraints"] = link.constraints.size();
    ordered_json contacts = ordered_json::array();
    for (const Contact& c : link.contacts) contacts.push_back(contact_json(c, link, scale));
    l["contacts"] = std::move(contacts);
    links.push_back(std::move(l));
  }
  j["links"] = std::move(links);
  return j;
}

void write_connection_graph_text(std::ostream& out, const Assembly& assembly,
                                 const ConnectionGraph& graph) {
  const double scale = output_scale(assembly);
  const int n = static_cast<int>(assembly.parts.size());
  char tol[32];
  std::snprintf(tol, sizeof tol, "%.3g", graph.tolerance);
  out << assembly.name << ": " << n << (n == 1 ? " part, " : " parts, ") << graph.links.size()
      << (graph.links.size() == 1 ? " link, " : " links, ") << graph.constraint_count()
      << " point-plane constraints (tolerance " << tol << ")\n";

  // Each link is listed under both of its parts, in order of the other part (links are sorted by
  // (a, b), so collecting per part keeps that order).
  std::vector<std::vector<const Link*>> by_part(n);
  for (const Link& link : graph.links) {
    if (link.a >= 0 && link.a < n) by_part[link.a].push_back(&link);
    if (link.b >= 0 && link.b < n) by_part[link.b].push_back(&link);
  }
  for (int i = 0; i < n; ++i) {
    out << assembly.parts[i].name << " (part " << i << ")\n";
    std::vector<const Link*>& links = by_part[i];
    std::stable_sort(links.begin(), links.end(), [i](const Link* x, const Link* y) {
      return (x->a == i ? x->b : x->a) < (y->a == i ? y->b : y->a);
    });
    if (links.empty()) out << "  no contacts\n";
    for (const Link* link : links) {
      const int other = link->a == i ? link->b : link->a;
      const std::string head = "  " + assembly.parts[other].name + ": ";
      if (link->contacts.empty()) out << head << "no contacts\n";
      for (std::size_t k = 0; k < link->contacts.size(); ++k) {
        out << (k == 0 ? head : std::string(head.size(), ' '))
            << describe(link->contacts[k], *link, i, assembly, scale) << '\n';
      }
    }
  }
}

std::string dump_json(const ordered_json& j) {
  std::string out;
  write(out, j, 0, 0);
  out += '\n';
  return out;
}

void write_connection_graph_dot(std::ostream& out, const Assembly& assembly,
                                const ConnectionGraph& graph) {
  const auto quoted = [](const std::string& text) {
    std::string q = "\"";
    for (char c : text) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q + "\"";
  };
  out << "graph " << quoted(assembly.name) << " {\n"
      << "  // Connection graph (thesis fig. 4.4a): parts, and a link per pair in contact.\n"
      << "  node [shape=ellipse, fontname=\"Helvetica\", fontsize=10];\n"
      << "  edge [fontname=\"Helvetica\", fontsize=8];\n";
  for (std::size_t i = 0; i < assembly.parts.size(); ++i)
    out << "  p" << i << " [label=" << quoted(assembly.parts[i].name) << "];\n";
  for (const Link& l : graph.links) {
    // Contact types in their first order of appearance, with counts.
    std::vector<std::pair<std::string, int>> types;
    for (const Contact& c : l.contacts) {
      const std::string t(to_string(c.type));
      auto it =
          std::find_if(types.begin(), types.end(), [&](const auto& e) { return e.first == t; });
      if (it == types.end()) {
        types.emplace_back(t, 1);
      } else {
        ++it->second;
      }
    }
    std::string label;
    for (const auto& [t, k] : types)
      label += (label.empty() ? "" : ", ") + t + (k > 1 ? " x" + std::to_string(k) : "");
    out << "  p" << l.a << " -- p" << l.b << " [label=" << quoted(label) << "];\n";
  }
  out << "}\n";
}

}  // namespace grasp
