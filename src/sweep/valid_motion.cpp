// VALID-MOTION over part sets and the PREVIOUS-SWEEPS cache (thesis §3.4.2).
#include "grasp/sweep/valid_motion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "grasp/model/error.h"
#include "sweep/detail/part_sweep.h"

namespace grasp {

namespace {

// Whether the box `a`, moved along `m` to infinity (a twist or rotation: turned about the axis,
// and advanced along it for a twist), can meet the box `b` grown by `tol`. Conservative: false
// only when no point of `a` can reach `b`, so the sweep's answer there is "not blocked".
bool boxes_may_meet(const Box3& a, const Box3& b0, const Motion& m, double tol) {
  if (a.empty() || b0.empty()) return false;
  const Box3 b = b0.inflated(tol);
  if (m.type == MotionType::translation) {
    // Slabs: the t ≥ 0 at which a + t·d overlaps b along each axis.
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      const double d = m.direction[k];
      if (d == 0.0) {
        if (a.lo[k] > b.hi[k] || a.hi[k] < b.lo[k]) return false;
        continue;
      }
      double lo = (b.lo[k] - a.hi[k]) / d, hi = (b.hi[k] - a.lo[k]) / d;
      if (lo > hi) std::swap(lo, hi);
      t0 = std::max(t0, lo);
      t1 = std::min(t1, hi);
      if (t0 > t1) return false;
    }
    return true;
  }
  // Twist or rotation: a stays within the cylinder about the axis through its farthest corner,
  // and within its axial extent (unbounded ahead for a twist, which advances).
  const Vec3& c = m.axis_point;
  const Vec3& u = m.axis;
  double radius = 0.0, s_lo = std::numeric_limits<double>::infinity(), s_hi = -s_lo;
  for (int i = 0; i < 8; ++i) {
    const Vec3 p((i & 1) ? a.hi.x() : a.lo.x(), (i & 2) ? a.hi.y() : a.lo.y(),
                 (i & 4) ? a.hi.z() : a.lo.z());
    const Vec3 r = p - c;
    const double s = r.dot(u);
    radius = std::max(radius, (r - s * u).norm());
    s_lo = std::min(s_lo, s);
    s_hi = std::max(s_hi, s);
  }
  if (m.type == MotionType::twist) s_hi = std::numeric_limits<double>::infinity();
  const Vec3 bc = b.center() - c;
  const double b_radius = 0.5 * b.diagonal();
  const double b_s = bc.dot(u);
  if (b_s + b_radius < s_lo || b_s - b_radius > s_hi) return false;
  return (bc - b_s * u).norm() - b_radius <= radius;
}

}  // namespace

Sweeper::Sweeper(const Assembly& assembly, const SweepOptions& options)
    : assembly_(&assembly),
      tolerance_(options.tolerance > 0.0 ? options.tolerance
                                         : 1e-6 * assembly.bounding_box().diagonal()) {
  if (options.tolerance < 0.0 || !std::isfinite(options.tolerance))
    throw Error(assembly.source, "sweep: negative or non-finite tolerance");
  for (const Part& p : assembly.parts) boxes_.push_back(p.mesh.bounding_box());
  const int n = static_cast<int>(assembly.parts.size());
  for (const SweepOverlap& o : options.overlaps) {
    if (o.a < 0 || o.a >= n || o.b < 0 || o.b >= n || o.a == o.b || !(o.depth >= 0.0) ||
        !std::isfinite(o.depth))
      throw Error(assembly.source, "sweep: bad overlap (" + std::to_string(o.a) + ", " +
                                       std::to_string(o.b) + ")");
    double& d = overlap_depth_[std::minmax(o.a, o.b)];
    d = std::max(d, o.depth);
  }
}

double Sweeper::pair_tolerance(int i, int j) const {
  double tol = tolerance_ + assembly_->parts[i].mesh_deflection + assembly_->parts[j].mesh_deflection;
  if (auto it = overlap_depth_.find(std::minmax(i, j)); it != overlap_depth_.end()) tol += it->second;
  return tol;
}

bool Sweeper::blocks(int moving, int still, const Motion& motion) {
  const int n = static_cast<int>(assembly_->parts.size());
  if (moving < 0 || moving >= n || still < 0 || still >= n || moving == still)
    throw Error(assembly_->source, "sweep: bad part pair (" + std::to_string(moving) + ", " +
                                       std::to_string(still) + ")");
  if (!motion.sweepable())
    throw Error(assembly_->source,
                "sweep: a " + std::string(to_string(motion.type)) + " motion cannot be swept");
  const Part& a = assembly_->parts[moving];
  const Part& b = assembly_->parts[still];
  const double tol = pair_tolerance(moving, still);
  // A little more than the tolerance, so that round-off in the box test never culls a pair the
  // exact test would call blocked.
  if (!boxes_may_meet(boxes_[moving], boxes_[still], motion,
                      2.0 * tol + 1e-9 * (1.0 + boxes_[still].diagonal()))) {
    ++stats_.culled;
    return false;
  }
  auto k = std::make_tuple(moving, still, motion);
  if (auto it = previous_sweeps_.find(k); it != previous_sweeps_.end()) {
    ++stats_.hits;
    return it->second;
  }
  ++stats_.misses;
  // A twist's axis is its direction of advance (canonical form), so only "advancing or not"
  // reaches the closure test.
  const bool blocked =
      motion.type == MotionType::translation
          ? sweep_detail::translation_blocks(a.mesh, b.mesh, motion.direction, tol)
          : sweep_detail::twist_blocks(a.mesh, b.mesh, motion.axis_point, motion.axis,
                                       motion.type == MotionType::twist ? 1.0 : 0.0, tol);
  previous_sweeps_.emplace(std::move(k), blocked);
  return blocked;
}

SweepResult Sweeper::valid_motion(const PartSet& moving, const PartSet& still,
                                  const Motion& motion) {
  const int n = static_cast<int>(assembly_->parts.size());
  if (moving.universe() != n || still.universe() != n)
    throw Error(assembly_->source, "sweep: part set of another assembly");
  PartSet both = moving;
  both &= still;
  if (!both.empty()) throw Error(assembly_->source, "sweep: moving and still sets overlap");
  SweepResult result;
  const std::vector<int> still_parts = still.members();
  for (int i : moving.members())
    for (int j : still_parts)
      if (blocks(i, j, motion)) result.blocking.push_back({i, j});
  return result;
}

std::optional<Motion> Sweeper::rotation_exit(const PartSet& moving, const PartSet& still,
                                             const Motion& motion) {
  if (motion.type != MotionType::rotation)
    throw Error(assembly_->source, "sweep: rotation_exit needs a rotation");
  const std::vector<int> still_parts = still.members();
  const std::vector<int> moving_parts = moving.members();
  std::vector<Vec3> exits = {motion.axis, -motion.axis};
  for (int k = 0; k < 3; ++k) {
    for (double sign : {1.0, -1.0}) {
      const Vec3 e = sign * Vec3::Unit(k);
      if (std::abs(e.dot(motion.axis)) < 1.0 - 1e-12) exits.push_back(e);
    }
  }
  constexpr int kSteps = 72;
  for (int step = 1; step <= kSteps; ++step) {
    const double theta = 2.0 * std::numbers::pi * step / kSteps;
    // Turn about the axis line: p ↦ c + R (p − c).
    Pose turn;
    turn.rotation = Eigen::AngleAxisd(theta, motion.axis).toRotationMatrix();
    turn.translation = motion.axis_point - turn.rotation * motion.axis_point;
    std::vector<TriangleMesh> turned;
    for (int i : moving_parts) {
      turned.push_back(assembly_->parts[i].mesh);
      turned.back().transform(turn);
    }
    for (const Vec3& e : exits) {
      bool blocked = false;
      for (std::size_t a = 0; a < moving_parts.size() && !blocked; ++a) {
        for (int j : still_parts) {
          ++stats_.uncached;
          if (sweep_detail::translation_blocks(turned[a], assembly_->parts[j].mesh, e,
                                               pair_tolerance(moving_parts[a], j))) {
            blocked = true;
            break;
          }
        }
      }
      if (!blocked) return Motion::rotation(motion.axis_point, motion.axis, theta, e);
    }
  }
  return std::nullopt;
}

void Sweeper::clear_cache() {
  previous_sweeps_.clear();
  stats_ = {};
}

}  // namespace grasp
