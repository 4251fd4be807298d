/**
 * The physical reaction: a transformer that, on an `impulse`, hands its joints to a Rapier
 * ragdoll built from the pose at impact, lets it buckle under the hit, and fades it back
 * into the input pose over `recoverTime` (weight 1 at once, then a smoothstep down to 0).
 * Idle, it passes its input through at no cost beyond remembering the last pose (for the
 * bodies' velocities at the next impact).
 *
 * The ragdoll simulates in the character's model space at impact, from state alone (the
 * pose at impact and the one before it, the ground height, the step and the impulses with
 * the step they came at), so a restored snapshot rebuilds it and re-simulates up to the
 * step it had reached: the same bits as if it had never stopped.
 *
 * Messages: `impulse` { point, impulse, joint? }. Status: "idle", "reacting" (ragdoll weight
 * above one half), "recovering".
 */
import type { BindContext, Choreographer, ChoreographerType, FrameContext, Message } from '../../core/coordinator/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import { qConjugate, qMultiply } from '../../core/math/index.ts';
import type { Pose } from '../../core/pose/index.ts';
import { namedMask, type SkeletonDef } from '../../core/skeleton/index.ts';
import { PhysicalReactionMessages, PhysicalReactionParamsSchema, type PhysicalReactionParams } from './params.ts';
import { createRagdollLayout, type RagdollLayout } from './ragdoll-layout.ts';
import { FeetPin } from './feet-pin.ts';
import { RagdollSim, type RapierModule } from './ragdoll-sim.ts';

/** Most impulses one reaction records (later ones, until it ends, are refused). */
export const MAX_REACTION_IMPULSES = 16;
/** Floats per recorded impulse: sim step, body, point (3, model), impulse (3, model). */
const IMPULSE_STRIDE = 8;

/** The physical reaction's plain-data state (enough to replay a reaction). */
export interface PhysicalReactionState {
  phase: 'idle' | 'reacting' | 'recovering';
  /** Counts reactions, so a restore can tell its ragdoll from the one running. */
  reaction: number;
  /** Steps the ragdoll has taken in this reaction, and since its latest impulse. */
  elapsed: number;
  sinceImpulse: number;
  dt: number;
  /** Ground height under the root at impact, in model space. */
  groundY: number;
  nImpulses: number;
  impulses: Float64Array;
  /** Local poses at impact and one frame before (the bodies' velocities). */
  startT: Float32Array;
  startR: Float32Array;
  startPrevT: Float32Array;
  startPrevR: Float32Array;
  /** The last input pose seen. */
  prevT: Float32Array;
  prevR: Float32Array;
  hasPrev: boolean;
  /** An impulse received, applied at the next update: world point (3) and impulse (3). */
  pending: boolean;
  pendingData: Float64Array;
  /** Joint named by the pending impulse, or -1. */
  pendingJoint: number;
}

class PhysicalReaction implements Choreographer {
  readonly state: PhysicalReactionState;
  private readonly layout: RagdollLayout;
  private ragdoll: RagdollSim | null = null;
  private readonly skeleton: SkeletonDef;
  private readonly mask: Uint8Array;
  /** The reaction and step the live Rapier world is at (-1: none). */
  private simReaction = -1;
  private simElapsed = -1;
  /** Scratch: the ragdoll's model rotations per joint, one local rotation, an impulse in model space. */
  private readonly ragWR: Float64Array;
  private readonly q = new Float64Array(9);
  private readonly io = new Float64Array(8);
  private readonly groundIo = new Float64Array(6);
  private readonly hipsBody: number;
  /** The hips and both legs are this node's joints: a full-body reaction may move them. */
  private readonly pinFeet: boolean;
  /** Full body: the feet pinned to the input's after the blend; the input pose copied for it. */
  private readonly feet: FeetPin;
  private readonly inT: Float32Array;
  private readonly inR: Float32Array;

  /** The ragdoll, made on first use (most characters never react). Bind-time on first call. */
  private get sim(): RagdollSim {
    this.ragdoll ??= new RagdollSim(this.rapier, this.layout, this.skeleton, this.params);
    return this.ragdoll;
  }

  constructor(private readonly rapier: RapierModule, private readonly params: PhysicalReactionParams, private readonly bind: BindContext) {
    const sk = bind.skeleton, n = sk.parents.length;
    this.skeleton = sk;
    this.mask = bind.mask;
    // The layout, the feet pin and the scratch are the same for every character of the world;
    // the ragdoll (a Rapier world and its buffers) is made at a character's first reaction.
    this.layout = bind.shared('layout', () => createRagdollLayout(sk));
    const scratch = bind.shared('scratch', () => ({ ragWR: new Float64Array(4 * n), inT: new Float32Array(3 * n), inR: new Float32Array(4 * n), feet: new FeetPin(sk) }));
    this.ragWR = scratch.ragWR;
    this.feet = scratch.feet;
    this.inT = scratch.inT;
    this.inR = scratch.inR;
    this.hipsBody = sk.humanoid.hips !== undefined ? this.layout.bodyOfJoint[sk.humanoid.hips] : -1;
    const h = sk.humanoid, legs = [h.hips, h.leftUpperLeg, h.leftLowerLeg, h.leftFoot, h.rightUpperLeg, h.rightLowerLeg, h.rightFoot];
    this.pinFeet = this.hipsBody >= 0 && legs.every((j) => j !== undefined && bind.mask[j] === 1);
    if (this.layout.nBodies < 2 || this.layout.chest < 0) {
      bind.report(diagnostic('choreographer/missing-joints', [bind.id], 'physicalReaction needs the canonical hips, spine and limb bones; it passes its input through'));
    }
    this.state = {
      phase: 'idle', reaction: 0, elapsed: 0, sinceImpulse: 0, dt: 1 / 60, groundY: 0,
      nImpulses: 0, impulses: new Float64Array(IMPULSE_STRIDE * MAX_REACTION_IMPULSES),
      startT: new Float32Array(3 * n), startR: new Float32Array(4 * n),
      startPrevT: new Float32Array(3 * n), startPrevR: new Float32Array(4 * n),
      prevT: new Float32Array(3 * n), prevR: new Float32Array(4 * n), hasPrev: false,
      pending: false, pendingData: new Float64Array(6), pendingJoint: -1,
    };
  }

  update(frame: FrameContext, shadow: Pose): void {
    const s = this.state;
    if (s.pending) this.begin(frame, shadow);
    if (s.phase !== 'idle') this.react(shadow);
    s.prevT.set(shadow.t);
    s.prevR.set(shadow.r);
    s.hasPrev = true;
  }

  /** Idle, the update leaves the shadow as its input: blends read the input instead. */
  passive(): boolean {
    return this.state.phase === 'idle';
  }

  /** One reaction frame: bring the world to the state's step, step it, blend it in. */
  private react(shadow: Pose): void {
    const s = this.state;
    if (this.simReaction !== s.reaction || this.simElapsed !== s.elapsed || !this.sim.active) this.replay();
    // 1 at the latest impulse, a smoothstep down to 0 at recoverTime after it.
    const x = (s.sinceImpulse * s.dt) / this.params.recoverTime;
    const weight = x >= 1 ? 0 : 1 - x * x * (3 - 2 * x);
    if (weight <= 0) {
      this.end();
      return;
    }
    this.applyImpulsesAt(s.elapsed);
    this.sim.step();
    s.elapsed++;
    s.sinceImpulse++;
    this.simElapsed = s.elapsed;
    const pin = this.pinFeet && this.sim.dynamic[this.hipsBody] === 1;
    if (pin) {
      this.inT.set(shadow.t);
      this.inR.set(shadow.r);
    }
    this.q[8] = weight; // handed over in an array: a double argument would be boxed
    this.write(shadow);
    if (pin) this.feet.apply(shadow, this.inT, this.inR);
    s.phase = weight > 0.5 ? 'reacting' : 'recovering';
  }

  private end(): void {
    const s = this.state;
    s.phase = 'idle';
    s.nImpulses = 0;
    this.ragdoll?.dispose();
    this.simReaction = -1;
    this.simElapsed = -1;
  }

  /** Rebuilds the world from the state and re-simulates to state.elapsed (after a restore). */
  private replay(): void {
    const s = this.state;
    this.sim.build(this.startView());
    for (let f = 0; f < s.elapsed; f++) {
      this.applyImpulsesAt(f);
      this.sim.step();
    }
    this.simReaction = s.reaction;
    this.simElapsed = s.elapsed;
  }

  private startView(): { t: Float32Array; r: Float32Array; prevT: Float32Array; prevR: Float32Array; groundY: number; dt: number } {
    const s = this.state;
    return { t: s.startT, r: s.startR, prevT: s.startPrevT, prevR: s.startPrevR, groundY: s.groundY, dt: s.dt };
  }

  private applyImpulsesAt(step: number): void {
    const s = this.state, im = s.impulses, io = this.io;
    for (let i = 0; i < s.nImpulses; i++) {
      const o = IMPULSE_STRIDE * i;
      if (im[o] !== step) continue;
      for (let k = 0; k < 6; k++) io[k] = im[o + 2 + k];
      this.sim.applyImpulse(im[o + 1], io);
    }
  }

  /** Starts a reaction (or adds to the running one) with the pending impulse. Allocates (a new world). */
  private begin(frame: FrameContext, shadow: Pose): void {
    const s = this.state;
    s.pending = false;
    if (this.layout.nBodies < 2 || this.layout.chest < 0) return;
    if (s.phase !== 'idle' && s.nImpulses >= MAX_REACTION_IMPULSES) {
      this.bind.report(diagnostic('choreographer/bad-message', [this.bind.id, 'impulse'], `more than ${MAX_REACTION_IMPULSES} impulses in one reaction; ignored`));
      return;
    }
    if (s.phase === 'idle') {
      s.reaction++;
      s.elapsed = 0;
      s.nImpulses = 0;
      s.dt = frame.dt > 0 ? frame.dt : 1 / 60;
      s.startT.set(shadow.t);
      s.startR.set(shadow.r);
      s.startPrevT.set(s.hasPrev ? s.prevT : shadow.t);
      s.startPrevR.set(s.hasPrev ? s.prevR : shadow.r);
      const g = this.groundIo, root = frame.root.position;
      g[0] = root[0]; g[1] = root[1]; g[2] = root[2];
      frame.ground.sample(g, 0);
      s.groundY = g[1] - root[1];
      this.sim.build(this.startView());
      this.simReaction = s.reaction;
      this.simElapsed = 0;
      s.phase = 'reacting';
    } else if (this.simReaction !== s.reaction || this.simElapsed !== s.elapsed || !this.sim.active) {
      this.replay();
    }
    // World to model space (the root at impact): p' = Ry(-heading) (p - root), impulse likewise.
    const d = s.pendingData, root = frame.root.position, io = this.io;
    const c = Math.cos(frame.root.heading), sn = Math.sin(frame.root.heading);
    const px = d[0] - root[0], py = d[1] - root[1], pz = d[2] - root[2];
    io[0] = c * px - sn * pz; io[1] = py; io[2] = sn * px + c * pz;
    io[3] = c * d[3] - sn * d[5]; io[4] = d[4]; io[5] = sn * d[3] + c * d[5];
    let body = -1;
    for (let j = s.pendingJoint; j >= 0 && body < 0; j = this.skeleton.parents[j]) {
      const b = this.layout.bodyOfJoint[j];
      if (b >= 0 && this.sim.dynamic[b] === 1) body = b;
    }
    if (body < 0) body = this.sim.nearestBody(io, 0);
    if (body < 0) return;
    const o = IMPULSE_STRIDE * s.nImpulses;
    s.impulses[o] = s.elapsed;
    s.impulses[o + 1] = body;
    for (let k = 0; k < 6; k++) s.impulses[o + 2 + k] = io[k];
    s.nImpulses++;
    s.sinceImpulse = 0;
    s.phase = 'reacting';
  }

  /** Blends the ragdoll's local rotations (and the hips' position when they are dynamic) into the shadow. */
  private write(shadow: Pose): void {
    const weight = this.q[8];
    const L = this.layout, sim = this.sim, parents = this.skeleton.parents, s = this.state;
    const wr = this.ragWR, q = this.q, r = shadow.r, mask = this.mask;
    for (let j = 0; j < parents.length; j++) {
      const b = L.bodyOfJoint[j], p = parents[j], j4 = 4 * j;
      if (b >= 0) {
        wr[j4] = sim.bodyR[4 * b]; wr[j4 + 1] = sim.bodyR[4 * b + 1]; wr[j4 + 2] = sim.bodyR[4 * b + 2]; wr[j4 + 3] = sim.bodyR[4 * b + 3];
      } else if (p < 0) {
        wr[j4] = sim.startWR[j4]; wr[j4 + 1] = sim.startWR[j4 + 1]; wr[j4 + 2] = sim.startWR[j4 + 2]; wr[j4 + 3] = sim.startWR[j4 + 3];
      } else {
        qMultiply(wr, j4, wr, 4 * p, s.startR, j4);
      }
      if (b < 0 || sim.dynamic[b] !== 1 || mask[j] !== 1) continue;
      if (p < 0) {
        q[0] = wr[j4]; q[1] = wr[j4 + 1]; q[2] = wr[j4 + 2]; q[3] = wr[j4 + 3];
      } else {
        qConjugate(q, 4, wr, 4 * p);
        qMultiply(q, 0, q, 4, wr, j4);
      }
      slerpInto(r, j4, q, weight);
    }
    const hb = this.hipsBody;
    if (this.pinFeet && sim.dynamic[hb] === 1) {
      const j = L.joint[hb], j3 = 3 * j, p = parents[j], t = shadow.t, io = this.io;
      io[0] = sim.bodyT[3 * hb]; io[1] = sim.bodyT[3 * hb + 1]; io[2] = sim.bodyT[3 * hb + 2];
      if (p >= 0) {
        io[0] -= sim.startWT[3 * p]; io[1] -= sim.startWT[3 * p + 1]; io[2] -= sim.startWT[3 * p + 2];
        qConjugate(q, 4, sim.startWR, 4 * p);
        qRotateInto(io, q);
      }
      t[j3] += (io[0] - t[j3]) * weight;
      t[j3 + 1] += (io[1] - t[j3 + 1]) * weight;
      t[j3 + 2] += (io[2] - t[j3 + 2]) * weight;
    }
  }

  receive(message: Message): void {
    if (message.type !== 'impulse') {
      this.bind.report(diagnostic('choreographer/unknown-message', [this.bind.id, message.type], `physicalReaction does not understand "${message.type}"`));
      return;
    }
    const d = (message.data ?? {}) as { point?: unknown; impulse?: unknown; joint?: unknown };
    const out = this.state.pendingData;
    if (!readVec3(d.point, out, 0) || !readVec3(d.impulse, out, 3)) {
      this.bind.report(diagnostic('choreographer/bad-message', [this.bind.id, 'impulse'], 'impulse needs finite point and impulse vectors'));
      return;
    }
    let joint = -1;
    if (typeof d.joint === 'string') {
      joint = this.skeleton.jointNames.indexOf(d.joint);
      if (joint < 0) this.bind.report(diagnostic('choreographer/bad-message', [this.bind.id, 'impulse', 'joint'], `no joint "${d.joint}"; the nearest body takes the impulse`));
    }
    this.state.pendingJoint = joint;
    this.state.pending = true;
  }

  dispose(): void {
    this.ragdoll?.dispose();
  }

  status(): string {
    return this.state.phase;
  }
}

/** r[o..o+3] = slerp(r[o..], b[0..3], t) along the shorter arc, normalized (inlined by hand: no boxing). */
function slerpInto(r: Float32Array, o: number, b: Float64Array, t: number): void {
  const ax = r[o], ay = r[o + 1], az = r[o + 2], aw = r[o + 3];
  let bx = b[0], by = b[1], bz = b[2], bw = b[3];
  let cos = ax * bx + ay * by + az * bz + aw * bw;
  if (cos < 0) { cos = -cos; bx = -bx; by = -by; bz = -bz; bw = -bw; }
  let ka = 1 - t, kb = t;
  if (cos < 0.9995) {
    const theta = Math.acos(cos), inv = 1 / Math.sin(theta);
    ka = Math.sin((1 - t) * theta) * inv;
    kb = Math.sin(t * theta) * inv;
  }
  const x = ax * ka + bx * kb, y = ay * ka + by * kb, z = az * ka + bz * kb, w = aw * ka + bw * kb;
  const n = 1 / Math.sqrt(x * x + y * y + z * z + w * w);
  r[o] = x * n; r[o + 1] = y * n; r[o + 2] = z * n; r[o + 3] = w * n;
}

/** io[0..2] = q(io[4..7] of q) rotating io[0..2]; q holds the rotation at offset 4. */
function qRotateInto(io: Float64Array, q: Float64Array): void {
  const qx = q[4], qy = q[5], qz = q[6], qw = q[7], vx = io[0], vy = io[1], vz = io[2];
  const tx = 2 * (qy * vz - qz * vy), ty = 2 * (qz * vx - qx * vz), tz = 2 * (qx * vy - qy * vx);
  io[0] = vx + qw * tx + qy * tz - qz * ty;
  io[1] = vy + qw * ty + qz * tx - qx * tz;
  io[2] = vz + qw * tz + qx * ty - qy * tx;
}

/** Writes a finite 3-vector from `v` into out[o..o+2]; false when it is not one. */
function readVec3(v: unknown, out: Float64Array, o: number): boolean {
  if (!Array.isArray(v) || v.length !== 3) return false;
  for (let k = 0; k < 3; k++) {
    const x: unknown = v[k];
    if (typeof x !== 'number' || !Number.isFinite(x)) return false;
    out[o + k] = x;
  }
  return true;
}

/**
 * The physical reaction type over an initialized Rapier module (loadRapier), registered as
 * "physicalReaction". Default joints: the full body (in upperBody mode only the spine's
 * subtree reacts; the rest passes through).
 */
export function createPhysicalReactionType(rapier: RapierModule): ChoreographerType<PhysicalReactionParams> {
  return {
    type: 'physicalReaction',
    kind: 'transformer',
    paramsSchema: PhysicalReactionParamsSchema,
    messages: PhysicalReactionMessages,
    description: 'On an impulse, a Rapier ragdoll takes the pose, buckles and fades back into the input.',
    defaultJoints: (skeleton) => namedMask(skeleton, 'fullBody'),
    create: (params, bind) => new PhysicalReaction(rapier, params, bind),
  };
}
