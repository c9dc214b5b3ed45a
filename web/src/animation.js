// The animation of an assembly sequence: where every part is at time tau. The same rules as
// include/grasp/report/animation.h (docs/report.md, "The animation"); the browser test
// (tests/web/report_test.mjs) checks them against its own reading of the plan JSON.
//
// Steps are in assembly order; step k plays during [k, k + 1] with u_k(tau) = clamp(k + 1 - tau)
// (1 = apart, 0 = in place). A step's motion is stored as disassembly: stepPlacement(step, u) is
// the moving side's placement after a fraction u of its removal.

import { Matrix4, Quaternion, Vector3 } from 'three';

const TWO_PI = 2 * Math.PI;

export function stepParameter(k, tau) {
  return Math.min(1, Math.max(0, k + 1 - tau));
}

function vec(a) {
  return new Vector3(a[0], a[1], a[2]);
}

function translation(v, s) {
  return new Matrix4().makeTranslation(v.x * s, v.y * s, v.z * s);
}

// x -> p + R(axis, angle)(x - p), right-handed about the unit axis.
function rotationAbout(point, axis, angle) {
  const p = vec(point);
  const r = new Matrix4().makeRotationAxis(vec(axis).normalize(), angle);
  return new Matrix4().makeTranslation(p.x, p.y, p.z).multiply(r)
    .multiply(new Matrix4().makeTranslation(-p.x, -p.y, -p.z));
}

function quaternionOf(wxyz) {
  return new Quaternion(wxyz[1], wxyz[2], wxyz[3], wxyz[0]).normalize();
}

// The placement along a path's poses (relative to the assembled pose: x -> R(q) x + position):
// the identity, then the poses, each segment an equal share of u; positions linear, rotations
// by slerp (the shorter way, as Eigen's).
function pathPlacement(poses, u) {
  const m = poses ? poses.length : 0;
  if (m === 0) return new Matrix4();
  const t = u * m;
  const i = Math.min(Math.floor(t), m - 1);
  const f = t - i;
  const fromP = i === 0 ? new Vector3() : vec(poses[i - 1].position);
  const fromQ = i === 0 ? new Quaternion() : quaternionOf(poses[i - 1].quaternion);
  const toP = vec(poses[i].position);
  const toQ = quaternionOf(poses[i].quaternion);
  const p = fromP.clone().lerp(toP, f);
  const q = fromQ.clone().slerp(toQ, f);
  return new Matrix4().compose(p, q, new Vector3(1, 1, 1));
}

// step: {motion, travel, direction} (a DATA animation step, or an AND-arc with its
// arc_animation entry). Returns a new Matrix4.
export function stepPlacement(step, u) {
  const motion = step.motion || { type: 'unspecified' };
  const travel = step.travel || 0;
  switch (motion.type) {
    case 'translation':
      return translation(vec(motion.direction), u * travel);
    case 'twist': {
      const a = vec(motion.axis).normalize();
      const s = u * travel;
      const turn = rotationAbout(motion.axis_point, motion.axis, (TWO_PI * s) / motion.pitch);
      return translation(a, s).multiply(turn);
    }
    case 'rotation': {
      if (u <= 0.5) return rotationAbout(motion.axis_point, motion.axis, 2 * u * motion.angle);
      const turn = rotationAbout(motion.axis_point, motion.axis, motion.angle);
      return translation(vec(motion.exit), (2 * u - 1) * travel).multiply(turn);
    }
    case 'path':
      return pathPlacement(motion.poses, u);
    default:
      return translation(vec(step.direction || [0, 0, 1]), u * travel);
  }
}

// How many turns a step makes (twists only): the viewer plays many turns more slowly.
export function stepTurns(step) {
  const m = step.motion;
  if (!m || m.type !== 'twist' || !m.pitch) return 0;
  return Math.abs((step.travel || 0) / m.pitch);
}

export class SequenceAnimation {
  // steps: DATA.animation.steps; firstStep: DATA.animation.first_step; partCount: parts.
  constructor(steps, firstStep, partCount) {
    this.steps = steps || [];
    this.firstStep = [];
    this.movesOf = [];
    for (let p = 0; p < partCount; ++p) {
      this.firstStep.push(firstStep && firstStep[p] !== undefined ? firstStep[p] : -1);
      this.movesOf.push([]);
    }
    this.steps.forEach((step, k) => {
      for (const p of step.moving || []) if (p >= 0 && p < partCount) this.movesOf[p].push(k);
    });
  }

  get length() {
    return this.steps.length;
  }

  // Part p's placement at time tau: T_kmax ∘ … ∘ T_kmin over the steps that move it.
  placement(p, tau) {
    const m = new Matrix4();
    for (const k of this.movesOf[p]) m.premultiply(stepPlacement(this.steps[k], stepParameter(k, tau)));
    return m;
  }

  visible(p, tau) {
    const f = this.firstStep[p];
    return f === -1 || tau >= f;
  }

  // The placements of the steps after k that move step k's moving side, all at u = 1 (as they
  // are during step k), composed latest outermost.
  outerPlacement(k) {
    const m = new Matrix4();
    const moving = this.steps[k].moving || [];
    if (moving.length === 0) return m;
    for (const k2 of this.movesOf[moving[0]]) {
      if (k2 > k) m.premultiply(stepPlacement(this.steps[k2], 1));
    }
    return m;
  }

  // The world path of step k's marker from u = 1 to u = 0.
  trajectory(k) {
    const step = this.steps[k];
    return markerPath(step, this.outerPlacement(k));
  }
}

function sampleCount(step) {
  const m = step.motion || {};
  if (m.type === 'twist') return Math.min(4096, Math.max(64, Math.ceil(stepTurns(step) * 32)));
  if (m.type === 'path') return Math.min(4096, Math.max(64, (m.poses ? m.poses.length : 1) * 16));
  if (m.type === 'rotation') return 96;
  return 1;
}

// Points of the marker's path from u = 1 to u = 0 under stepPlacement, `outer` applied after.
export function markerPath(step, outer) {
  const n = sampleCount(step);
  const marker = vec(step.marker || [0, 0, 0]);
  const points = [];
  for (let i = 0; i <= n; ++i) {
    const u = 1 - i / n;
    const m = stepPlacement(step, u);
    if (outer) m.premultiply(outer);
    points.push(marker.clone().applyMatrix4(m));
  }
  return points;
}
