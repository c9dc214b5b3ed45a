#include "grasp/plan/partition.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "grasp/blocking/blocking_graph.h"
#include "grasp/model/error.h"

namespace grasp {

PartitionStats& PartitionStats::operator+=(const PartitionStats& o) {
  arrangement += o.arrangement;
  dbgs += o.dbgs;
  distinct_dbgs += o.distinct_dbgs;
  suggested_motions += o.suggested_motions;
  locally_free += o.locally_free;
  arrangement_seconds += o.arrangement_seconds;
  analysis_seconds += o.analysis_seconds;
  return *this;
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// The node in local indices: its parts, the links inside it, their constraints.
struct Local {
  std::vector<int> part;                 // local → global
  std::vector<int> index;                // global → local (−1 outside)
  std::vector<std::pair<int, int>> arcs;  // both orientations of every link inside
  std::vector<PartSet> neighbours;       // local connection graph
  std::vector<char> link_inside;         // per link of the graph
  std::vector<int> link_arc;             // per link inside: the id of its arc a → b (b → a: +1)
};

Local localise(const ConnectionGraph& g, const PartSet& node) {
  Local l;
  l.part = node.members();
  l.index.assign(static_cast<std::size_t>(g.part_count), -1);
  for (std::size_t i = 0; i < l.part.size(); ++i) l.index[static_cast<std::size_t>(l.part[i])] = static_cast<int>(i);
  const int n = static_cast<int>(l.part.size());
  l.neighbours.assign(static_cast<std::size_t>(n), PartSet(n));
  l.link_inside.assign(g.links.size(), 0);
  l.link_arc.assign(g.links.size(), -1);
  for (std::size_t li = 0; li < g.links.size(); ++li) {
    const Link& link = g.links[li];
    const int a = l.index[static_cast<std::size_t>(link.a)], b = l.index[static_cast<std::size_t>(link.b)];
    if (a < 0 || b < 0) continue;
    l.link_inside[li] = 1;
    l.link_arc[li] = static_cast<int>(l.arcs.size());
    l.arcs.emplace_back(a, b);
    l.arcs.emplace_back(b, a);
    l.neighbours[static_cast<std::size_t>(a)].insert(b);
    l.neighbours[static_cast<std::size_t>(b)].insert(a);
  }
  return l;
}

// Connected components of the local connection graph.
std::vector<int> components(const Local& l, int& count) {
  const std::size_t n = l.part.size();
  std::vector<int> comp(n, -1);
  count = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (comp[s] >= 0) continue;
    std::vector<int> stack = {static_cast<int>(s)};
    comp[s] = count;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (const int w : l.neighbours[static_cast<std::size_t>(v)].members())
        if (comp[static_cast<std::size_t>(w)] < 0) {
          comp[static_cast<std::size_t>(w)] = count;
          stack.push_back(w);
        }
    }
    ++count;
  }
  return comp;
}

// Reads DBGs: each distinct arc set once, each partitioning of the node reported once.
class Reader {
 public:
  Reader(const Local& l, const PartSet& node, bool connected, PartitionStats& stats,
         const std::function<bool(const PartSet&, const PartSet&, const Twist&)>& found)
      : l_(l), node_(node), connected_(connected), stats_(stats), found_(found),
        lowest_(l.part.front()) {}

  // False once `found` asked to stop.
  bool read(const BlockingGraph& dbg, const Twist& motion) {
    ++stats_.dbgs;
    std::uint64_t h = 0;
    int present = 0;
    for (int i = 0; i < dbg.parts(); ++i)
      for (const int id : dbg.successors(i)) {
        h ^= mix(static_cast<std::uint64_t>(id) + 1);
        ++present;
      }
    auto& bucket = seen_dbgs_[h];
    // A repeat has the same number of present arcs, each of them present here.
    for (const std::vector<int>& b : bucket)
      if (static_cast<int>(b.size()) == present &&
          std::all_of(b.begin(), b.end(), [&](int id) { return dbg.present(id); }))
        return true;
    std::vector<int> arcs;
    arcs.reserve(static_cast<std::size_t>(present));
    for (int i = 0; i < dbg.parts(); ++i)
      for (const int id : dbg.successors(i)) arcs.push_back(id);
    bucket.push_back(std::move(arcs));
    ++stats_.distinct_dbgs;
    const ReducedGraph r = reduce(dbg);
    const auto report = [&](const PartSet& local_free) {
      // `local_free` moves along the motion; the rest of the node stays.
      PartSet moving(node_.universe());
      local_free.for_each([&](int p) { moving.insert(l_.part[static_cast<std::size_t>(p)]); });
      PartSet still = node_;
      still -= moving;
      const PartSet& key = moving.contains(lowest_) ? still : moving;
      if (!seen_sets_.insert(key).second) return true;
      ++stats_.locally_free;
      return found_(moving, still, motion);
    };
    return connected_ ? conn_subassemblies_until(r, l_.neighbours, report)
                      : all_subassemblies_until(r, report);
  }

 private:
  const Local& l_;
  const PartSet& node_;
  bool connected_;
  PartitionStats& stats_;
  const std::function<bool(const PartSet&, const PartSet&, const Twist&)>& found_;
  int lowest_;
  std::unordered_map<std::uint64_t, std::vector<std::vector<int>>> seen_dbgs_;
  std::unordered_set<PartSet, PartSetHash> seen_sets_;
};

}  // namespace

SuggestedMotions::SuggestedMotions(const ConnectionGraph& g, double angular_tolerance) {
  const double slack = std::sin(2.0 * angular_tolerance);
  // The twists, coaxial duplicates merged (a rotation about a line does not depend on which
  // point of it was given; equal within round-off relative to the twist's size).
  const auto same = [](const Twist& x, const Twist& y) {
    const double scale = 1.0 + std::max(x.v.norm(), y.v.norm());
    return (x.omega - y.omega).norm() <= 1e-9 && (x.v - y.v).norm() <= 1e-9 * scale;
  };
  for (std::size_t li = 0; li < g.links.size(); ++li) {
    for (const Contact& c : g.links[li].contacts) {
      if (c.type != ContactType::threaded && c.type != ContactType::cylindrical) continue;
      if (c.axis.norm() == 0.0) continue;
      const Vec3 axis = c.axis.normalized();
      Twist base = Twist::rotation(c.axis_point, axis);
      if (c.type == ContactType::threaded)
        base = Twist::screw(c.axis_point, axis, (c.hand == Hand::right ? 1.0 : -1.0) * c.pitch);
      for (const Twist& t : {base, -base}) {
        auto it = std::find_if(motions_.begin(), motions_.end(),
                               [&](const Suggested& m) { return same(m.twist, t); });
        if (it == motions_.end()) {
          motions_.push_back({t, {}, {}});
          it = motions_.end() - 1;
        }
        if (it->links.empty() || it->links.back() != static_cast<int>(li))
          it->links.push_back(static_cast<int>(li));
      }
    }
  }
  // A twist violates a constraint when it drives the contact point into the still part faster
  // than sin 2τ of the point's speed.
  for (Suggested& m : motions_)
    for (const Link& link : g.links) {
      int ab = 0, ba = 0;  // violated constraints of a moving against b, and of b against a
      for (const PointPlaneConstraint& pc : link.constraints) {
        const Vec3 vel = m.twist.velocity_at(pc.point);
        if (pc.normal.dot(vel) < -slack * vel.norm() * pc.normal.norm()) ++(pc.moving == link.a ? ab : ba);
      }
      if (ab > 0) m.violated.push_back({link.a, link.b, ab});
      if (ba > 0) m.violated.push_back({link.b, link.a, ba});
    }
}

ConstraintCircles::ConstraintCircles(const ConnectionGraph& g, const PartSet& within,
                                     double angular_tolerance, double relative_zero)
    : links_(g.links.size()) {
  const double cos_tol = std::cos(angular_tolerance);
  for (std::size_t li = 0; li < g.links.size(); ++li) {
    const Link& link = g.links[li];
    if (!within.contains(link.a) || !within.contains(link.b)) continue;
    std::vector<LinkWeight>& out = links_[li];
    for (const PointPlaneConstraint& c : link.constraints) {
      int sign = 0;
      const int circle = assign_circle(normals_, c.normal, cos_tol, relative_zero, sign);
      if (circle < 0) continue;
      const bool a_moves = c.moving == link.a;
      auto it = std::find_if(out.begin(), out.end(), [&](const LinkWeight& w) {
        return w.circle == circle && w.a_moves == a_moves;
      });
      if (it == out.end()) it = out.insert(out.end(), {circle, a_moves, 0, 0});
      ++(sign > 0 ? it->plus : it->minus);
    }
  }
  order_ = std::make_unique<CrossingOrder>(normals_);
}

bool partition(const ConnectionGraph& g, const PartSet& node, const PartitionOptions& options,
               const std::function<bool(const PartSet&, const PartSet&, const Twist&)>& found,
               PartitionStats* stats, const SuggestedMotions* suggested,
               const ConstraintCircles* circles) {
  if (node.universe() != g.part_count || node.empty())
    throw Error("partition: the node is empty or not a set of the graph's parts");
  if (options.motions == MotionModel::rigid)
    throw Error(
        "the partition method finds translations and the suggested screws and rotations of "
        "threaded and cylindrical contacts (--motions translations or hybrid); the rigid model "
        "needs --method generate-test");
  PartitionStats local_stats;
  PartitionStats& st = stats != nullptr ? *stats : local_stats;
  if (node.size() < 2) return true;
  const Local l = localise(g, node);
  const int n = static_cast<int>(l.part.size());

  int count = 0;
  const std::vector<int> comp = components(l, count);
  if (options.connected && count > 1) {
    // §4.5: two components are free of each other in every direction; more cannot be split
    // into two connected sides.
    if (count > 2) return true;
    PartSet first(node.universe()), second(node.universe());
    for (int i = 0; i < n; ++i) (comp[static_cast<std::size_t>(i)] == 0 ? second : first).insert(l.part[static_cast<std::size_t>(i)]);
    ++st.locally_free;
    return found(first, second, Twist::translation(Vec3::UnitZ()));
  }

  Reader reader(l, node, options.connected, st, found);
  // 1. Translations: the vertices of the arrangement.
  auto t0 = Clock::now();
  std::optional<ConstraintCircles> own_circles;
  if (circles == nullptr)
    circles = &own_circles.emplace(g, node, options.angular_tolerance, options.relative_zero);
  // The node's circles, numbered in order of first use, and their weights on its arcs.
  std::vector<NdbgCircle> used;
  std::vector<int> ids;  // per used circle, its index in `circles`
  std::vector<int> local_circle(circles->normals().size(), -1);
  for (std::size_t li = 0; li < g.links.size(); ++li) {
    if (!l.link_inside[li]) continue;
    for (const ConstraintCircles::LinkWeight& w : circles->of_link(static_cast<int>(li))) {
      int& c = local_circle[static_cast<std::size_t>(w.circle)];
      if (c < 0) {
        c = static_cast<int>(used.size());
        used.push_back({circles->normals()[static_cast<std::size_t>(w.circle)], {}});
        ids.push_back(w.circle);
      }
      used[static_cast<std::size_t>(c)].weights.push_back(
          {l.link_arc[li] + (w.a_moves ? 0 : 1), w.plus, w.minus});
    }
  }
  NdbgOptions no;
  no.angular_tolerance = options.angular_tolerance;
  no.relative_zero = options.relative_zero;
  no.snap_angle = options.snap ? 2.0 * options.angular_tolerance : 0.0;
  TranslationNdbg ndbg(n, l.arcs, std::move(used), circles->order(), ids, no);
  st.arrangement_seconds += seconds_since(t0);
  t0 = Clock::now();
  bool go = ndbg.traverse(
      [&](const NdbgCell& cell, const BlockingGraph& dbg) {
        return reader.read(dbg, Twist::translation(cell.direction));
      },
      /*vertices_only=*/true);
  st.arrangement += ndbg.stats();
  // 2. Hybrid: the suggested motions of the threaded and cylindrical contacts inside the node.
  if (go && options.motions == MotionModel::hybrid) {
    std::optional<SuggestedMotions> own;
    if (suggested == nullptr) suggested = &own.emplace(g, options.angular_tolerance);
    BlockingGraph dbg(n, l.arcs);
    std::vector<int> added;
    for (const SuggestedMotions::Suggested& m : suggested->motions()) {
      if (std::none_of(m.links.begin(), m.links.end(),
                       [&](int li) { return l.link_inside[static_cast<std::size_t>(li)] != 0; }))
        continue;
      ++st.suggested_motions;
      added.clear();
      for (const SuggestedMotions::Suggested::Arc& v : m.violated) {
        const int a = l.index[static_cast<std::size_t>(v.moving)], b = l.index[static_cast<std::size_t>(v.still)];
        if (a < 0 || b < 0) continue;
        const int id = dbg.find(a, b);
        dbg.add(id, v.count);
        added.push_back(id);
      }
      go = reader.read(dbg, m.twist);
      for (const int id : added) dbg.add(id, -dbg.weight(id));
      if (!go) break;
    }
  }
  st.analysis_seconds += seconds_since(t0);
  return go;
}

}  // namespace grasp
