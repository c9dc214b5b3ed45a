#include "grasp/contact/connection_graph.h"

#include <algorithm>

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

}  // namespace grasp
