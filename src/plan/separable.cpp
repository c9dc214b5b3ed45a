// SEPARABLE (thesis fig. 3.10) over the motion and sweep modules.
#include "grasp/plan/separable.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "grasp/model/error.h"
#include "grasp/motion/useful_directions.h"

namespace grasp {

std::string_view to_string(MotionModel m) {
  switch (m) {
    case MotionModel::translations:
      return "translations";
    case MotionModel::hybrid:
      return "hybrid";
    case MotionModel::rigid:
      return "rigid";
  }
  return "?";
}

MotionModel parse_motion_model(std::string_view name) {
  if (name == "translations") return MotionModel::translations;
  if (name == "hybrid") return MotionModel::hybrid;
  if (name == "rigid") return MotionModel::rigid;
  throw Error("unknown motion model '" + std::string(name) +
              "' (choose translations, hybrid or rigid)");
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool has_axial_contact(const std::vector<BoundaryContact>& contacts, bool threads_only) {
  return std::any_of(contacts.begin(), contacts.end(), [&](const BoundaryContact& b) {
    return b.contact->type == ContactType::threaded ||
           (!threads_only && b.contact->type == ContactType::cylindrical);
  });
}

// Appends m unless an equal motion (same kind, directions within the angular tolerance) is there.
void add_unique(std::vector<Motion>& out, const Motion& m, double cos_tol, double length_tol) {
  for (const Motion& o : out) {
    if (o.type != m.type) continue;
    if (m.type == MotionType::translation && o.direction.dot(m.direction) >= cos_tol) return;
    if ((m.type == MotionType::twist || m.type == MotionType::rotation) &&
        o.axis.dot(m.axis) >= cos_tol && std::abs(o.pitch - m.pitch) <= length_tol) {
      const Vec3 off = m.axis_point - o.axis_point;
      if ((off - o.axis.dot(off) * o.axis).norm() <= length_tol) return;
    }
  }
  out.push_back(m);
}

std::string names_of(const Assembly& a, const PartSet& s) {
  std::string out;
  for (int i : s.members()) {
    if (!out.empty()) out += ", ";
    out += a.parts[i].name;
  }
  return out;
}

}  // namespace

GeometricSeparability::GeometricSeparability(const Assembly& assembly, const ConnectionGraph& graph,
                                             SeparableOptions options)
    : assembly_(&assembly),
      graph_(&graph),
      options_(std::move(options)),
      sweeper_(assembly,
               SweepOptions{options_.tolerance > 0.0 ? options_.tolerance : graph.tolerance}) {
  const int n = static_cast<int>(assembly.parts.size());
  if (graph.part_count != n)
    throw Error(assembly.source, "SEPARABLE: the connection graph is of another assembly");
  options_.freedom.cache = &cones_;
  for (const Part& p : assembly.parts) volume_.push_back(std::abs(p.mesh.volume()));
  neighbours_.assign(static_cast<std::size_t>(n), PartSet(n));
  for (const Link& l : graph.links) {
    neighbours_[static_cast<std::size_t>(l.a)].insert(l.b);
    neighbours_[static_cast<std::size_t>(l.b)].insert(l.a);
  }
}

std::vector<Motion> GeometricSeparability::useful_motions(const PartSet& moving,
                                                          const PartSet& still) {
  const ConnectionGraph& g = *graph_;
  const FreedomOptions& fo = options_.freedom;
  const double cos_tol = std::cos(fo.angular_tolerance);
  const double tol = sweeper_.tolerance();
  // The contacts (hence the cones) depend on the still side only through the moving side's
  // neighbours in it; the symmetry filter of the rigid model needs the whole still side.
  PartSet touching(moving.universe());
  for (int i : moving.members()) touching |= neighbours_[static_cast<std::size_t>(i)];
  touching &= still;
  const bool rigid = options_.motions == MotionModel::rigid;
  auto key = std::make_pair(moving, rigid ? still : touching);
  if (auto it = freedom_cache_.find(key); it != freedom_cache_.end()) return it->second;

  const auto t0 = Clock::now();
  ++stats_.freedom_computed;
  std::vector<Motion> motions;
  const TranslationCone cone = translational_freedom(g, moving, touching, fo);
  if (cone.kind != TranslationCone::Kind::point) {
    for (const Vec3& d : useful_directions(g, moving, touching, cone, fo))
      add_unique(motions, Motion::translation(d), cos_tol, tol);
  }
  if (options_.motions != MotionModel::translations) {
    const std::vector<BoundaryContact> contacts = boundary_contacts(g, moving, touching);
    // Hybrid: the 6-D computation only where a threaded contact makes it the small special case
    // of §3.3.3 (its screws); rigid: always, special cases first.
    if (rigid || has_axial_contact(contacts, /*threads_only=*/true)) {
      const TwistCone f = twist_freedom(g, moving, touching, fo);
      if (rigid && symmetries_.empty()) {
        for (const Part& p : assembly_->parts)
          symmetries_.push_back(part_symmetry(p, g.tolerance, fo.angular_tolerance));
      }
      const std::vector<PartSymmetry> syms =
          rigid ? motion_symmetries(symmetries_, g, moving, still, fo)
                : std::vector<PartSymmetry>{};
      for (const Twist& t : useful_twists(f, syms, tol, fo.angular_tolerance)) {
        const Motion m = Motion::from_twist(t, tol);
        // Hybrid keeps the screws of the threads; rigid every kind.
        if (!rigid && m.type != MotionType::twist) continue;
        add_unique(motions, m, cos_tol, tol);
      }
    }
  }
  stats_.freedom_seconds += seconds_since(t0);
  stats_.exact_cones = cones_.misses();
  stats_.exact_cone_hits = cones_.hits();
  freedom_cache_.emplace(std::move(key), motions);
  return motions;
}

Separation GeometricSeparability::test(const PartSet& first, const PartSet& second) {
  ++stats_.calls;
  const int n = static_cast<int>(assembly_->parts.size());
  if (first.universe() != n || second.universe() != n)
    throw Error(assembly_->source, "SEPARABLE: part set of another assembly");
  PartSet both = first;
  both &= second;
  if (first.empty() || second.empty() || !both.empty())
    throw Error(assembly_->source, "SEPARABLE: the two sides must be non-empty and disjoint");

  // Declared fixed pairs (glued, press-fit, welded) are never separated: App. A.1's "fixed"
  // relations, honoured before any geometry.
  for (const FixedPair& f : assembly_->fixed) {
    if ((first.contains(f.a) && second.contains(f.b)) ||
        (first.contains(f.b) && second.contains(f.a))) {
      ++stats_.fixed_pruned;
      return Separation::no("'" + assembly_->parts[f.a].name + "' and '" +
                            assembly_->parts[f.b].name + "' are declared " +
                            (f.kind.empty() ? std::string("fixed") : f.kind));
    }
  }
  for (const auto& [c1, c2] : constrained_) {
    if ((c1.is_subset_of(first) && c2.is_subset_of(second)) ||
        (c1.is_subset_of(second) && c2.is_subset_of(first))) {
      ++stats_.constrained_pruned;
      return Separation::no("constrained by an earlier path-planner answer");
    }
  }

  // The side holding the largest part stays put.
  int largest = -1;
  for (int i : first.members())
    if (largest < 0 || volume_[i] > volume_[largest]) largest = i;
  for (int i : second.members())
    if (volume_[i] > volume_[largest] || (volume_[i] == volume_[largest] && i < largest))
      largest = i;
  const bool first_moves = !first.contains(largest);
  const PartSet& moving = first_moves ? first : second;
  const PartSet& still = first_moves ? second : first;
  const MovingSide side = first_moves ? MovingSide::first : MovingSide::second;

  const std::vector<Motion> motions = useful_motions(moving, still);
  if (motions.empty()) {
    ++stats_.locally_fixed;
    return Separation::no("locally fixed");
  }
  const auto t0 = Clock::now();
  for (const Motion& m : motions) {
    ++stats_.motions_swept;
    if (!sweeper_.valid_motion(moving, still, m).free()) continue;
    if (m.type == MotionType::rotation) {
      if (std::optional<Motion> exit = sweeper_.rotation_exit(moving, still, m)) {
        stats_.sweep_seconds += seconds_since(t0);
        return Separation::yes(*exit, side, "rotation, then a translation");
      }
      continue;
    }
    stats_.sweep_seconds += seconds_since(t0);
    return Separation::yes(m, side, "free " + std::string(to_string(m.type)));
  }
  stats_.sweep_seconds += seconds_since(t0);

  if (options_.path_planner == nullptr)
    return Separation::no("locally free, every useful motion collides; path planning off");
  const auto t1 = Clock::now();
  ++stats_.path_queries;
  PathQuery q{first, second, options_.path_time_limit, options_.interrupt};
  const PathResult r = options_.path_planner->query(q);
  stats_.path_seconds += seconds_since(t1);
  switch (r.answer) {
    case PathAnswer::movable:
    case PathAnswer::path:
      return Separation::yes(r.motion, r.moving,
                             "path planner: " + std::string(to_string(r.answer)));
    case PathAnswer::constrained:
      constrained_.emplace_back(r.constrained_first, r.constrained_second);
      return Separation::no("path planner: constrained by {" +
                            names_of(*assembly_, r.constrained_first) + "} and {" +
                            names_of(*assembly_, r.constrained_second) + "}");
    case PathAnswer::not_movable:
      return Separation::no("path planner: not movable");
    case PathAnswer::not_known:
      break;
  }
  return Separation::no("path planner: not known" +
                        (r.reason.empty() ? "" : " (" + r.reason + ")"));
}

}  // namespace grasp
