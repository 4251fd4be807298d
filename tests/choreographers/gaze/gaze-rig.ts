/**
 * A test rig for the gaze: a generator that writes a fixed input pose, the gaze on top of it,
 * and a coordinator stepped at 60 Hz; plus the decomposition of a joint's offset into the
 * yaw and pitch the gaze's limits bound (independent of the code under test).
 */
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { createClipLibrary } from '../../../src/core/clip/index.ts';
import {
  createChoreographerRegistry, createCoordinator, createPoseNodeRegistry, type ChoreographerType, type Coordinator, type RootState,
} from '../../../src/core/coordinator/index.ts';
import { compilePoseGraph, validatePoseGraph, type PoseGraphDef } from '../../../src/core/posegraph/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { gazeType } from '../../../src/choreographers/gaze/index.ts';
import { fixedPoseType } from '../../helpers/fixed-pose-type.ts';

export const DT = 1 / 60;
export const RAD = 180 / Math.PI;


export interface GazeRig {
  skeleton: SkeletonDef;
  coordinator: Coordinator;
  root: RootState;
  input: { t: Float32Array; r: Float32Array };
  frame: number;
  /** Runs n frames. */
  run(n: number): void;
  /** Model-space rotations of the final pose (4 per joint). */
  world(): Float64Array;
}

/** The rig with gaze params `params`; the input pose is the rest pose unless given. */
export function makeGazeRig(params: Record<string, unknown> = {}, skeleton: SkeletonDef = createBuiltinSkeleton()): GazeRig {
  const input = { t: skeleton.restT.slice(), r: skeleton.restR.slice() };
  const registry = createPoseNodeRegistry(createChoreographerRegistry([fixedPoseType(input) as ChoreographerType<never>, gazeType as unknown as ChoreographerType<never>]), [], []);
  const doc: PoseGraphDef = {
    kind: 'posegraph', schemaVersion: 1, params: {},
    nodes: [
      { id: 'pose', type: 'choreographer', choreographer: 'fixedPose' },
      { id: 'gaze', type: 'choreographer', choreographer: 'gaze', params },
      { id: 'output', type: 'output' },
    ],
    edges: [{ from: 'pose', to: 'gaze' }, { from: 'gaze', to: 'output' }],
  };
  const v = validatePoseGraph(doc, registry, skeleton);
  if (!v.ok) throw new Error(JSON.stringify(v.diagnostics));
  const coordinator = createCoordinator(compilePoseGraph(v.graph, registry, skeleton), { registry, skeleton, clips: createClipLibrary([]) });
  const root: RootState = { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
  const rng = { next: () => 0.5 };
  const clock = { dt: DT, time: 0, frame: 0 };
  const wT = new Float64Array(3 * skeleton.parents.length), wR = new Float64Array(4 * skeleton.parents.length);
  const rig: GazeRig = {
    skeleton, coordinator, root, input, frame: 0,
    run(n) {
      for (let i = 0; i < n; i++) {
        clock.frame = rig.frame; clock.time = rig.frame * DT;
        coordinator.update(clock, root, rng);
        rig.frame++;
      }
    },
    world() {
      computeWorldTransforms(skeleton, coordinator.finalPose.t, coordinator.finalPose.r, wT, wR);
      return wR;
    },
  };
  return rig;
}

function mul(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number): number[] {
  const ax = a[ao], ay = a[ao + 1], az = a[ao + 2], aw = a[ao + 3];
  const bx = b[bo], by = b[bo + 1], bz = b[bo + 2], bw = b[bo + 3];
  return [ax * bw + aw * bx + ay * bz - az * by, ay * bw + aw * by + az * bx - ax * bz, az * bw + aw * bz + ax * by - ay * bx, aw * bw - ax * bx - ay * by - az * bz];
}
const conj = (q: number[]): number[] => [-q[0], -q[1], -q[2], q[3]];

/**
 * The offset joint j adds on top of its input rotation, in model space:
 * D = Wout_j * conj(Wout_parent * localIn_j), split D = swing * twist about model up. Returns
 * the twist angle (yaw, signed, degrees) and the swing angle (pitch, unsigned, degrees).
 */
export function offsetYawPitchDeg(rig: GazeRig, j: number): { yaw: number; pitch: number } {
  const w = rig.world();
  const p = rig.skeleton.parents[j];
  const parentW = p >= 0 ? [w[4 * p], w[4 * p + 1], w[4 * p + 2], w[4 * p + 3]] : [0, 0, 0, 1];
  const noOwn = mul(parentW, 0, rig.input.r, 4 * j);
  const d = mul(w, 4 * j, conj(noOwn), 0);
  // twist about Y: (0, d.y, 0, d.w) normalized; swing = d * conj(twist)
  const len = Math.hypot(d[1], d[3]);
  const twist = len > 1e-12 ? [0, d[1] / len, 0, d[3] / len] : [0, 0, 0, 1];
  const swing = mul(d, 0, conj(twist), 0);
  let yaw = 2 * Math.atan2(twist[1], twist[3]);
  if (yaw > Math.PI) yaw -= 2 * Math.PI;
  if (yaw < -Math.PI) yaw += 2 * Math.PI;
  const pitch = 2 * Math.atan2(Math.hypot(swing[0], swing[1], swing[2]), Math.abs(swing[3]));
  return { yaw: yaw * RAD, pitch: pitch * RAD };
}

/** The yaw in degrees of joint j's forward (+Z) in model space. */
export function forwardYawDeg(rig: GazeRig, j: number): number {
  const w = rig.world();
  const x = w[4 * j], y = w[4 * j + 1], z = w[4 * j + 2], s = w[4 * j + 3];
  // R * (0, 0, 1): third column of the rotation matrix
  const fx = 2 * (x * z + s * y), fz = 1 - 2 * (x * x + y * y);
  return Math.atan2(fx, fz) * RAD;
}
