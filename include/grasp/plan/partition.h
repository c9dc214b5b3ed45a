// PARTITION (thesis §4.2.3, §4.5–4.7): the locally free subassemblies of a node from its
// non-directional blocking graph, without enumerating cut-sets.
//
//   grasp::PartitionOptions o;                      // connected, hybrid motions
//   grasp::PartitionStats st;
//   grasp::partition(graph, node, o, [](const grasp::PartSet& moving, const grasp::PartSet& still,
//                                       const grasp::Twist& motion) { ...; return true; }, &st);
//
// 1. Translations: the arrangement of the node's constraint great circles (TranslationNdbg,
//    normals merged within the angular tolerance, vertices of one circle within twice the
//    tolerance walked as one); the DBG of every vertex by the crossing rules. By Property 4.1
//    a set free in a face or an edge is free at each vertex bounding it, so the vertices (or,
//    with one circle, its closed edge; with none, any direction) give every translationally
//    free set.
// 2. Hybrid (§4.7): the suggested motions — each threaded contact's screw and each cylindrical
//    contact's rotation about its axis, both ways — one DBG each, computed directly; a motion
//    violates a constraint when it drives the contact point into the still part faster than
//    sin(2τ) of the point's speed (τ the angular tolerance), the slack local freedom's snapping
//    allows.
// Each DBG is read once (repeats are recognised by their arc sets): strong components, the
// reduced graph, then CONN-SUBASSEMBLIES (connected sides; §4.5 when the node's connection graph
// has two components: that split alone) or ALL-SUBASSEMBLIES. Every unordered partitioning is
// reported once, in a deterministic order, with the moving side and a motion along which it is
// locally free. Time O(m·k²) for the translational arrangement (k circles, m links) plus the
// output-sensitive enumeration.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "grasp/blocking/ndbg.h"
#include "grasp/contact/connection_graph.h"
#include "grasp/model/part_set.h"
#include "grasp/model/twist.h"
#include "grasp/plan/plan_request.h"

namespace grasp {

struct PartitionOptions {
  bool connected = true;                       // both sides connected in the connection graph
  MotionModel motions = MotionModel::hybrid;   // translations or hybrid (rigid: grasp::Error)
  double angular_tolerance = kAngularTolerance;
  double relative_zero = 1e-9;                 // as local freedom's (FreedomOptions)
  // Walk vertices of one circle within 2τ as one (NdbgOptions::snap_angle); off: the exact
  // arrangement (the oracle tests' setting; it can miss what local freedom's snapping frees).
  bool snap = true;
};

struct PartitionStats {
  NdbgStats arrangement;          // of the translational NDBG
  std::int64_t dbgs = 0;          // DBGs read (arrangement cells and suggested motions)
  std::int64_t distinct_dbgs = 0; // of which analysed (the others repeat an earlier arc set)
  std::int64_t suggested_motions = 0;
  std::int64_t locally_free = 0;  // distinct partitionings reported
  double arrangement_seconds = 0.0, analysis_seconds = 0.0;
  PartitionStats& operator+=(const PartitionStats& o);
};

// The hybrid model's suggested motions (§4.7) of a whole connection graph — each threaded
// contact's screw and each cylindrical contact's rotation about its axis, both ways, equal
// twists of coaxial contacts once — with the constraints each violates. A constraint's
// violation does not depend on the node, so a planning run computes this once (O(t·k) for t
// distinct twists) and every node's DBG of a suggested motion is a filter of its list.
class SuggestedMotions {
 public:
  SuggestedMotions(const ConnectionGraph& g, double angular_tolerance);
  struct Suggested {
    Twist twist;
    std::vector<int> links;                    // the links whose contacts suggest it
    // The part pairs (moving, still) with a violated constraint, each once, with the count.
    struct Arc {
      int moving, still, count;
    };
    std::vector<Arc> violated;
  };
  [[nodiscard]] const std::vector<Suggested>& motions() const { return motions_; }

 private:
  std::vector<Suggested> motions_;
};

// The constraint circles of the links inside a part set, merged once (assign_circle, in link
// and constraint order), with each link's weight on each circle in both orientations: a
// planning run merges the whole assembly's normals once and every node's NDBG picks its
// circles from here, instead of merging its thousands of constraints again.
class ConstraintCircles {
 public:
  ConstraintCircles(const ConnectionGraph& g, const PartSet& within, double angular_tolerance,
                    double relative_zero);
  struct LinkWeight {
    int circle;
    bool a_moves;  // the constraints of the link's part a moving against b (else b against a)
    int plus, minus;
  };
  [[nodiscard]] const std::vector<Vec3>& normals() const { return normals_; }
  [[nodiscard]] const std::vector<LinkWeight>& of_link(int link) const {
    return links_[static_cast<std::size_t>(link)];
  }
  // The circles' crossings, sorted once (every node's arrangement filters them).
  [[nodiscard]] const CrossingOrder& order() const { return *order_; }

 private:
  std::vector<Vec3> normals_;
  std::vector<std::vector<LinkWeight>> links_;  // per link of the graph
  std::unique_ptr<CrossingOrder> order_;
};

// Calls `found(moving, still, motion)` for each locally free partitioning of `node` once, until
// it returns false; returns false then. `moving` is locally free along `motion` (a translation
// or a suggested twist, moving against still). `suggested`: the graph's suggested motions, made
// here when null (hybrid only); `circles`: merged circles of a superset of the node (the node's
// own, merged here, when null). Throws grasp::Error for an empty node, a node of another
// universe, or the rigid motion model.
bool partition(const ConnectionGraph& g, const PartSet& node, const PartitionOptions& options,
               const std::function<bool(const PartSet& moving, const PartSet& still,
                                        const Twist& motion)>& found,
               PartitionStats* stats = nullptr, const SuggestedMotions* suggested = nullptr,
               const ConstraintCircles* circles = nullptr);

}  // namespace grasp
