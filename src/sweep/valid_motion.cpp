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
#include "grasp/model/tolerances.h"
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

// The mesh moved inwards by `delta`: each vertex along its angle-weighted normal, far enough
// that every face at it moves in by at least delta (at a 90° edge both faces move by delta
// exactly; the push is capped at twice delta for sharper corners).
TriangleMesh eroded(const TriangleMesh& mesh, double delta) {
  const std::size_t n = mesh.vertices.size();
  std::vector<Vec3> sum(n, Vec3::Zero());
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const Vec3 nt = mesh.normal(t);
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = mesh.corner(t, (k + 1) % 3) - mesh.corner(t, k);
      const Vec3 e2 = mesh.corner(t, (k + 2) % 3) - mesh.corner(t, k);
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      sum[static_cast<std::size_t>(mesh.triangles[t][k])] += angle * nt;
    }
  }
  std::vector<double> least(n, 1.0);
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const Vec3 nt = mesh.normal(t);
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(mesh.triangles[t][k]);
      if (sum[v].norm() > 0.0) least[v] = std::min(least[v], sum[v].normalized().dot(nt));
    }
  }
  TriangleMesh out = mesh;
  for (std::size_t v = 0; v < n; ++v) {
    if (!(sum[v].norm() > 0.0)) continue;
    out.vertices[v] -= sum[v].normalized() * (delta / std::max(0.5, least[v]));
  }
  return out;
}

}  // namespace

Sweeper::Sweeper(const Assembly& assembly, const SweepOptions& options)
    : assembly_(&assembly),
      tolerance_(options.tolerance > 0.0 ? options.tolerance : default_length_tolerance(assembly)) {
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
  return tolerance_ + assembly_->parts[i].mesh_deflection + assembly_->parts[j].mesh_deflection;
}

const TriangleMesh& Sweeper::moving_mesh(int moving, int still) {
  const auto it = overlap_depth_.find(std::minmax(moving, still));
  if (it == overlap_depth_.end()) return assembly_->parts[moving].mesh;
  auto [e, fresh] = eroded_.try_emplace({moving, still});
  if (fresh) e->second = eroded(assembly_->parts[moving].mesh, it->second);
  return e->second;
}

bool Sweeper::blocks(int moving, int still, const Motion& motion) {
  const int n = static_cast<int>(assembly_->parts.size());
  if (moving < 0 || moving >= n || still < 0 || still >= n || moving == still)
    throw Error(assembly_->source, "sweep: bad part pair (" + std::to_string(moving) + ", " +
                                       std::to_string(still) + ")");
  if (!motion.sweepable())
    throw Error(assembly_->source,
                "sweep: a " + std::string(to_string(motion.type)) + " motion cannot be swept");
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
  const TriangleMesh& am = moving_mesh(moving, still);
  const bool blocked =
      motion.type == MotionType::translation
          ? sweep_detail::translation_blocks(am, b.mesh, motion.direction, tol)
          : sweep_detail::twist_blocks(am, b.mesh, motion.axis_point, motion.axis,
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
    // Per moving part and still part: a part overlapping that still part turns eroded.
    std::vector<std::vector<TriangleMesh>> turned;
    for (int i : moving_parts) {
      turned.emplace_back();
      for (int j : still_parts) {
        turned.back().push_back(moving_mesh(i, j));
        turned.back().back().transform(turn);
      }
    }
    for (const Vec3& e : exits) {
      bool blocked = false;
      for (std::size_t a = 0; a < moving_parts.size() && !blocked; ++a) {
        for (std::size_t k = 0; k < still_parts.size(); ++k) {
          const int j = still_parts[k];
          ++stats_.uncached;
          if (sweep_detail::translation_blocks(turned[a][k], assembly_->parts[j].mesh, e,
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
