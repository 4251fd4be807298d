/**
 * A test rig for the reach: a generator that writes a fixed input pose (the rest pose), the
 * reach on top of it, a coordinator stepped at 60 Hz; plus, written independently of the
 * code under test, the arm's limit parameterization (swing-twist about the bone, the elbow's
 * hinge angle), random arm configurations inside the limits and the hand's position.
 */
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import {
  createChoreographerRegistry, createCoordinator, createPoseNodeRegistry, type ChoreographerType, type Coordinator, type RootState,
} from '../../../src/core/coordinator/index.ts';
import { compilePoseGraph, validatePoseGraph, type PoseGraphDef } from '../../../src/core/posegraph/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { reachType } from '../../../src/choreographers/reach/index.ts';
import type { Rng } from '../../helpers/rng.ts';
import { fixedPoseType } from '../../helpers/fixed-pose-type.ts';

export const DT = 1 / 60;
export const RAD = 180 / Math.PI;
type Q = [number, number, number, number];
type V = [number, number, number];

/** The default limits, degrees (as documented in reach-params.ts). */
export const LIMITS = { shoulderSwing: 20, shoulderTwist: 10, upperSwing: 130, upperTwist: 90, elbowMin: 0, elbowMax: 150 };


export interface ReachRig {
  skeleton: SkeletonDef;
  coordinator: Coordinator;
  root: RootState;
  input: { t: Float32Array; r: Float32Array };
  frame: number;
  run(n: number): void;
  /** World position of joint j in the final pose. */
  worldPos(j: number): V;
  /** Sends reachFor (expects it accepted). */
  reachFor(target: readonly number[]): void;
}

export function makeReachRig(params: Record<string, unknown> = {}, skeleton: SkeletonDef = createBuiltinSkeleton(), joints?: string[]): ReachRig {
  const input = { t: skeleton.restT.slice(), r: skeleton.restR.slice() };
  const registry = createPoseNodeRegistry(createChoreographerRegistry([fixedPoseType(input) as ChoreographerType<never>, reachType as unknown as ChoreographerType<never>]), [], []);
  const doc: PoseGraphDef = {
    kind: 'posegraph', schemaVersion: 1, params: {},
    nodes: [
      { id: 'pose', type: 'choreographer', choreographer: 'fixedPose' },
      { id: 'reach', type: 'choreographer', choreographer: 'reach', params, ...(joints ? { joints } : {}) },
      { id: 'output', type: 'output' },
    ],
    edges: [{ from: 'pose', to: 'reach' }, { from: 'reach', to: 'output' }],
  };
  const v = validatePoseGraph(doc, registry, skeleton);
  if (!v.ok) throw new Error(JSON.stringify(v.diagnostics));
  const coordinator = createCoordinator(compilePoseGraph(v.graph, registry, skeleton), { registry, skeleton, clips: createClipLibrary([]) });
  const root: RootState = { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
  const rng = { next: () => 0.5 };
  const clock = { dt: DT, time: 0, frame: 0 };
  const n = skeleton.parents.length, wT = new Float64Array(3 * n), wR = new Float64Array(4 * n);
  const rig: ReachRig = {
    skeleton, coordinator, root, input, frame: 0,
    run(k) {
      for (let i = 0; i < k; i++) {
        clock.frame = rig.frame; clock.time = rig.frame * DT;
        coordinator.update(clock, root, rng);
        rig.frame++;
      }
    },
    worldPos(j) {
      computeWorldTransforms(skeleton, coordinator.finalPose.t, coordinator.finalPose.r, wT, wR);
      return modelToWorld(root, [wT[3 * j], wT[3 * j + 1], wT[3 * j + 2]]);
    },
    reachFor(target) {
      if (!coordinator.send('reach', { type: 'reachFor', data: { target } })) throw new Error(JSON.stringify(coordinator.diagnostics()));
    },
  };
  return rig;
}

export function modelToWorld(root: RootState, p: V): V {
  const c = Math.cos(root.heading), s = Math.sin(root.heading);
  return [root.position[0] + c * p[0] + s * p[2], root.position[1] + p[1], root.position[2] - s * p[0] + c * p[2]];
}

export function mul(a: Q, b: Q): Q {
  return [a[0] * b[3] + a[3] * b[0] + a[1] * b[2] - a[2] * b[1], a[1] * b[3] + a[3] * b[1] + a[2] * b[0] - a[0] * b[2], a[2] * b[3] + a[3] * b[2] + a[0] * b[1] - a[1] * b[0], a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]];
}
const conj = (q: Q): Q => [-q[0], -q[1], -q[2], q[3]];
const norm = (v: V): V => { const l = Math.hypot(...v); return [v[0] / l, v[1] / l, v[2] / l]; };
const axisAngle = (a: V, angle: number): Q => [a[0] * Math.sin(angle / 2), a[1] * Math.sin(angle / 2), a[2] * Math.sin(angle / 2), Math.cos(angle / 2)];

/** The arm's joints on the skeleton: shoulder, upper arm, lower arm, hand. */
export function armJoints(skeleton: SkeletonDef, side: 'left' | 'right' = 'right'): [number, number, number, number] {
  const h = skeleton.humanoid;
  return [h[`${side}Shoulder`], h[`${side}UpperArm`], h[`${side}LowerArm`], h[`${side}Hand`]] as [number, number, number, number];
}

/** Bone axes (shoulder, upper arm) and the elbow's hinge axis, for identity rests. */
export function armAxes(skeleton: SkeletonDef, side: 'left' | 'right' = 'right'): { bone: [V, V]; hinge: V } {
  const [, upper, lower, hand] = armJoints(skeleton, side);
  const t = (j: number): V => [skeleton.restT[3 * j], skeleton.restT[3 * j + 1], skeleton.restT[3 * j + 2]];
  const f = norm(t(hand));
  return { bone: [norm(t(upper)), norm(t(lower))], hinge: norm([f[1], -f[0], 0]) };
}

/** Swing-twist of q about unit axis a: swing angle (deg, >= 0) and signed twist angle (deg). */
export function swingTwistDeg(q: Q, a: V): { swing: number; twist: number } {
  const p = q[0] * a[0] + q[1] * a[1] + q[2] * a[2];
  const l = Math.hypot(p, q[3]);
  const tw: Q = l > 1e-12 ? [a[0] * p / l, a[1] * p / l, a[2] * p / l, q[3] / l] : [0, 0, 0, 1];
  const sw = mul(q, conj(tw));
  let twist = 2 * Math.atan2(p / (l || 1), q[3] / (l || 1));
  if (twist > Math.PI) twist -= 2 * Math.PI;
  if (twist <= -Math.PI) twist += 2 * Math.PI;
  return { swing: 2 * Math.atan2(Math.hypot(sw[0], sw[1], sw[2]), Math.abs(sw[3])) * RAD, twist: twist * RAD };
}

/** The limit parameters of the arm in a pose's local rotations (rests are identity). */
export function armAngles(skeleton: SkeletonDef, r: ArrayLike<number>, side: 'left' | 'right' = 'right') {
  const [shoulder, upper, lower] = armJoints(skeleton, side);
  const ax = armAxes(skeleton, side);
  const q = (j: number): Q => [r[4 * j], r[4 * j + 1], r[4 * j + 2], r[4 * j + 3]];
  const s = swingTwistDeg(q(shoulder), ax.bone[0]), u = swingTwistDeg(q(upper), ax.bone[1]);
  const e = swingTwistDeg(q(lower), ax.hinge);
  return { shoulderSwing: s.swing, shoulderTwist: s.twist, upperSwing: u.swing, upperTwist: u.twist, elbow: e.twist, elbowOffAxis: e.swing };
}

/** A random rotation relative to rest inside a cone of `maxSwing` deg and a twist range of +-maxTwist deg about `bone`. */
function randomBall(rng: Rng, bone: V, maxSwing: number, maxTwist: number): Q {
  const twist = axisAngle(bone, (2 * rng() - 1) * maxTwist / RAD);
  // a random axis perpendicular to the bone
  const r: V = norm([rng() - 0.5, rng() - 0.5, rng() - 0.5]);
  const d = r[0] * bone[0] + r[1] * bone[1] + r[2] * bone[2];
  const perp = norm([r[0] - d * bone[0], r[1] - d * bone[1], r[2] - d * bone[2]]);
  const swing = axisAngle(perp, Math.acos(1 - rng() * (1 - Math.cos(maxSwing / RAD)))); // uniform over the cap
  return mul(swing, twist);
}

/** A random arm configuration inside the default limits: local rotations of shoulder, upper arm, elbow. */
export function randomArm(rng: Rng, skeleton: SkeletonDef, side: 'left' | 'right' = 'right'): [Q, Q, Q] {
  const ax = armAxes(skeleton, side);
  return [
    randomBall(rng, ax.bone[0], LIMITS.shoulderSwing, LIMITS.shoulderTwist),
    randomBall(rng, ax.bone[1], LIMITS.upperSwing, LIMITS.upperTwist),
    axisAngle(ax.hinge, (LIMITS.elbowMin + rng() * (LIMITS.elbowMax - LIMITS.elbowMin)) / RAD),
  ];
}

/** The hand's model position for the rest pose with the arm set to `arm`. */
export function handModelPosition(skeleton: SkeletonDef, arm: [Q, Q, Q], side: 'left' | 'right' = 'right'): V {
  const joints = armJoints(skeleton, side);
  const r = skeleton.restR.slice();
  for (let i = 0; i < 3; i++) r.set(arm[i], 4 * joints[i]);
  const n = skeleton.parents.length, wT = new Float64Array(3 * n), wR = new Float64Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, r, wT, wR);
  const h = joints[3];
  return [wT[3 * h], wT[3 * h + 1], wT[3 * h + 2]];
}

/** Joint j's model position in the rest pose. */
export function restModelPosition(skeleton: SkeletonDef, j: number): V {
  const n = skeleton.parents.length, wT = new Float64Array(3 * n), wR = new Float64Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, skeleton.restR, wT, wR);
  return [wT[3 * j], wT[3 * j + 1], wT[3 * j + 2]];
}
