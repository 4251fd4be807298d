/**
 * The jump choreographer (paper 4.4 and 7.1): a full-body generator that plays the in-place
 * jump clip while it carries the root along a flight from the take-off point to the landing
 * point, so that one clip serves any distance up to `maxDistance`.
 *
 * The clip's `takeoff` and `land` events split it into ground, flight and ground. Before
 * take-off the root stays at the start (turning toward the landing point over the crouch
 * when `turn` is on); after landing it stays at the landing point. In flight it moves
 * linearly in time over the ground, and its height follows the part of a ballistic arc
 * (gravity `gravity`) that the clip's own hips bob does not already give: the clip's flight
 * bob is measured at bind time (a parabola through the hips height at take-off, mid-flight
 * and landing), so clip hips + root make one parabola of the flight's duration. A jump
 * faster than `maxSpeed` over the ground lengthens the flight by slowing the clip between
 * take-off and land (a time warp), keeping the take-off and landing motion as authored.
 *
 * It claims the root (frame.rootClaim) every frame from the start of the jump to its end and
 * broadcasts {type:'jumpStarted'} and {type:'jumpEnded'} (a pose graph weight that lets it
 * supersede locomotion listens for them) and the clip's events as 'clipEvent' messages.
 *
 * Messages: `jump` { target: [x, y, z] } (world landing point) or { distance, heading? }
 * (metres ahead along a heading, default the root's). Status: 'idle', 'jumping', 'done',
 * 'failed' (the landing point is farther than maxDistance, or the clip is missing).
 */
import type { SampledClip } from '../../core/clip/index.ts';
import { clipEventMessages, type BindContext, type ClipEventMessage, type Choreographer, type ChoreographerType, type FrameContext, type Message } from '../../core/coordinator/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import { createPose, type Pose } from '../../core/pose/index.ts';
import { computeWorldTransforms, namedMask } from '../../core/skeleton/index.ts';
import { z } from '../../core/zod.ts';

/** Parameters of a jump node. */
export const JumpParamsSchema = z.strictObject({
  clip: z.string().max(256).default('jump'),
  /** The farthest landing point accepted, metres over the ground. */
  maxDistance: z.number().finite().min(0).max(20).default(3),
  /** The fastest plausible speed over the ground in flight, m/s; farther jumps fly longer. */
  maxSpeed: z.number().finite().min(0.5).max(20).default(5),
  gravity: z.number().finite().min(0.1).max(50).default(9.81),
  /** Turn toward the landing point during the crouch. */
  turn: z.boolean().default(true),
});
/** Parsed jump parameters. */
export type JumpParams = z.infer<typeof JumpParamsSchema>;

const Point = z.tuple([z.number(), z.number(), z.number()]);
/** Data of the `jump` message: a landing point, or a distance along a heading. */
export const JumpMessageSchema = z.union([
  z.strictObject({ target: Point }),
  z.strictObject({ distance: z.number().finite().min(0), heading: z.number().finite().optional() }),
]);

/** Indices into JumpState.num. */
export const J_START = 0; // 3: the root at the start
export const J_START_HEADING = 3;
export const J_TARGET = 4; // 3: the landing point
export const J_HEADING = 7; // the heading of the flight
export const J_TIME = 8; // clip time
export const J_WARP = 9; // the flight's slow-down, >= 1
export const J_BUMP = 10; // the root's extra arc height at mid-flight, metres
export const J_DISTANCE = 11; // pending request: distance, heading
export const J_REQ_HEADING = 12;
const J_COUNT = 13;

/** The jump's plain-data state. */
export interface JumpState {
  phase: 'idle' | 'pending' | 'jumping' | 'done' | 'failed';
  /** The pending request: 'target' (J_TARGET holds it) or 'distance' (J_DISTANCE, J_REQ_HEADING). */
  mode: 'target' | 'distance';
  hasHeading: boolean;
  num: Float64Array;
}

class Jump implements Choreographer {
  readonly state: JumpState = { phase: 'idle', mode: 'target', hasHeading: false, num: new Float64Array(J_COUNT) };
  private readonly clip: SampledClip | null;
  private readonly events: ClipEventMessage[];
  private readonly started: Message;
  private readonly ended: Message;
  private readonly at = { time: 0 };
  /** Scratch for ground queries: x, y, z, normal. */
  private readonly io = new Float64Array(6);
  /** Clip times of take-off and landing, and the clip's own flight bob height (metres). */
  private readonly takeoff: number;
  private readonly land: number;
  private readonly clipBump: number;

  constructor(private readonly params: JumpParams, private readonly bind: BindContext) {
    this.clip = bind.clip(params.clip) ?? null;
    const id = bind.id;
    this.started = { type: 'jumpStarted', data: { choreographer: id } };
    this.ended = { type: 'jumpEnded', data: { choreographer: id } };
    const c = this.clip;
    this.events = clipEventMessages(params.clip, c?.bound.clip.events, id);
    const ev = (name: string): number => c?.bound.clip.events?.find((e) => e.name === name)?.time ?? NaN;
    this.takeoff = ev('takeoff');
    this.land = ev('land');
    if (c === null) {
      bind.report(diagnostic('choreographer/unknown-clip', [id, 'clip'], `The jump "${id}" has no clip "${params.clip}" in the character's library; it cannot jump.`));
    } else if (!(this.land > this.takeoff)) {
      bind.report(diagnostic('choreographer/unknown-clip', [id, 'clip'], `The clip "${params.clip}" has no takeoff and land events; the jump flies from its first to its last frame.`));
      this.takeoff = 0;
      this.land = c.bound.duration;
    }
    this.clipBump = c === null ? 0 : this.measureBump(c);
  }

  /** The clip's hips bob in flight above the line from take-off to landing height, at mid-flight. Bind-time. */
  private measureBump(c: SampledClip): number {
    const sk = this.bind.skeleton, hips = sk.humanoid.hips;
    if (hips === undefined) return 0;
    const pose = createPose(sk), n = sk.parents.length, wt = new Float64Array(3 * n), wr = new Float64Array(4 * n);
    const hipsY = (time: number): number => {
      c.sample({ time }, pose);
      computeWorldTransforms(sk, pose.t, pose.r, wt, wr);
      return wt[3 * hips + 1];
    };
    const y0 = hipsY(this.takeoff), y1 = hipsY(this.land), ym = hipsY(0.5 * (this.takeoff + this.land));
    return ym - 0.5 * (y0 + y1);
  }

  update(frame: FrameContext, shadow: Pose): void {
    const s = this.state, n = s.num, c = this.clip;
    if (c === null) return;
    let first = false;
    if (s.phase === 'pending') first = this.begin(frame);
    const from = n[J_TIME];
    if (s.phase === 'jumping' && !first) {
      // advance the clip: real time outside the flight, slowed by the warp inside it
      let t = from, rem = frame.dt;
      if (t < this.takeoff) {
        const step = rem < this.takeoff - t ? rem : this.takeoff - t;
        t += step; rem -= step;
      }
      if (rem > 0 && t < this.land) {
        const need = (this.land - t) * n[J_WARP];
        if (rem <= need) { t += rem / n[J_WARP]; rem = 0; } else { t = this.land; rem -= need; }
      }
      t += rem;
      n[J_TIME] = t > c.bound.duration ? c.bound.duration : t;
    }
    this.at.time = n[J_TIME];
    c.sample(this.at, shadow);
    if (s.phase !== 'jumping') return;
    this.claim(frame);
    const to = n[J_TIME], list = this.events;
    for (let i = 0; i < list.length; i++) {
      const t = list[i].data.time;
      if ((t > from && t <= to) || (first && t === 0)) frame.bus.broadcast(list[i]);
    }
    if (to >= c.bound.duration) {
      s.phase = 'done';
      frame.bus.broadcast(this.ended);
    }
  }

  /** Starts a pending jump: reads the root, resolves the landing point, checks it. True when it starts. */
  private begin(frame: FrameContext): boolean {
    const s = this.state, n = s.num, root = frame.root, p = this.params;
    n[J_START] = root.position[0]; n[J_START + 1] = root.position[1]; n[J_START + 2] = root.position[2];
    n[J_START_HEADING] = root.heading;
    if (s.mode === 'distance') {
      const h = s.hasHeading ? n[J_REQ_HEADING] : root.heading;
      const io = this.io;
      io[0] = n[J_START] + n[J_DISTANCE] * Math.sin(h);
      io[2] = n[J_START + 2] + n[J_DISTANCE] * Math.cos(h);
      io[1] = n[J_START + 1];
      frame.ground.sample(io, 0); // lands on the ground there
      n[J_TARGET] = io[0]; n[J_TARGET + 1] = Number.isFinite(io[1]) ? io[1] : n[J_START + 1]; n[J_TARGET + 2] = io[2];
    }
    const dx = n[J_TARGET] - n[J_START], dz = n[J_TARGET + 2] - n[J_START + 2];
    const d = Math.sqrt(dx * dx + dz * dz);
    if (d > p.maxDistance) {
      s.phase = 'failed';
      this.bind.report(diagnostic('choreographer/bad-message', [this.bind.id, 'jump'], `The jump "${this.bind.id}" was refused: the landing point is ${d.toFixed(2)} m away, more than maxDistance ${p.maxDistance} m.`));
      return false;
    }
    n[J_HEADING] = d > 1e-3 && p.turn ? Math.atan2(dx, dz) : root.heading;
    const flight = this.land - this.takeoff;
    const warp = d / (p.maxSpeed * flight);
    n[J_WARP] = warp > 1 ? warp : 1;
    const T = flight * n[J_WARP];
    n[J_BUMP] = (p.gravity * T * T) / 8 - this.clipBump;
    n[J_TIME] = 0;
    s.phase = 'jumping';
    frame.bus.broadcast(this.started);
    return true;
  }

  /** The root this frame: at the start, in flight, or at the landing point. */
  private claim(frame: FrameContext): void {
    const n = this.state.num, rc = frame.rootClaim, t = n[J_TIME];
    let u = (t - this.takeoff) / (this.land - this.takeoff);
    u = u < 0 ? 0 : u > 1 ? 1 : u;
    rc.active = true;
    rc.owner = this.bind.id;
    rc.position[0] = n[J_START] + (n[J_TARGET] - n[J_START]) * u;
    rc.position[1] = n[J_START + 1] + (n[J_TARGET + 1] - n[J_START + 1]) * u + 4 * n[J_BUMP] * u * (1 - u);
    rc.position[2] = n[J_START + 2] + (n[J_TARGET + 2] - n[J_START + 2]) * u;
    // turn toward the flight over the crouch (smoothly), then hold it
    let k = this.takeoff > 0 ? t / this.takeoff : 1;
    k = k > 1 ? 1 : k;
    k = k * k * (3 - 2 * k);
    let dh = n[J_HEADING] - n[J_START_HEADING];
    dh = dh - 2 * Math.PI * Math.round(dh / (2 * Math.PI));
    rc.heading = n[J_START_HEADING] + dh * k;
  }

  receive(message: Message): void {
    if (message.type !== 'jump') return;
    const s = this.state, n = s.num;
    if (this.clip === null || s.phase === 'jumping' || s.phase === 'pending') {
      s.phase = this.clip === null ? 'failed' : s.phase;
      this.bind.report(diagnostic('choreographer/bad-message', [this.bind.id, 'jump'], `The jump "${this.bind.id}" cannot jump now (${this.clip === null ? 'no clip' : 'already jumping'}).`));
      return;
    }
    const d = (message.data ?? {}) as { target?: unknown; distance?: unknown; heading?: unknown };
    const tg = d.target;
    if (Array.isArray(tg) && tg.length === 3 && tg.every((v) => typeof v === 'number' && Number.isFinite(v))) {
      s.mode = 'target';
      n[J_TARGET] = tg[0] as number; n[J_TARGET + 1] = tg[1] as number; n[J_TARGET + 2] = tg[2] as number;
    } else if (typeof d.distance === 'number' && Number.isFinite(d.distance) && d.distance >= 0) {
      s.mode = 'distance';
      n[J_DISTANCE] = d.distance;
      s.hasHeading = typeof d.heading === 'number' && Number.isFinite(d.heading);
      if (s.hasHeading) n[J_REQ_HEADING] = d.heading as number;
    } else {
      return;
    }
    s.phase = 'pending';
  }

  status(): string {
    const ph = this.state.phase;
    return ph === 'pending' ? 'jumping' : ph;
  }
}

/** The jump type, registered as "jump". Default joints: the full body. */
export const jumpType: ChoreographerType<JumpParams> = {
  type: 'jump',
  kind: 'generator',
  paramsSchema: JumpParamsSchema,
  description: 'Jumps to a landing point: the in-place jump clip with the root carried along a ballistic flight.',
  defaultJoints: (skeleton) => namedMask(skeleton, 'fullBody'),
  create: (params, bind) => new Jump(params, bind),
  messages: { jump: JumpMessageSchema },
};
