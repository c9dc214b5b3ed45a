// SEPARABLE (thesis fig. 3.10) over the motion and sweep modules.
#include "grasp/plan/separable.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "grasp/model/error.h"
#include "grasp/motion/useful_directions.h"
#include "grasp/plan/path_planner.h"

namespace grasp {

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

GeometricSeparability::GeometricSeparability(PlanningContext& context) : context_(&context) {
  const Assembly& a = context.assembly();  // throws without geometry
  for (const Part& p : a.parts) volume_.push_back(std::abs(p.mesh.volume()));
}

GeometricSeparability::GeometricSeparability(const Assembly& assembly, const ConnectionGraph& graph,
                                             PlanRequest request)
    : own_context_(std::make_unique<PlanningContext>(assembly, graph, std::move(request))),
      context_(own_context_.get()) {
  for (const Part& p : assembly.parts) volume_.push_back(std::abs(p.mesh.volume()));
}

GeometricSeparability::~GeometricSeparability() = default;

void GeometricSeparability::extra_stats(SeparableStats& s) const {
  s = stats_;
  s.exact_cones = context_->cones().misses();
  s.exact_cone_hits = context_->cones().hits();
}

std::optional<Separation> GeometricSeparability::fixed_pair_stage(const PartSet& first,
                                                                  const PartSet& second) const {
  // Declared fixed pairs (glued, press-fit, welded) are never separated: App. A.1's "fixed"
  // relations, honoured before any geometry.
  const Assembly& a = context_->assembly();
  for (const FixedPair& f : a.fixed) {
    if ((first.contains(f.a) && second.contains(f.b)) ||
        (first.contains(f.b) && second.contains(f.a))) {
      return Separation::no("'" + a.parts[f.a].name + "' and '" + a.parts[f.b].name +
                                "' are declared " + std::string(to_string(f.kind)),
                            SeparationStage::fixed_pair);
    }
  }
  return std::nullopt;
}

std::optional<Separation> GeometricSeparability::constrained_stage(const PartSet& first,
                                                                   const PartSet& second) const {
  for (const auto& [c1, c2] : constrained_) {
    const bool straight = c1.is_subset_of(first) && c2.is_subset_of(second);
    if (straight || (c1.is_subset_of(second) && c2.is_subset_of(first))) {
      Separation s =
          Separation::no("constrained by an earlier path-planner answer", SeparationStage::constrained);
      s.constrained_first = straight ? c1 : c2;
      s.constrained_second = straight ? c2 : c1;
      return s;
    }
  }
  return std::nullopt;
}

MovingSide GeometricSeparability::moving_side(const PartSet& first, const PartSet& second) const {
  // The side holding the largest part stays put.
  int largest = -1;
  for (int i : first.members())
    if (largest < 0 || volume_[i] > volume_[largest]) largest = i;
  for (int i : second.members())
    if (largest < 0 || volume_[i] > volume_[largest] ||
        (volume_[i] == volume_[largest] && i < largest))
      largest = i;
  return first.contains(largest) ? MovingSide::second : MovingSide::first;
}

std::vector<Motion> GeometricSeparability::useful_motions(const PartSet& moving,
                                                          const PartSet& still) {
  PlanningContext& ctx = *context_;
  const ConnectionGraph& g = ctx.graph();
  const FreedomOptions& fo = ctx.freedom();
  const MotionModel model = ctx.request().separable.motions;
  const double cos_tol = std::cos(fo.angular_tolerance);
  const double tol = ctx.tolerance();
  // The contacts (hence the cones) depend on the still side only through the moving side's
  // neighbours in it; the symmetry filter of the rigid model needs the whole still side.
  PartSet touching(moving.universe());
  for (int i : moving.members()) touching |= ctx.neighbours(i);
  touching &= still;
  const bool rigid = model == MotionModel::rigid;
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
  if (model != MotionModel::translations) {
    const std::vector<BoundaryContact> contacts = boundary_contacts(g, moving, touching);
    // Hybrid: the 6-D computation only where a threaded contact makes it the small special case
    // of §3.3.3 (its screws); rigid: always, special cases first.
    if (rigid || has_axial_contact(contacts, /*threads_only=*/true)) {
      const TwistCone f = twist_freedom(g, moving, touching, fo);
      const std::vector<PartSymmetry> syms =
          rigid ? motion_symmetries(ctx.part_symmetries(), g, moving, still, fo)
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
  freedom_cache_.emplace(std::move(key), motions);
  return motions;
}

std::optional<Motion> GeometricSeparability::rotation_exit_stage(const PartSet& moving,
                                                                 const PartSet& still,
                                                                 const Motion& rotation) {
  return context_->sweeper().rotation_exit(moving, still, rotation);
}

std::optional<Separation> GeometricSeparability::sweep_stage(const PartSet& moving,
                                                             const PartSet& still, MovingSide side,
                                                             const std::vector<Motion>& motions,
                                                             std::vector<MotionTrial>& trials) {
  Sweeper& sweeper = context_->sweeper();
  const auto t0 = Clock::now();
  std::optional<Separation> found;
  for (const Motion& m : motions) {
    ++stats_.motions_swept;
    SweepResult r = sweeper.valid_motion(moving, still, m);
    const bool free = r.free();
    trials.push_back({m, std::move(r.blocking)});
    if (!free) continue;
    if (m.type == MotionType::rotation) {
      if (std::optional<Motion> exit = rotation_exit_stage(moving, still, m)) {
        found = Separation::yes(*exit, side, "rotation, then a translation",
                                SeparationStage::rotation_exit);
        break;
      }
      continue;
    }
    found =
        Separation::yes(m, side, "free " + std::string(to_string(m.type)), SeparationStage::sweep);
    break;
  }
  stats_.sweep_seconds += seconds_since(t0);
  return found;
}

Separation GeometricSeparability::path_stage(const PartSet& first, const PartSet& second) {
  PathPlanner* planner = context_->path_planner();
  if (planner == nullptr)
    return Separation::no("locally free, every useful motion collides; path planning off",
                          SeparationStage::path_planner);
  const Assembly& a = context_->assembly();
  const auto t1 = Clock::now();
  ++stats_.path_queries;
  PathQuery q{first, second, context_->request().separable.path_time_limit, context_->interrupt()};
  const PathResult r = planner->query(q);
  stats_.path_seconds += seconds_since(t1);
  constexpr SeparationStage kStage = SeparationStage::path_planner;
  switch (r.answer) {
    case PathAnswer::movable:
    case PathAnswer::path:
      return Separation::yes(r.motion, r.moving,
                             "path planner: " + std::string(to_string(r.answer)), kStage);
    case PathAnswer::constrained: {
      constrained_.emplace_back(r.constrained_first, r.constrained_second);
      Separation s = Separation::no("path planner: constrained by {" +
                                        names_of(a, r.constrained_first) + "} and {" +
                                        names_of(a, r.constrained_second) + "}",
                                    kStage);
      s.constrained_first = r.constrained_first;
      s.constrained_second = r.constrained_second;
      return s;
    }
    case PathAnswer::not_movable:
      return Separation::no("path planner: not movable", kStage);
    case PathAnswer::not_known:
      break;
  }
  return Separation::no("path planner: not known" + (r.reason.empty() ? "" : " (" + r.reason + ")"),
                        kStage);
}

Separation GeometricSeparability::decide(const PartSet& first, const PartSet& second) {
  const Assembly& a = context_->assembly();
  const int n = static_cast<int>(a.parts.size());
  if (first.universe() != n || second.universe() != n)
    throw Error(a.source, "SEPARABLE: part set of another assembly");
  PartSet both = first;
  both &= second;
  if (first.empty() || second.empty() || !both.empty())
    throw Error(a.source, "SEPARABLE: the two sides must be non-empty and disjoint");

  if (std::optional<Separation> s = fixed_pair_stage(first, second)) return std::move(*s);
  if (std::optional<Separation> s = constrained_stage(first, second)) return std::move(*s);
  const MovingSide side = moving_side(first, second);
  const PartSet& moving = side == MovingSide::first ? first : second;
  const PartSet& still = side == MovingSide::first ? second : first;
  const std::vector<Motion> motions = useful_motions(moving, still);
  if (motions.empty()) {
    Separation s = Separation::no("locally fixed", SeparationStage::local_freedom);
    s.moving = side;
    return s;
  }
  std::vector<MotionTrial> trials;
  std::optional<Separation> swept = sweep_stage(moving, still, side, motions, trials);
  Separation s = swept ? std::move(*swept) : path_stage(first, second);
  if (!s.separable) s.moving = side;
  s.trials = std::move(trials);
  return s;
}

}  // namespace grasp
