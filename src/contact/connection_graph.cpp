#include "grasp/contact/connection_graph.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace grasp {

std::string_view to_string(ContactType t) {
  switch (t) {
    case ContactType::planar: return "planar";
    case ContactType::cylindrical: return "cylindrical";
    case ContactType::cylinder_plane: return "cylinder-plane";
    case ContactType::sphere_plane: return "sphere-plane";
    case ContactType::threaded: return "threaded";
    case ContactType::edge: return "edge";
    case ContactType::point: return "point";
    case ContactType::curved: return "curved";
    case ContactType::clearance: return "clearance";
    case ContactType::interference: return "interference";
  }
  return "point";
}

const Link* ConnectionGraph::find(int i, int j) const {
  if (i > j) std::swap(i, j);
  auto it = std::lower_bound(links.begin(), links.end(), std::make_pair(i, j),
                             [](const Link& l, const std::pair<int, int>& key) {
                               return std::make_pair(l.a, l.b) < key;
                             });
  return it != links.end() && it->a == i && it->b == j ? &*it : nullptr;
}

std::size_t ConnectionGraph::constraint_count() const {
  std::size_t k = 0;
  for (const Link& l : links) k += l.constraints.size();
  return k;
}

std::vector<int> unused_thread_declarations(const Assembly& assembly,
                                            const ConnectionGraph& graph) {
  std::vector<int> unused;
  for (std::size_t k = 0; k < assembly.threads.size(); ++k) {
    const ThreadDeclaration& th = assembly.threads[k];
    bool used = false;
    for (const Link& l : graph.links) {
      for (const Contact& c : l.contacts) {
        // A threaded contact keeps the declared point moved radially onto its surface, within
        // the matching slack of the contact rule (2% of the radius, or the tolerance).
        if (c.type != ContactType::threaded || c.pitch != th.pitch || c.hand != th.hand) continue;
        const double slack = std::max(graph.tolerance, 0.02 * c.radius) + c.thread_overlap;
        used = used || (c.thread_point - th.point).norm() <= slack * (1.0 + 1e-9);
      }
    }
    if (!used) unused.push_back(static_cast<int>(k));
  }
  return unused;
}

std::vector<std::string> guessed_thread_warnings(const Assembly& assembly,
                                                 const ConnectionGraph& graph) {
  const auto num = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return std::string(buf);
  };
  std::vector<std::string> out;
  for (const Link& l : graph.links) {
    for (const Contact& c : l.contacts) {
      if (c.type != ContactType::threaded || !c.thread_guessed) continue;
      const int shaft = c.a_is_shaft ? l.a : l.b, hole = c.a_is_shaft ? l.b : l.a;
      out.push_back("'" + assembly.parts[static_cast<std::size_t>(shaft)].name + "' and '" +
                    assembly.parts[static_cast<std::size_t>(hole)].name + "' overlap by " +
                    num(c.thread_overlap) + " on a " + num(2.0 * c.radius) +
                    " diameter cylinder: taken as a cosmetic " + std::string(c.thread_name) +
                    " thread (pitch " + num(c.pitch) +
                    ", right-hand; declare the thread to say otherwise, or --no-thread-guess)");
    }
  }
  return out;
}

}  // namespace grasp
