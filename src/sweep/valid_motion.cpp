// VALID-MOTION over part sets and the PREVIOUS-SWEEPS cache (thesis §3.4.2).
#include "grasp/sweep/valid_motion.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>
#include <string>

#include "grasp/model/error.h"
#include "sweep/detail/part_sweep.h"

namespace grasp {

Sweeper::Sweeper(const Assembly& assembly, const SweepOptions& options)
    : assembly_(&assembly),
      tolerance_(options.tolerance > 0.0 ? options.tolerance
                                         : 1e-6 * assembly.bounding_box().diagonal()) {
  if (options.tolerance < 0.0 || !std::isfinite(options.tolerance))
    throw Error(assembly.source, "sweep: negative or non-finite tolerance");
}

bool Sweeper::blocks(int moving, int still, const Motion& motion) {
  const int n = static_cast<int>(assembly_->parts.size());
  if (moving < 0 || moving >= n || still < 0 || still >= n || moving == still)
    throw Error(assembly_->source, "sweep: bad part pair (" + std::to_string(moving) + ", " +
                                       std::to_string(still) + ")");
  if (!motion.sweepable())
    throw Error(assembly_->source,
                "sweep: a " + std::string(to_string(motion.type)) + " motion cannot be swept");
  auto k = std::make_tuple(moving, still, motion);
  if (auto it = previous_sweeps_.find(k); it != previous_sweeps_.end()) {
    ++stats_.hits;
    return it->second;
  }
  ++stats_.misses;
  const Part& a = assembly_->parts[moving];
  const Part& b = assembly_->parts[still];
  const double tol = tolerance_ + a.mesh_deflection + b.mesh_deflection;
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
        const Part& pa = assembly_->parts[moving_parts[a]];
        for (int j : still_parts) {
          const Part& pb = assembly_->parts[j];
          ++stats_.uncached;
          if (sweep_detail::translation_blocks(
                  turned[a], pb.mesh, e, tolerance_ + pa.mesh_deflection + pb.mesh_deflection)) {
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
