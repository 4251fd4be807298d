/**
 * The sit choreographer (paper 4.4): a full-body generator that sits a character down on a
 * seat point and stands it up again with the sit-down / sit-idle / stand-up clips.
 *
 * Phases: standing -> stepping (the root steps onto the aligned spot, at most `maxStep`
 * metres over `stepTime` seconds) -> sittingDown -> sitting (sit-idle loops) -> standingUp ->
 * standing. The seat geometry is measured from the sit-down clip's last frame at bind time
 * (the seated hips' position relative to the root: `seatBack` behind it and `seatHeight +
 * hipsAboveSeat` above the floor); the params give defaults the measurement overrides. From
 * stepping to the end of standing up it claims the root (frame.rootClaim) at the aligned
 * spot: the seated hips joint then lies `hipsAboveSeat` above the seat point, the root
 * `seatBack` in front of it along the facing, at the seat's floor (seat y - seatHeight).
 * Clip changes crossfade from a frozen copy of the last output; the weight alone never turns
 * a joint faster than `maxBlendRateDegS`.
 *
 * Messages: `sitDown` { seat: [x, y, z] (world), facing?: radians (default: the heading the
 * root has) }, `standUp` {} (while sitting down: stands up once seated). Status: 'standing',
 * 'sittingDown', 'sitting', 'standingUp', 'done' (a request finished: seated or standing
 * again, until the next request) or 'failed' (the seat was too far: reason 'tooFar').
 */
import type { SampledClip } from '../../core/clip/index.ts';
import { clipEventMessages, type BindContext, type ClipEventMessage, type Choreographer, type ChoreographerType, type FrameContext, type Message } from '../../core/coordinator/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import { createPose, setRestPose, type Pose } from '../../core/pose/index.ts';
import { computeWorldTransforms, maskJointList, namedMask } from '../../core/skeleton/index.ts';
import { z } from '../../core/zod.ts';
import { copyJointsOut, crossfadeStep, XF_DT, XF_FADE_TIME, XF_MAX_RATE_DEG_S, XF_SIZE } from '../../core/pose/index.ts';

/** Parameters of a sit node. */
export const SitParamsSchema = z.strictObject({
  sitDownClip: z.string().max(256).default('sit-down'),
  sitIdleClip: z.string().max(256).default('sit-idle'),
  standUpClip: z.string().max(256).default('stand-up'),
  /** The seat height the clips are made for (metres above the floor the feet stand on). */
  seatHeight: z.number().finite().min(0.1).max(2).default(0.45),
  /** Defaults for what the sit-down clip's last frame gives (metres). */
  seatBack: z.number().finite().min(0).max(2).default(0.45),
  hipsAboveSeat: z.number().finite().min(0).max(1).default(0.13),
  /** Stepping onto the aligned spot: its duration and the farthest step taken. */
  stepTime: z.number().finite().min(0.05).max(3).default(0.4),
  maxStep: z.number().finite().min(0).max(5).default(0.6),
  /** Crossfade between the clips, seconds, and the most its weight may turn a joint, deg/s. */
  blendTime: z.number().finite().min(0).max(2).default(0.25),
  maxBlendRateDegS: z.number().finite().min(1).max(10_000).default(150),
});
/** Parsed sit parameters. */
export type SitParams = z.infer<typeof SitParamsSchema>;

const Point = z.tuple([z.number(), z.number(), z.number()]);
/** Data of the `sitDown` message. */
export const SitDownSchema = z.strictObject({ seat: Point, facing: z.number().finite().optional() });

/** The sit's phases. */
export type SitPhase = 'standing' | 'stepping' | 'sittingDown' | 'sitting' | 'standingUp';

/** Indices into SitState.num. */
export const S_SEAT = 0; // 3: the seat point, world
export const S_FACING = 3; // the heading seated
export const S_START = 4; // 3: the root when the request began
export const S_START_HEADING = 7;
export const S_ALIGNED = 8; // 3: the aligned root spot
export const S_TIME = 11; // clip time of the current clip
export const S_STEP = 12; // seconds into the step
export const S_PROGRESS = 13; // crossfade progress from the hold pose, 1 = done
export const S_WEIGHT = 14;
const S_COUNT = 15;

/** The sit's plain-data state. */
export interface SitState {
  phase: SitPhase;
  /** A request is waiting for the next frame (it reads the root there). */
  pending: boolean;
  /** Whether the pending request names a facing. */
  hasFacing: boolean;
  standUpPending: boolean;
  /** Standing after a stand-up (shows its last frame; before, sit-down's first). */
  stoodUp: boolean;
  done: boolean;
  failed: boolean;
  reason: string;
  num: Float64Array;
  holdT: Float32Array;
  holdR: Float32Array;
  /** The last output (what a crossfade starts from when it freezes it). */
  lastT: Float32Array;
  lastR: Float32Array;
  hasLast: boolean;
}

/** The measured seat geometry (model space of the clip, metres). */
interface Geometry { seatBack: number; hipsAboveSeat: number; hipsX: number; hipsZ: number; }

class Sit implements Choreographer {
  readonly state: SitState;
  private readonly joints: Int16Array;
  private readonly down: SampledClip | null;
  private readonly idle: SampledClip | null;
  private readonly up: SampledClip | null;
  private readonly downEvents: ClipEventMessage[];
  private readonly upEvents: ClipEventMessage[];
  private readonly geo: Geometry;
  private readonly poseA: Pose;
  private readonly poseB: Pose;
  /** Scratch for crossfadeStep. */
  private readonly xf = new Float64Array(XF_SIZE);
  private readonly at = { time: 0 };

  constructor(private readonly params: SitParams, private readonly bind: BindContext) {
    const sk = bind.skeleton;
    this.joints = maskJointList(bind.mask);
    this.down = this.resolve(params.sitDownClip);
    this.idle = this.resolve(params.sitIdleClip);
    this.up = this.resolve(params.standUpClip);
    this.downEvents = this.eventsOf(this.down, params.sitDownClip);
    this.upEvents = this.eventsOf(this.up, params.standUpClip);
    // Scratch (shared by the world's characters): both are written before they are read.
    [this.poseA, this.poseB] = bind.scratchPoses('ab', 2);
    this.geo = this.measure();
    const num = new Float64Array(S_COUNT);
    num[S_PROGRESS] = 1; num[S_WEIGHT] = 1;
    this.state = {
      phase: 'standing', pending: false, hasFacing: false, standUpPending: false, stoodUp: false, done: false, failed: false, reason: '',
      num, holdT: Float32Array.from(sk.restT), holdR: Float32Array.from(sk.restR),
      lastT: Float32Array.from(sk.restT), lastR: Float32Array.from(sk.restR), hasLast: false,
    };
  }

  private resolve(name: string): SampledClip | null {
    const c = this.bind.clip(name) ?? null;
    if (c === null) this.bind.report(diagnostic('choreographer/unknown-clip', [this.bind.id, name], `The sit "${this.bind.id}" has no clip "${name}" in the character's library; it cannot sit.`));
    return c;
  }

  private eventsOf(c: SampledClip | null, name: string): ClipEventMessage[] {
    const id = this.bind.id;
    return clipEventMessages(name, c?.bound.clip.events, id);
  }

  /** The seated hips relative to the root, from the sit-down clip's last frame. Bind-time. */
  private measure(): Geometry {
    const p = this.params, sk = this.bind.skeleton, hips = sk.humanoid.hips;
    const g: Geometry = { seatBack: p.seatBack, hipsAboveSeat: p.hipsAboveSeat, hipsX: 0, hipsZ: -p.seatBack };
    if (this.down === null || hips === undefined) return g;
    const pose = createPose(sk);
    this.down.sample({ time: this.down.bound.duration }, pose);
    const n = sk.parents.length, wt = new Float64Array(3 * n), wr = new Float64Array(4 * n);
    computeWorldTransforms(sk, pose.t, pose.r, wt, wr);
    g.hipsX = wt[3 * hips]; g.hipsZ = wt[3 * hips + 2];
    g.seatBack = -g.hipsZ;
    g.hipsAboveSeat = wt[3 * hips + 1] - p.seatHeight;
    return g;
  }

  /** The measured geometry: seatBack, hipsAboveSeat (metres). */
  geometry(): { seatBack: number; hipsAboveSeat: number } {
    return { seatBack: this.geo.seatBack, hipsAboveSeat: this.geo.hipsAboveSeat };
  }

  private current(): SampledClip | null {
    const ph = this.state.phase;
    if (ph === 'sittingDown') return this.down;
    if (ph === 'sitting') return this.idle;
    if (ph === 'standingUp') return this.up;
    if (ph === 'standing' && this.state.stoodUp) return this.up;
    return this.down;
  }

  update(frame: FrameContext, shadow: Pose): void {
    const s = this.state, n = s.num;
    if (s.pending) this.begin(frame);
    if (s.phase === 'stepping') {
      n[S_STEP] += frame.dt;
      if (n[S_STEP] >= this.params.stepTime) this.enter('sittingDown');
    }
    // the pose: the current clip (standing shows sit-down's first or stand-up's last frame)
    const clip = this.current();
    setRestPose(this.poseB, this.bind.skeleton);
    if (clip !== null) {
      this.at.time = s.phase === 'standing' ? (s.stoodUp ? clip.bound.duration : 0) : s.phase === 'stepping' ? 0 : n[S_TIME];
      clip.sample(this.at, this.poseB);
    }
    if (n[S_PROGRESS] < 1) {
      this.poseA.t.set(s.holdT);
      this.poseA.r.set(s.holdR);
      const xf = this.xf;
      xf[XF_DT] = frame.dt; xf[XF_FADE_TIME] = this.params.blendTime; xf[XF_MAX_RATE_DEG_S] = this.params.maxBlendRateDegS;
      crossfadeStep(shadow, this.poseA, this.poseB, this.joints, n, S_PROGRESS, S_WEIGHT, xf);
    } else {
      n[S_WEIGHT] = 1;
      copyJointsOut(shadow.t, shadow.r, this.poseB, this.joints);
    }
    copyJointsOut(this.state.lastT, this.state.lastR, shadow, this.joints);
    this.state.hasLast = true;
    this.claim(frame);
    this.advance(frame, clip);
  }

  /** Starts a sitDown request: reads the root, computes the aligned spot, checks the distance. */
  private begin(frame: FrameContext): void {
    const s = this.state, n = s.num, g = this.geo, root = frame.root;
    s.pending = false;
    if (!s.hasFacing) n[S_FACING] = root.heading;
    const f = n[S_FACING], c = Math.cos(f), sn = Math.sin(f);
    n[S_ALIGNED] = n[S_SEAT] - (c * g.hipsX + sn * g.hipsZ);
    n[S_ALIGNED + 1] = n[S_SEAT + 1] - this.params.seatHeight;
    n[S_ALIGNED + 2] = n[S_SEAT + 2] - (-sn * g.hipsX + c * g.hipsZ);
    n[S_START] = root.position[0]; n[S_START + 1] = root.position[1]; n[S_START + 2] = root.position[2];
    n[S_START_HEADING] = root.heading;
    const dx = n[S_ALIGNED] - n[S_START], dz = n[S_ALIGNED + 2] - n[S_START + 2];
    if (dx * dx + dz * dz > this.params.maxStep * this.params.maxStep) {
      s.failed = true;
      s.reason = 'tooFar';
      s.phase = 'standing';
      return;
    }
    s.stoodUp = false;
    n[S_STEP] = 0;
    let dh = n[S_FACING] - root.heading;
    dh = dh - 2 * Math.PI * Math.round(dh / (2 * Math.PI));
    const dy = n[S_ALIGNED + 1] - n[S_START + 1];
    // already there (within 1 cm and 1 degree): no step
    if (dx * dx + dz * dz + dy * dy < 1e-4 && Math.abs(dh) < 0.0175) this.enter('sittingDown');
    else s.phase = 'stepping';
  }

  /** Claims the root from stepping to the end of standing up. */
  private claim(frame: FrameContext): void {
    const s = this.state, n = s.num, ph = s.phase;
    if (ph === 'standing') return;
    const rc = frame.rootClaim;
    rc.active = true;
    rc.owner = this.bind.id;
    if (ph === 'stepping') {
      let u = n[S_STEP] / this.params.stepTime;
      u = u > 1 ? 1 : u;
      const k = u * u * (3 - 2 * u);
      for (let a = 0; a < 3; a++) rc.position[a] = n[S_START + a] + (n[S_ALIGNED + a] - n[S_START + a]) * k;
      let dh = n[S_FACING] - n[S_START_HEADING];
      dh = dh - 2 * Math.PI * Math.round(dh / (2 * Math.PI));
      rc.heading = n[S_START_HEADING] + dh * k;
      return;
    }
    rc.position[0] = n[S_ALIGNED]; rc.position[1] = n[S_ALIGNED + 1]; rc.position[2] = n[S_ALIGNED + 2];
    rc.heading = n[S_FACING];
  }

  /** Advances the clip time, broadcasting its events, and moves to the next phase at its end. */
  private advance(frame: FrameContext, clip: SampledClip | null): void {
    const s = this.state, n = s.num, ph = s.phase;
    if (clip === null || (ph !== 'sittingDown' && ph !== 'sitting' && ph !== 'standingUp')) return;
    const d = clip.bound.duration, from = n[S_TIME];
    let to = from + frame.dt;
    if (ph === 'sitting') {
      n[S_TIME] = d > 0 && to >= d ? to - d : to;
      if (s.standUpPending) { s.standUpPending = false; this.enter('standingUp'); }
      return;
    }
    if (to >= d) to = d;
    const list = ph === 'sittingDown' ? this.downEvents : this.upEvents;
    for (let i = 0; i < list.length; i++) {
      const t = list[i].data.time;
      if ((t >= from && t < to) || (to >= d && t === d && from < d)) frame.bus.broadcast(list[i]);
    }
    n[S_TIME] = to;
    if (to < d) return;
    if (ph === 'sittingDown') {
      this.enter('sitting');
      if (s.standUpPending) { s.standUpPending = false; this.enter('standingUp'); } else s.done = true;
    } else {
      this.enter('standing');
      s.stoodUp = true;
      s.done = true;
    }
  }

  /** Switches phase, restarting the clip time and crossfading from the last output. */
  private enter(phase: SitPhase): void {
    const s = this.state, n = s.num;
    s.phase = phase;
    n[S_TIME] = 0;
    if (!this.state.hasLast) return;
    s.holdT.set(this.state.lastT);
    s.holdR.set(this.state.lastR);
    n[S_PROGRESS] = 0;
    n[S_WEIGHT] = 0;
  }

  receive(message: Message): void {
    const s = this.state, n = s.num;
    if (message.type === 'standUp') {
      if (s.phase === 'sitting') { s.done = false; this.enter('standingUp'); } else if (s.phase === 'sittingDown' || s.phase === 'stepping') {
        s.done = false;
        s.standUpPending = true;
      }
      return;
    }
    if (message.type !== 'sitDown') return;
    const d = (message.data ?? {}) as { seat?: unknown; facing?: unknown };
    const seat = d.seat;
    if (!Array.isArray(seat) || seat.length !== 3 || !seat.every((v) => typeof v === 'number' && Number.isFinite(v))) return;
    if (s.phase !== 'standing' || this.down === null || this.idle === null || this.up === null) {
      this.bind.report(diagnostic('choreographer/bad-message', [this.bind.id, 'sitDown'], `The sit "${this.bind.id}" cannot sit down now (${s.phase}${this.down && this.idle && this.up ? '' : ', clips missing'}).`));
      return;
    }
    n[S_SEAT] = seat[0] as number; n[S_SEAT + 1] = seat[1] as number; n[S_SEAT + 2] = seat[2] as number;
    s.hasFacing = typeof d.facing === 'number' && Number.isFinite(d.facing);
    if (s.hasFacing) n[S_FACING] = d.facing as number;
    s.pending = true;
    s.done = false;
    s.failed = false;
    s.reason = '';
  }

  status(): string {
    const s = this.state;
    if (s.failed) return 'failed';
    if (s.pending) return 'sittingDown';
    if (s.done) return 'done';
    return s.phase === 'stepping' ? 'sittingDown' : s.phase;
  }
}

/** The sit type, registered as "sit". Default joints: the full body. */
export const sitType: ChoreographerType<SitParams> = {
  type: 'sit',
  kind: 'generator',
  paramsSchema: SitParamsSchema,
  description: 'Sits down on a seat point and stands up again; claims the root while seated.',
  defaultJoints: (skeleton) => namedMask(skeleton, 'fullBody'),
  create: (params, bind) => new Sit(params, bind),
  messages: { sitDown: SitDownSchema, standUp: z.strictObject({}) },
};
