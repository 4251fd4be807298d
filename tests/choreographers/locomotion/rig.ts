/**
 * A test rig for the locomotion choreographer: the built-in skeleton and clips, a bind
 * context and a frame context written by hand, and a root the test drives at 60 Hz (like
 * navigation does). Measures the toes joints in the world and the planted feet's slide.
 */
import { CoordinatorShared, sharedBindServices } from '../../../src/core/coordinator/index.ts';
import { createBuiltinClips } from '../../../src/assets/clips/index.ts';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import { createClipLibrary, JsSampledClip, type ClipLibrary, type SampledClip } from '../../../src/core/clip/index.ts';
import type { BindContext, Choreographer, FrameContext, GroundQuery, Message, RootState } from '../../../src/core/coordinator/index.ts';
import type { Diagnostic } from '../../../src/core/diagnostics/index.ts';
import { flatGround } from '../../../src/core/ground/index.ts';
import { createPose, type Pose } from '../../../src/core/pose/index.ts';
import { computeWorldTransforms, namedMask, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { locomotionType, type LocomotionParams, type LocomotionState } from '../../../src/choreographers/locomotion/index.ts';

export const DT = 1 / 60;

let shared: { skeleton: SkeletonDef; library: ClipLibrary } | null = null;

/** The built-in skeleton and its clip library (built once per test file). */
export function builtin(): { skeleton: SkeletonDef; library: ClipLibrary } {
  shared ??= (() => {
    const skeleton = createBuiltinSkeleton();
    return { skeleton, library: createClipLibrary(createBuiltinClips(skeleton)) };
  })();
  return shared;
}

/** One locomotion instance with its root, ground, bus log and output pose. */
export interface LocoRig {
  readonly skeleton: SkeletonDef;
  readonly library: ClipLibrary;
  readonly chor: Choreographer;
  readonly state: LocomotionState;
  readonly root: RootState;
  readonly shadow: Pose;
  readonly broadcasts: Message[];
  readonly diagnostics: Diagnostic[];
  readonly frame: FrameContext;
  /** Model-space transforms of the last output (float64). */
  readonly wt: Float64Array;
  readonly wr: Float64Array;
  /** Runs one 60 Hz frame with the root as the test left it, then advances frame time. */
  step(): void;
  /** World position of joint j in the last output (writes out[o..o+2]). */
  world(j: number, out: Float64Array, o: number): void;
}

/** Makes a rig with `params`, on `ground`, over `library` (default: the built-in clips). */
export function makeRig(params: Partial<LocomotionParams> = {}, ground: GroundQuery = flatGround, library?: ClipLibrary): LocoRig {
  const b = builtin();
  const skeleton = b.skeleton, lib = library ?? b.library;
  const diagnostics: Diagnostic[] = [];
  const cache = new Map<string, SampledClip>();
  const bind: BindContext = {
    skeleton, clips: lib, mask: namedMask(skeleton, 'fullBody'), id: 'loco',
    paramIndex: () => -1,
    clip(name) {
      let s = cache.get(name);
      if (!s) {
        const bound = lib.bound(name, skeleton);
        if (!bound) return undefined;
        s = new JsSampledClip(bound);
        cache.set(name, s);
      }
      return s;
    },
    report: (d) => { diagnostics.push(d); },
    morphTargets: [], morphWeights: new Float32Array(0), ...sharedBindServices(new CoordinatorShared(), skeleton, 'test'),
  };
  const chor = locomotionType.create(locomotionType.paramsSchema.parse(params), bind);
  const root: RootState = { position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 };
  const broadcasts: Message[] = [];
  const frame: FrameContext = {
    dt: DT, time: 0, frame: 0, root, rng: { next: () => 0.5 },
    bus: { broadcast: (m) => { broadcasts.push(m); } },
    ground, rootClaim: { active: false, owner: '', position: new Float64Array(3), heading: 0 },
    params: new Float64Array(0),
  };
  const shadow = createPose(skeleton);
  const n = skeleton.parents.length;
  const wt = new Float64Array(3 * n), wr = new Float64Array(4 * n);
  const rig: LocoRig = {
    skeleton, library: lib, chor, state: chor.state as LocomotionState, root, shadow, broadcasts, diagnostics, frame, wt, wr,
    step() {
      chor.update(frame, shadow);
      computeWorldTransforms(skeleton, shadow.t, shadow.r, wt, wr);
      frame.frame++;
      frame.time += DT;
    },
    world(j, out, o) {
      const h = root.heading, c = Math.cos(h), s = Math.sin(h);
      const x = wt[3 * j], y = wt[3 * j + 1], z = wt[3 * j + 2];
      out[o] = root.position[0] + c * x + s * z;
      out[o + 1] = root.position[1] + y;
      out[o + 2] = root.position[2] - s * x + c * z;
    },
  };
  return rig;
}

/** Sets the root's velocity from a speed, the direction of travel and the heading, and its turn rate. */
export function setRoot(root: RootState, speed: number, travelHeading: number, heading: number, angularVelocity: number): void {
  root.velocity[0] = speed * Math.sin(travelHeading);
  root.velocity[1] = 0;
  root.velocity[2] = speed * Math.cos(travelHeading);
  root.heading = heading;
  root.angularVelocity = angularVelocity;
}

/** Moves the root by its velocity over one frame (after the frame is drawn). */
export function integrateRoot(root: RootState, ground: GroundQuery = flatGround, io = new Float64Array(6)): void {
  root.position[0] += root.velocity[0] * DT;
  root.position[2] += root.velocity[2] * DT;
  root.heading += root.angularVelocity * DT;
  io[0] = root.position[0]; io[2] = root.position[2];
  ground.sample(io, 0);
  root.position[1] = io[1];
}

/** Per foot contact tracking: the worst horizontal slide of the toes from the contact's start. */
export class SlideMeter {
  worst = 0;
  contacts = 0;
  /** Frames the worst contact lasted, and when (seconds) it started. */
  worstAt = 0;
  private readonly start = new Float64Array(6);
  private readonly inContact = [false, false];
  private readonly p = new Float64Array(3);
  private startTime = [0, 0];

  /** Reads the rig after a step. */
  measure(rig: LocoRig): void {
    const h = rig.skeleton.humanoid;
    const toes = [h.leftToes ?? h.leftFoot ?? -1, h.rightToes ?? h.rightFoot ?? -1];
    for (let f = 0; f < 2; f++) {
      rig.world(toes[f], this.p, 0);
      const planted = rig.state.contact[f] === 1;
      if (planted && !this.inContact[f]) {
        this.start.set(this.p, 3 * f);
        this.contacts++;
        this.startTime[f] = rig.frame.time;
      }
      if (planted) {
        const d = Math.hypot(this.p[0] - this.start[3 * f], this.p[2] - this.start[3 * f + 2]);
        if (d > this.worst) { this.worst = d; this.worstAt = this.startTime[f]; }
      }
      this.inContact[f] = planted;
    }
  }
}
