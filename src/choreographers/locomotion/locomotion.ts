/**
 * The locomotion choreographer: a generator over the full body that blends the walk, run,
 * strafe, walk-backward, turn and idle clips by the root's velocity in the character's
 * frame and its angular velocity (see blend-space.ts), plays the blended cycles on one
 * shared phase at a rate that matches the feet to the root's speed, locks planted feet and
 * puts them on the ground with leg IK (see legs.ts), broadcasts the dominant cycle's
 * footstep events and `IsRunning` { value } when the speed crosses a threshold.
 *
 * Messages: none. Status: 'idle' | 'walking' | 'running' | 'turning'.
 */
import type { ClipDef, SampledClip } from '../../core/clip/index.ts';
import { clipEventMessages, type BindContext, type ClipEventMessage, type Choreographer, type FrameContext, type Message, type PoseBlender } from '../../core/coordinator/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import { createBlendLayout, type Pose } from '../../core/pose/index.ts';
import { namedMask } from '../../core/skeleton/index.ts';
import { createBlendSpace, targetWeights, type BlendSpace } from './blend-space.ts';
import { findLegJoints, Legs, LEGS_IN } from './legs.ts';
import { IDLE_SLOT, LOCOMOTION_SLOTS, SLOT_COUNT, slotClipNames, type LocomotionParams, type LocomotionState } from './params.ts';

/** Weights below this are dropped (the slot is no longer sampled). */
const MIN_WEIGHT = 1e-5;
/** Below this share of cycle weight both feet count as planted (standing). */
const STANDING = 0.05;
/** A cycle with more than this share of the cycle weight has a say in which feet are planted. */
const SIGNIFICANT = 0.1;
/** Speeds (m/s) above this are clamped: the root gives them, the clips cannot follow. */
const MAX_SPEED = 12;
/** Offsets of the numeric params in `Locomotion.num`, and of this frame's values in `Locomotion.f`. */
const N_MIN_RATE = 0, N_MAX_RATE = 1, N_WEIGHT_T = 2, N_WEIGHT_RATE = 3, N_RUN = 4, N_HYST = 5, N_TURN_MAX = 6;
const F_SIN = 0, F_COS = 1, F_DT = 2, F_SPEED = 3, F_W = 4, F_CYCLE = 5, F_FROM = 6, F_TO = 7;

const IS_RUNNING_TRUE: Message = { type: 'IsRunning', data: { value: true } };
const IS_RUNNING_FALSE: Message = { type: 'IsRunning', data: { value: false } };

/** The locomotion choreographer (see the file header). */
export class Locomotion implements Choreographer {
  readonly state: LocomotionState;
  private readonly space: BlendSpace;
  private readonly sampled: readonly (SampledClip | null)[];
  /** Scratch (shared by the world's characters): one pose per slot, and the blend. */
  private readonly poses: readonly Pose[];
  private readonly out: Pose;
  private readonly blender: PoseBlender;
  private readonly legs: Legs | null;
  private readonly mask: Uint8Array;
  /** Per slot: contacts in phase units (foot 0 left / 1 right, start, end), 4 at most. */
  private readonly contacts: Float64Array;
  private readonly nContacts: Int8Array;
  /** Per slot: event phases and their messages. */
  private readonly eventPhase: readonly Float64Array[];
  private readonly eventMsg: readonly (readonly ClipEventMessage[])[];
  /** Scratch: target weights, blend-space input, the time a clip is sampled at. */
  private readonly target = new Float64Array(SLOT_COUNT);
  private readonly bsIn = new Float64Array(4);
  private readonly at = { time: 0 };
  /** This frame's values, so that no double crosses a call: see the F_ offsets. */
  private readonly f = new Float64Array(8);
  /**
   * The numeric params as float64 (see the N_ offsets): read from a plain object, a double
   * is a tagged heap number, and mixing it with computed doubles makes the JIT box them.
   */
  private readonly num: Float64Array;

  constructor(private readonly params: LocomotionParams, private readonly bind: BindContext) {
    const skeleton = bind.skeleton;
    this.mask = bind.mask;
    this.num = Float64Array.from([params.minRate, params.maxRate, params.weightTimeS, params.maxWeightRate, params.runThreshold, params.runHysteresis, params.turnMaxSpeed]);
    const names = slotClipNames(params);
    for (let i = 0; i < SLOT_COUNT; i++) {
      if (bind.clip(names[i]) !== undefined) continue;
      bind.report(diagnostic('choreographer/unknown-clip', ['params', `${LOCOMOTION_SLOTS[i]}Clip`],
        `locomotion "${bind.id}": no clip "${names[i]}" for ${LOCOMOTION_SLOTS[i]}; the blend space goes on without it.`));
    }
    // Everything below but the state is the same for every character with these clips: made
    // once per world. The poses are scratch: written and read within one update.
    const tables = bind.shared(`tables:${bind.id}:${names.join('|')}`, () => bindTables(bind, names));
    this.sampled = tables.sampled;
    this.space = tables.space;
    this.contacts = tables.contacts;
    this.nContacts = tables.nContacts;
    this.eventPhase = tables.eventPhase;
    this.eventMsg = tables.eventMsg;
    this.poses = bind.scratchPoses('slots', SLOT_COUNT);
    this.out = bind.scratchPoses('out', 1)[0];
    const full = namedMask(skeleton, 'fullBody');
    this.blender = bind.shared('blender', () => bind.blender(createBlendLayout(this.poses.map(() => full), this.poses.map(() => false))));
    const legJoints = findLegJoints(skeleton);
    if (legJoints === null && (params.footLock || params.groundIk)) {
      bind.report(diagnostic('choreographer/missing-joints', ['params'], `locomotion "${bind.id}": the skeleton lacks hips or a leg chain; no foot locking or ground IK.`));
    }
    this.legs = legJoints ? bind.shared('legs', () => new Legs(skeleton, legJoints)) : null;
    this.state = {
      started: false, phase: 0, idleTime: 0, weights: new Float64Array(SLOT_COUNT), speed: 0, running: false,
      heading: 0, rootPosition: new Float64Array(3), contact: new Uint8Array(2), lock: new Float64Array(6),
      offset: new Float64Array(6), offsetVelocity: new Float64Array(6), hipsDrop: 0, mode: 'idle',
    };
  }

  update(frame: FrameContext, shadow: Pose): void {
    const s = this.state, dt = frame.dt > 0 && frame.dt < 1 ? frame.dt : 0;
    const root = frame.root;
    // sanitized root: a non-finite value stands still / keeps the last finite one
    let h = root.heading;
    if (!(Math.abs(h) < 1e9)) h = s.heading;
    s.heading = h;
    for (let k = 0; k < 3; k++) {
      const v = root.position[k];
      if (Math.abs(v) < 1e12) s.rootPosition[k] = v;
    }
    let vx = root.velocity[0], vz = root.velocity[2], w = root.angularVelocity;
    if (!(Math.abs(vx) < 1e6)) vx = 0;
    if (!(Math.abs(vz) < 1e6)) vz = 0;
    if (!(Math.abs(w) < 1e6)) w = 0;
    const sin = Math.sin(h), cos = Math.cos(h);
    let left = vx * cos - vz * sin, fwd = vx * sin + vz * cos;
    let speed = Math.sqrt(left * left + fwd * fwd);
    if (speed > MAX_SPEED) {
      left *= MAX_SPEED / speed; fwd *= MAX_SPEED / speed; speed = MAX_SPEED;
    }
    s.speed = speed;
    const bsIn = this.bsIn;
    bsIn[0] = left; bsIn[1] = fwd; bsIn[2] = w; bsIn[3] = this.num[N_TURN_MAX];
    targetWeights(this.space, bsIn, this.target);
    const f = this.f;
    f[F_SIN] = sin; f[F_COS] = cos; f[F_DT] = dt; f[F_SPEED] = speed; f[F_W] = w;
    this.smoothWeights();
    this.sampleAndBlend();
    this.placeFeet(frame);
    this.write(shadow);
    this.advance(frame);
    this.broadcastRunning(frame);
  }

  /** Moves the weights toward their targets: exponentially, at most maxWeightRate a second. */
  private smoothWeights(): void {
    const dt = this.f[F_DT];
    const s = this.state, wts = s.weights, tg = this.target;
    if (!s.started) {
      s.started = true;
      wts.set(tg);
      return;
    }
    const a = 1 - Math.exp(-dt / this.num[N_WEIGHT_T]);
    let l1 = 0;
    for (let i = 0; i < SLOT_COUNT; i++) l1 += Math.abs(tg[i] - wts[i]) * a;
    const cap = this.num[N_WEIGHT_RATE] * dt;
    const k = l1 > cap ? (a * cap) / l1 : a;
    let sum = 0;
    for (let i = 0; i < SLOT_COUNT; i++) {
      let v = wts[i] + (tg[i] - wts[i]) * k;
      if (v < MIN_WEIGHT && tg[i] === 0) v = 0;
      wts[i] = v;
      sum += v;
    }
    if (sum > 0) for (let i = 0; i < SLOT_COUNT; i++) wts[i] /= sum;
    else wts.set(tg);
  }

  /** Samples the weighted slots at the shared phase and blends them into `out`; notes the cycle weight. */
  private sampleAndBlend(): void {
    const s = this.state, wts = s.weights, bs = this.space;
    let cycleMass = 0;
    for (let i = 0; i < SLOT_COUNT; i++) {
      const clip = this.sampled[i];
      if (clip === null || !(wts[i] > 0)) continue;
      this.at.time = i === IDLE_SLOT ? s.idleTime : s.phase * bs.duration[i];
      clip.sample(this.at, this.poses[i]);
      if (bs.cycle[i] === 1) cycleMass += wts[i];
    }
    // The hemisphere reference: the first slot sampled this frame (a scratch pose that was not
    // sampled holds another character's values).
    const first = this.firstWeighted();
    if (first >= 0) this.out.r.set(this.poses[first].r);
    this.blender.blend(this.out, this.poses, wts, first >= 0);
    this.f[F_CYCLE] = cycleMass;
  }

  /**
   * Which feet are planted: while standing both; else a foot is planted when every cycle
   * with a real share of the weight plants it (so a blend never holds a foot that one of
   * its clips swings). Then the locks and ground IK.
   */
  private placeFeet(frame: FrameContext): void {
    const legs = this.legs, s = this.state, p = this.params, f = this.f;
    if (legs === null) return;
    const mass = f[F_CYCLE];
    if (mass < STANDING) {
      legs.planted[0] = 1; legs.planted[1] = 1;
    } else {
      legs.planted[0] = 1; legs.planted[1] = 1;
      const wts = s.weights, cyc = this.space.cycle;
      for (let i = 0; i < SLOT_COUNT; i++) {
        if (cyc[i] !== 1 || !(wts[i] > SIGNIFICANT * mass)) continue;
        if (!this.inContact(i, 0)) legs.planted[0] = 0;
        if (!this.inContact(i, 1)) legs.planted[1] = 0;
      }
    }
    const inp = legs.input;
    inp[LEGS_IN.ROOT] = s.rootPosition[0]; inp[LEGS_IN.ROOT + 1] = s.rootPosition[1]; inp[LEGS_IN.ROOT + 2] = s.rootPosition[2];
    inp[LEGS_IN.SIN] = f[F_SIN]; inp[LEGS_IN.COS] = f[F_COS]; inp[LEGS_IN.DT] = f[F_DT];
    inp[LEGS_IN.RELEASE] = p.lockReleaseS; inp[LEGS_IN.MAX_LOCK] = p.maxLockDistance; inp[LEGS_IN.GROUND_T] = p.groundTimeS;
    inp[LEGS_IN.LOCK] = p.footLock ? 1 : 0; inp[LEGS_IN.GROUND] = p.groundIk ? 1 : 0; inp[LEGS_IN.SOFT] = p.softReach;
    inp[LEGS_IN.MAX_GROUND] = p.maxGroundOffset;
    legs.apply(this.out, s, frame.ground);
  }

  /** The first slot with a weight and a clip, or -1. */
  private firstWeighted(): number {
    const wts = this.state.weights;
    for (let i = 0; i < SLOT_COUNT; i++) if (this.sampled[i] !== null && wts[i] > 0) return i;
    return -1;
  }

  /** The cycle slot with the largest weight, or -1. */
  private dominantCycle(): number {
    const wts = this.state.weights, cyc = this.space.cycle;
    let best = -1;
    for (let i = 0; i < SLOT_COUNT; i++) if (cyc[i] === 1 && (best < 0 || wts[i] > wts[best])) best = i;
    return best;
  }

  /** True when slot i's clip plants foot f at the current phase. */
  private inContact(i: number, f: number): boolean {
    const c = this.contacts, ph = this.state.phase;
    for (let k = 0; k < this.nContacts[i]; k++) {
      const o = 12 * i + 3 * k;
      if (c[o] !== f) continue;
      const a = c[o + 1], b = c[o + 2];
      if (a <= b ? ph >= a && ph < b : ph >= a || ph < b) return true;
    }
    return false;
  }

  /** Copies the result into the shadow's joints; a non-finite joint keeps the shadow's value. */
  private write(shadow: Pose): void {
    const m = this.mask, ot = this.out.t, or = this.out.r, st = shadow.t, sr = shadow.r;
    for (let j = 0; j < m.length; j++) {
      if (m[j] !== 1) continue;
      const j3 = 3 * j, j4 = 4 * j;
      const x = ot[j3], y = ot[j3 + 1], z = ot[j3 + 2];
      if (Math.abs(x) < 1e6 && Math.abs(y) < 1e6 && Math.abs(z) < 1e6) { st[j3] = x; st[j3 + 1] = y; st[j3 + 2] = z; }
      const qx = or[j4], qy = or[j4 + 1], qz = or[j4 + 2], qw = or[j4 + 3];
      if (Math.abs(qx) <= 1.001 && Math.abs(qy) <= 1.001 && Math.abs(qz) <= 1.001 && Math.abs(qw) <= 1.001) {
        sr[j4] = qx; sr[j4 + 1] = qy; sr[j4 + 2] = qz; sr[j4 + 3] = qw;
      }
    }
  }

  /** Advances the shared phase (broadcasting the dominant cycle's events passed) and the idle clock. */
  private advance(frame: FrameContext): void {
    const dt = this.f[F_DT], speed = this.f[F_SPEED], w = this.f[F_W];
    const s = this.state, bs = this.space, wts = s.weights, vel = bs.velocity;
    let moveMass = 0, turnMass = 0, bx = 0, bz = 0, cyc = 0, dur = 0;
    for (let i = 0; i < SLOT_COUNT; i++) {
      const wi = wts[i];
      if (bs.cycle[i] !== 1 || !(wi > 0)) continue;
      cyc += wi;
      dur += wi * bs.duration[i];
      if (bs.turnRate[i] !== 0 && vel[2 * i] === 0 && vel[2 * i + 1] === 0) {
        turnMass += wi;
      } else {
        moveMass += wi;
        bx += wi * vel[2 * i]; bz += wi * vel[2 * i + 1];
      }
    }
    s.idleTime += dt;
    const idleD = this.space.duration[IDLE_SLOT];
    if (idleD > 0 && s.idleTime >= idleD) s.idleTime -= idleD * Math.floor(s.idleTime / idleD);
    // status: 'running' is settled by broadcastRunning
    s.mode = turnMass > 0.5 ? 'turning' : speed > 0.1 ? 'walking' : 'idle';
    if (!(cyc > 0) || !(dur > 0)) return;
    const blended = Math.sqrt(bx * bx + bz * bz);
    let rateMove = blended > 0.05 ? speed / blended : 1;
    const lo = this.num[N_MIN_RATE], hi = this.num[N_MAX_RATE];
    rateMove = rateMove < lo ? lo : rateMove > hi ? hi : rateMove;
    const turnSlot = w > 0 ? bs.turnLeft : bs.turnRight;
    const tr = turnSlot >= 0 ? Math.abs(bs.turnRate[turnSlot]) : 0;
    let rateTurn = tr > 0 ? Math.abs(w) / tr : 1;
    rateTurn = rateTurn < lo ? lo : rateTurn > hi ? hi : rateTurn;
    const rate = (moveMass * rateMove + turnMass * rateTurn) / (moveMass + turnMass);
    const from = s.phase;
    const to = from + (dt * rate * cyc) / dur;
    this.f[F_FROM] = from; this.f[F_TO] = to;
    this.broadcastEvents(frame);
    s.phase = to >= 1 ? to - Math.floor(to) : to;
  }

  /** Broadcasts the dominant cycle's events with phases in [f[F_FROM], f[F_TO]), across the wrap. */
  private broadcastEvents(frame: FrameContext): void {
    const from = this.f[F_FROM], to = this.f[F_TO];
    const dom = this.dominantCycle();
    if (dom < 0) return;
    const ph = this.eventPhase[dom], msgs = this.eventMsg[dom];
    for (let k = 0; k < ph.length; k++) {
      const e = ph[k];
      if ((e >= from && e < to) || (e + 1 >= from && e + 1 < to)) frame.bus.broadcast(msgs[k]);
    }
  }

  /** `IsRunning` on crossing the threshold up, and below it minus the hysteresis down. */
  private broadcastRunning(frame: FrameContext): void {
    const s = this.state, speed = this.f[F_SPEED];
    const thr = this.num[N_RUN];
    if (!s.running && speed > thr) {
      s.running = true;
      frame.bus.broadcast(IS_RUNNING_TRUE);
    } else if (s.running && speed < thr - this.num[N_HYST]) {
      s.running = false;
      frame.bus.broadcast(IS_RUNNING_FALSE);
    }
    if (s.running) s.mode = 'running';
    else if (s.mode === 'running') s.mode = 'walking';
  }

  receive(_message: Message): void {
    // accepts no messages (the type's `messages` is empty, so the coordinator refuses them)
  }

  status(): string {
    return this.state.mode;
  }
}

/** What every character's locomotion over the same clips shares (see the constructor). */
interface LocomotionTables {
  readonly sampled: readonly (SampledClip | null)[];
  readonly space: BlendSpace;
  readonly contacts: Float64Array;
  readonly nContacts: Int8Array;
  readonly eventPhase: readonly Float64Array[];
  readonly eventMsg: readonly (readonly ClipEventMessage[])[];
}

/** The clips of the slots, the blend space, and the contacts and event messages per slot. Bind-time. */
function bindTables(bind: BindContext, names: readonly string[]): LocomotionTables {
  const sampled: (SampledClip | null)[] = [];
  const defs: (ClipDef | null)[] = [];
  const durations: number[] = [];
  const contacts = new Float64Array(SLOT_COUNT * 12);
  const nContacts = new Int8Array(SLOT_COUNT);
  const eventPhase: Float64Array[] = [];
  const eventMsg: ClipEventMessage[][] = [];
  for (let i = 0; i < SLOT_COUNT; i++) {
    const s = bind.clip(names[i]) ?? null;
    sampled.push(s);
    defs.push(s ? s.bound.clip : null);
    const d = s ? s.bound.duration : 0;
    durations.push(d);
    const clip = s?.bound.clip;
    const list = d > 0 ? (clip?.footContacts ?? []).slice(0, 4) : [];
    nContacts[i] = list.length;
    list.forEach((c, k) => {
      contacts.set([c.foot === 'left' ? 0 : 1, c.start / d, c.end / d], 12 * i + 3 * k);
    });
    const events = d > 0 ? (clip?.events ?? []) : [];
    eventPhase.push(Float64Array.from(events, (e) => e.time / d));
    eventMsg.push(clipEventMessages(clip?.name ?? '', events, bind.id));
  }
  return { sampled, space: createBlendSpace(defs, durations), contacts, nContacts, eventPhase, eventMsg };
}
