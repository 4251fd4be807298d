/**
 * A small harness for testing one choreographer on its own: a BindContext over the built-in
 * skeleton and clips, a FrameContext stepped at 60 Hz with a root the test applies claims to,
 * a bus that records broadcasts, and helpers for angles, world positions and allocations.
 * Shared by the gesture, sit, jump and face tests.
 */
import { expect } from 'vitest';
import { createBuiltinClips } from '../../../src/assets/clips/index.ts';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { createClipLibrary, JsSampledClip, type ClipLibrary, type SampledClip } from '../../../src/core/clip/index.ts';
import type { BindContext, Choreographer, ChoreographerType, FrameContext, Message, RootClaim, RootState } from '../../../src/core/coordinator/index.ts';
import { copyPlainState, CoordinatorShared, sharedBindServices } from '../../../src/core/coordinator/index.ts';
import type { Diagnostic } from '../../../src/core/diagnostics/index.ts';
import { flatGround } from '../../../src/core/ground/index.ts';
import { createPose, type Pose } from '../../../src/core/pose/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { sampleAllocations } from '../../helpers/allocation.ts';
import { quatAngleDeg } from '../../helpers/quat.ts';

export const DT = 1 / 60;

/** mulberry32 with its state in a field, so a test can snapshot the stream with the choreographer. */
export class SeededRng {
  state: number;
  constructor(seed: number) { this.state = seed >>> 0; }
  next(): number {
    this.state = (this.state + 0x6d2b79f5) >>> 0;
    let t = this.state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  }
}

let cached: { skeleton: SkeletonDef; clips: ClipLibrary } | null = null;
/** The built-in skeleton and its clips (built once per test file). */
export function builtin(): { skeleton: SkeletonDef; clips: ClipLibrary } {
  if (!cached) {
    const skeleton = createBuiltinSkeleton();
    cached = { skeleton, clips: createClipLibrary(createBuiltinClips(skeleton)) };
  }
  return cached;
}

/** A choreographer under test with its bind and frame contexts. */
export interface Rig<C extends Choreographer = Choreographer> {
  readonly chor: C;
  readonly bind: BindContext;
  readonly frame: FrameContext;
  readonly shadow: Pose;
  readonly reports: Diagnostic[];
  readonly messages: Message[];
  readonly root: RootState;
  /** The frame's random stream; its `state` can be saved and set back with a snapshot. */
  readonly rng: SeededRng;
  /** When false, broadcasts are counted but not kept (for allocation checks). */
  record: boolean;
  broadcasts: number;
  /** Steps n frames at 60 Hz; a root claim moves the root (as the world does). */
  step(n?: number): void;
}

export interface RigOptions {
  readonly skeleton?: SkeletonDef;
  readonly clips?: ClipLibrary;
  readonly mask?: Uint8Array;
  readonly morphTargets?: readonly string[];
  readonly seed?: number;
  readonly id?: string;
}

/** Creates the choreographer of `type` with `params` (parsed by its schema) on the built-in skeleton. */
export function makeRig<P>(type: ChoreographerType<P>, params: unknown = {}, options: RigOptions = {}): Rig {
  const skeleton = options.skeleton ?? builtin().skeleton;
  const clips = options.clips ?? builtin().clips;
  const reports: Diagnostic[] = [];
  const sampled = new Map<string, SampledClip>();
  const morphTargets = [...(options.morphTargets ?? [])];
  const bind: BindContext = {
    skeleton, clips, id: options.id ?? type.type,
    mask: options.mask ?? type.defaultJoints(skeleton),
    paramIndex: () => -1,
    clip(name) {
      let c = sampled.get(name);
      if (!c) {
        const b = clips.bound(name, skeleton);
        if (!b) return undefined;
        c = new JsSampledClip(b);
        sampled.set(name, c);
      }
      return c;
    },
    report: (d) => { reports.push(d); },
    morphTargets,
    morphWeights: new Float32Array(morphTargets.length), ...sharedBindServices(new CoordinatorShared(), skeleton, 'test'),
  };
  const chor = type.create(type.paramsSchema.parse(params), bind);
  const root: RootState = { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
  const rootClaim: RootClaim = { active: false, owner: '', position: new Float64Array(3), heading: 0 };
  const rng = new SeededRng(options.seed ?? 11);
  const messages: Message[] = [];
  const rig: Rig = {
    chor, bind, shadow: createPose(skeleton), reports, messages, root, rng, record: true, broadcasts: 0,
    frame: {
      dt: DT, time: 0, frame: 0, root, rng, ground: flatGround,
      bus: { broadcast: (m) => { rig.broadcasts++; if (rig.record) messages.push(m); } },
      rootClaim, params: new Float64Array(0),
    },
    step(n = 1) {
      const f = rig.frame;
      for (let i = 0; i < n; i++) {
        rootClaim.active = false;
        chor.update(f, rig.shadow);
        if (rootClaim.active) {
          for (let a = 0; a < 3; a++) {
            root.velocity[a] = (rootClaim.position[a] - root.position[a]) / f.dt;
            root.position[a] = rootClaim.position[a];
          }
          root.heading = rootClaim.heading;
        }
        f.frame++;
        f.time = f.frame * DT;
      }
    },
  };
  return rig;
}

/** Sends a message to the choreographer after checking it against the type's schema, as the coordinator does. */
export function send<P>(type: ChoreographerType<P>, rig: Rig, type_: string, data: unknown = {}): void {
  const schema = type.messages?.[type_];
  expect(schema, `message ${type_}`).toBeDefined();
  rig.chor.receive({ type: type_, data: schema!.parse(data) });
}

/** The largest rotation change in degrees between two poses over a joint list. */
export function maxJointAngle(a: Pose, b: Pose, joints: Int16Array | readonly number[]): number {
  let best = 0;
  for (let k = 0; k < joints.length; k++) best = Math.max(best, quatAngleDeg(a.r, 4 * joints[k], b.r, 4 * joints[k]));
  return best;
}

/** Per joint rotation angles in degrees between two poses. */
export function jointAngles(a: Pose, b: Pose, joints: Int16Array | readonly number[], out: Float64Array): Float64Array {
  for (let k = 0; k < joints.length; k++) out[k] = quatAngleDeg(a.r, 4 * joints[k], b.r, 4 * joints[k]);
  return out;
}

/** Copies a pose (rotations and translations). */
export function clonePose(p: Pose): Pose {
  return { ...p, t: p.t.slice(), r: p.r.slice(), has: p.has.slice(), channels: p.channels.slice(), hasChannel: p.hasChannel.slice() };
}

/** A clip sampled at a time into a fresh pose over the skeleton's rest. */
export function sampleAt(skeleton: SkeletonDef, clip: SampledClip, time: number): Pose {
  const p = createPose(skeleton);
  clip.sample({ time }, p);
  return p;
}

/** World position of joint j of `pose` for a root at `root` (position, heading). */
export function worldJoint(skeleton: SkeletonDef, pose: Pose, j: number, root: { position: ArrayLike<number>; heading: number }): [number, number, number] {
  const n = skeleton.parents.length;
  const wt = new Float64Array(3 * n), wr = new Float64Array(4 * n);
  computeWorldTransforms(skeleton, pose.t, pose.r, wt, wr);
  const x = wt[3 * j], y = wt[3 * j + 1], z = wt[3 * j + 2];
  const c = Math.cos(root.heading), s = Math.sin(root.heading);
  return [root.position[0] + c * x + s * z, root.position[1] + y, root.position[2] - s * x + c * z];
}

export function dist3(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** Restores a snapshot of plain state taken with structuredClone. */
export function snapshotOf(chor: Choreographer): unknown {
  return structuredClone(chor.state);
}
export function restoreInto(chor: Choreographer, snap: unknown): void {
  copyPlainState(chor.state, structuredClone(snap));
}

/**
 * Runs `work` (which steps the rig) under the sampling heap profiler, up to five windows,
 * and expects the project's code (src/) to allocate less than one byte per frame in the
 * cleanest one; `prepare` runs before each window, outside it (commands to send). The caller
 * warms up first.
 */
export async function expectNoAllocation(work: () => void, frames: number, prepare?: () => void): Promise<void> {
  let bytes = Infinity;
  let found: unknown = null;
  for (let w = 0; w < 5 && bytes >= frames; w++) {
    prepare?.();
    const sites = (await sampleAllocations(work, 128)).filter((s) => s.url.includes('/src/'));
    const total = sites.reduce((sum, s) => sum + s.bytes, 0);
    if (total < bytes) { bytes = total; found = sites; }
  }
  expect(bytes, JSON.stringify(found, null, 1)).toBeLessThan(frames);
}
