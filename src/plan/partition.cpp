#include "grasp/plan/partition.h"

#include <algorithm>
#include <chrono>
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
  std::vector<const PointPlaneConstraint*> constraints;
  std::vector<const Contact*> axial;     // threaded and cylindrical contacts inside
};

Local localise(const ConnectionGraph& g, const PartSet& node) {
  Local l;
  l.part = node.members();
  l.index.assign(static_cast<std::size_t>(g.part_count), -1);
  for (std::size_t i = 0; i < l.part.size(); ++i) l.index[static_cast<std::size_t>(l.part[i])] = static_cast<int>(i);
  const int n = static_cast<int>(l.part.size());
  l.neighbours.assign(static_cast<std::size_t>(n), PartSet(n));
  for (const Link& link : g.links) {
    const int a = l.index[static_cast<std::size_t>(link.a)], b = l.index[static_cast<std::size_t>(link.b)];
    if (a < 0 || b < 0) continue;
    l.arcs.emplace_back(a, b);
    l.arcs.emplace_back(b, a);
    l.neighbours[static_cast<std::size_t>(a)].insert(b);
    l.neighbours[static_cast<std::size_t>(b)].insert(a);
    for (const PointPlaneConstraint& c : link.constraints) l.constraints.push_back(&c);
    for (const Contact& c : link.contacts)
      if (c.type == ContactType::threaded || c.type == ContactType::cylindrical) l.axial.push_back(&c);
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
    for (int i = 0; i < dbg.parts(); ++i)
      for (const int id : dbg.successors(i)) h ^= mix(static_cast<std::uint64_t>(id) + 1);
    std::vector<int> arcs;
    const auto present = [&] {
      if (!arcs.empty() || dbg.present_arcs() == 0) return;
      for (int i = 0; i < dbg.parts(); ++i)
        for (const int id : dbg.successors(i)) arcs.push_back(id);
      std::sort(arcs.begin(), arcs.end());
    };
    auto& bucket = seen_dbgs_[h];
    if (!bucket.empty()) {
      present();
      for (const std::vector<int>& b : bucket)
        if (b == arcs) return true;
    }
    present();
    bucket.push_back(arcs);
    ++stats_.distinct_dbgs;
    const ReducedGraph r = reduce(dbg);
    const auto report = [&](const PartSet& local_free) {
      // `local_free` moves along the motion; the rest of the node stays.
      PartSet moving(node_.universe());
      for (const int p : local_free.members()) moving.insert(l_.part[static_cast<std::size_t>(p)]);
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

bool partition(const ConnectionGraph& g, const PartSet& node, const PartitionOptions& options,
               const std::function<bool(const PartSet&, const PartSet&, const Twist&)>& found,
               PartitionStats* stats) {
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
  std::vector<DirectionalConstraint> dc;
  dc.reserve(l.constraints.size());
  for (const PointPlaneConstraint* c : l.constraints)
    dc.push_back({l.index[static_cast<std::size_t>(c->moving)], l.index[static_cast<std::size_t>(c->still)], c->normal});
  NdbgOptions no;
  no.angular_tolerance = options.angular_tolerance;
  no.relative_zero = options.relative_zero;
  no.snap_angle = options.snap ? 2.0 * options.angular_tolerance : 0.0;
  TranslationNdbg ndbg(n, l.arcs, std::move(dc), no);
  st.arrangement_seconds += seconds_since(t0);
  t0 = Clock::now();
  bool go = ndbg.traverse(
      [&](const NdbgCell& cell, const BlockingGraph& dbg) {
        return reader.read(dbg, Twist::translation(cell.direction));
      },
      /*vertices_only=*/true);
  st.arrangement += ndbg.stats();
  // 2. Hybrid: the suggested motions of the threaded and cylindrical contacts.
  if (go && options.motions == MotionModel::hybrid) {
    const double slack = std::sin(2.0 * options.angular_tolerance);
    BlockingGraph dbg(n, l.arcs);
    std::vector<int> arc_of;
    for (const PointPlaneConstraint* c : l.constraints)
      arc_of.push_back(dbg.find(l.index[static_cast<std::size_t>(c->moving)], l.index[static_cast<std::size_t>(c->still)]));
    for (const Contact* c : l.axial) {
      const Vec3 axis = c->axis.normalized();
      Twist base = Twist::rotation(c->axis_point, axis);
      if (c->type == ContactType::threaded)
        base = Twist::screw(c->axis_point, axis, (c->hand == Hand::right ? 1.0 : -1.0) * c->pitch);
      for (const Twist& t : {base, -base}) {
        ++st.suggested_motions;
        std::vector<int> added;
        for (std::size_t i = 0; i < l.constraints.size(); ++i) {
          const PointPlaneConstraint& pc = *l.constraints[i];
          const Vec3 vel = t.velocity_at(pc.point);
          if (pc.normal.dot(vel) < -slack * vel.norm() * pc.normal.norm()) {
            dbg.add(arc_of[i], 1);
            added.push_back(arc_of[i]);
          }
        }
        go = reader.read(dbg, t);
        for (const int id : added) dbg.add(id, -1);
        if (!go) break;
      }
      if (!go) break;
    }
  }
  st.analysis_seconds += seconds_since(t0);
  return go;
}

}  // namespace grasp
