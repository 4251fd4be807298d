/**
 * The gesture choreographer (paper 4.4): a generator on the upper body that plays named
 * clips with a fade in and out, crossfades from the outgoing clip to the incoming one, keeps
 * a bounded queue or replaces by policy, broadcasts the clip's events and a `gestureEnded`
 * when a clip reaches its end.
 *
 * Two sources are blended with a smooth weight (slerp per joint): the outgoing one (a
 * clip still playing, the rest pose, or a frozen copy of the last output when a crossfade is
 * interrupted) and the incoming one. The weight never moves the output by more than
 * `maxBlendRateDegS * dt` on its own, so a fade between distant poses takes longer than
 * asked rather than pop. With nothing playing it holds the first frame of `restClip`
 * (default 'idle', arms relaxed); without that clip it holds the last pose it showed.
 *
 * A clip replaced before its end reports its `gestureEnded` once it has faded out, so an
 * Actor waiting for it never hangs.
 *
 * Messages: `play` { clip, policy?, fadeIn?, fadeOut? }, `stop` {}. Status: 'idle' (nothing
 * played yet), 'playing', 'done' (the last clip ended), 'failed' (the last play named a clip
 * not in the library; reported as choreographer/unknown-clip).
 */
import type { SampledClip } from '../../core/clip/index.ts';
import { clipEventMessages, type BindContext, type ClipEventMessage, type Choreographer, type ChoreographerType, type FrameContext, type Message } from '../../core/coordinator/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import { setRestPose, type Pose } from '../../core/pose/index.ts';
import { maskJointList, namedMask } from '../../core/skeleton/index.ts';
import { z } from '../../core/zod.ts';
import { copyJointsOut, crossfadeStep, XF_DT, XF_FADE_TIME, XF_MAX_RATE_DEG_S, XF_SIZE } from '../../core/pose/index.ts';

/** Parameters of a gesture node. */
export const GestureParamsSchema = z.strictObject({
  /** The clip whose first frame is the neutral pose held when nothing plays. */
  restClip: z.string().max(256).default('idle'),
  /** What a `play` without a policy does while a clip plays. */
  policy: z.enum(['queue', 'replace']).default('queue'),
  /** Default fade in and out, seconds. */
  fadeIn: z.number().finite().min(0).max(5).default(0.3),
  fadeOut: z.number().finite().min(0).max(5).default(0.3),
  /** How many plays may wait in the queue; a play beyond it is refused. */
  queueLength: z.number().int().min(1).max(32).default(8),
  /** The most a crossfade's weight alone may turn a joint, degrees per second. */
  maxBlendRateDegS: z.number().finite().min(1).max(10_000).default(150),
});
/** Parsed gesture parameters. */
export type GestureParams = z.infer<typeof GestureParamsSchema>;

/** Data of the `play` message. */
export const GesturePlaySchema = z.strictObject({
  clip: z.string().min(1).max(256),
  policy: z.enum(['queue', 'replace']).optional(),
  fadeIn: z.number().finite().min(0).max(5).optional(),
  fadeOut: z.number().finite().min(0).max(5).optional(),
});

/** One blend source: a clip playing, the rest clip's first frame, or the frozen hold pose. */
export interface GestureSource {
  kind: 'clip' | 'rest' | 'hold';
  clip: string;
  /** The clip reached its end (gestureEnded sent). */
  ended: boolean;
  /** Its fade out (to the next clip or to rest) has begun. */
  leaving: boolean;
}

/** A play waiting in the queue. */
export interface QueuedGesture {
  clip: string;
  fadeIn: number;
  fadeOut: number;
}

/** The gesture's plain-data state. */
export interface GestureState {
  a: GestureSource;
  b: GestureSource;
  /**
   * The numbers, in one array so that no double is boxed per frame: [a's clip time, b's clip
   * time, a's fade out, b's fade out, crossfade progress from a to b in [0, 1] (1: b alone
   * shows), the crossfade's time, b's smooth weight this frame]. See the G_* indices.
   */
  num: Float64Array;
  queue: QueuedGesture[];
  played: boolean;
  failed: boolean;
  /** The frozen pose ('hold' sources): local translations and rotations of every joint. */
  holdT: Float32Array;
  holdR: Float32Array;
  /** The last output (what a crossfade starts from when it freezes it). */
  lastT: Float32Array;
  lastR: Float32Array;
  hasLast: boolean;
}

interface EndedMessage extends Message {
  readonly data: { readonly clip: string; readonly choreographer: string };
}

/** Indices into GestureState.num: clip time and fade out of source slot 0 (a) and 1 (b), then the crossfade. */
export const G_TIME = 0;
export const G_FADE_OUT = 2;
export const G_PROGRESS = 4;
export const G_FADE_TIME = 5;
export const G_WEIGHT = 6;
const A = 0, B = 1;

function source(kind: GestureSource['kind'], clip: string): GestureSource {
  return { kind, clip, ended: false, leaving: false };
}

function copySource(out: GestureSource, s: GestureSource): void {
  out.kind = s.kind; out.clip = s.clip; out.ended = s.ended; out.leaving = s.leaving;
}

class Gesture implements Choreographer {
  readonly state: GestureState;
  private readonly joints: Int16Array;
  private readonly clips = new Map<string, SampledClip>();
  private readonly events = new Map<string, ClipEventMessage[]>();
  private readonly ended = new Map<string, EndedMessage>();
  private readonly rest: SampledClip | null;
  private readonly poseA: Pose;
  private readonly poseB: Pose;
  /** Scratch for crossfadeStep. */
  private readonly xf = new Float64Array(XF_SIZE);
  /** The fade in and fade out of the next crossfade, set before start() or toRest(). */
  private readonly fades = new Float64Array(2);
  private readonly at = { time: 0 };

  constructor(private readonly params: GestureParams, private readonly bind: BindContext) {
    const sk = bind.skeleton;
    this.joints = maskJointList(bind.mask);
    // Scratch (shared by the world's characters): both are written before they are read.
    [this.poseA, this.poseB] = bind.scratchPoses('ab', 2);
    this.rest = bind.clip(params.restClip) ?? null;
    const restSource = this.rest ? source('rest', params.restClip) : source('hold', '');
    this.state = {
      a: { ...restSource }, b: restSource, num: Float64Array.of(0, 0, 0, 0, 1, 0, 1), queue: [],
      played: false, failed: false, holdT: Float32Array.from(sk.restT), holdR: Float32Array.from(sk.restR),
      lastT: Float32Array.from(sk.restT), lastR: Float32Array.from(sk.restR), hasLast: false,
    };
  }

  /** Resolves a clip and its messages once; false for a clip not in the library. Bind-time work. */
  private ensure(name: string): boolean {
    if (this.clips.has(name)) return true;
    const c = this.bind.clip(name);
    if (!c) return false;
    const id = this.bind.id;
    this.clips.set(name, c);
    this.events.set(name, clipEventMessages(name, c.bound.clip.events, id));
    this.ended.set(name, { type: 'gestureEnded', data: { clip: name, choreographer: id } });
    return true;
  }

  private sampleSource(src: GestureSource, slot: number, out: Pose): void {
    setRestPose(out, this.bind.skeleton);
    if (src.kind === 'hold') {
      out.t.set(this.state.holdT);
      out.r.set(this.state.holdR);
      return;
    }
    const c = src.kind === 'rest' ? this.rest : (this.clips.get(src.clip) ?? null);
    if (c === null) return;
    this.at.time = src.kind === 'rest' ? 0 : this.state.num[G_TIME + slot];
    c.sample(this.at, out);
  }

  update(frame: FrameContext, shadow: Pose): void {
    const s = this.state, n = s.num;
    this.sampleSource(s.b, B, this.poseB);
    const blending = n[G_PROGRESS] < 1;
    if (blending) {
      this.sampleSource(s.a, A, this.poseA);
      const xf = this.xf;
      xf[XF_DT] = frame.dt; xf[XF_FADE_TIME] = n[G_FADE_TIME]; xf[XF_MAX_RATE_DEG_S] = this.params.maxBlendRateDegS;
      crossfadeStep(shadow, this.poseA, this.poseB, this.joints, n, G_PROGRESS, G_WEIGHT, xf);
    } else {
      n[G_WEIGHT] = 1;
      copyJointsOut(shadow.t, shadow.r, this.poseB, this.joints);
    }
    copyJointsOut(this.state.lastT, this.state.lastR, shadow, this.joints);
    this.state.hasLast = true;
    if (blending) {
      this.advance(frame, s.a, A);
      // the outgoing clip is gone: if it had not reached its end (replaced), it ends now
      if (n[G_PROGRESS] >= 1) this.drop(frame, s.a);
    }
    this.advance(frame, s.b, B);
    this.schedule();
  }

  /** Advances a playing clip by dt, broadcasting its events and its end. */
  private advance(frame: FrameContext, src: GestureSource, slot: number): void {
    if (src.kind !== 'clip' || src.ended) return;
    const c = this.clips.get(src.clip);
    if (!c) return;
    const n = this.state.num;
    const d = c.bound.duration, from = n[G_TIME + slot];
    let to = from + frame.dt;
    if (to >= d) to = d;
    const list = this.events.get(src.clip);
    if (list) {
      for (let i = 0; i < list.length; i++) {
        const t = list[i].data.time;
        if ((t >= from && t < to) || (to >= d && t === d && from < d)) frame.bus.broadcast(list[i]);
      }
    }
    n[G_TIME + slot] = to;
    if (to >= d) {
      src.ended = true;
      const m = this.ended.get(src.clip);
      if (m) frame.bus.broadcast(m);
    }
  }

  /** Reports the end of an outgoing clip that faded away before reaching its end. */
  private drop(frame: FrameContext, src: GestureSource): void {
    if (src.kind !== 'clip' || src.ended) return;
    src.ended = true;
    const m = this.ended.get(src.clip);
    if (m) frame.bus.broadcast(m);
  }

  /** Starts the fade out of the incoming clip when it nears its end: to the next queued clip or to rest. */
  private schedule(): void {
    const s = this.state, b = s.b, n = s.num;
    if (b.kind !== 'clip' || b.leaving) return;
    const c = this.clips.get(b.clip);
    if (c === undefined) return;
    if (n[G_TIME + B] < c.bound.duration - n[G_FADE_OUT + B] && !b.ended) return;
    b.leaving = true;
    const next = s.queue.length > 0 ? s.queue.shift() : undefined;
    if (next !== undefined) {
      this.fades[0] = next.fadeIn; this.fades[1] = next.fadeOut;
      this.start(next.clip);
    } else {
      this.fades[0] = n[G_FADE_OUT + B];
      this.toRest();
    }
  }

  /** Crossfades to a clip from what shows now, over fades[0], fading out over fades[1]. */
  private start(clip: string): void {
    const s = this.state;
    this.beginFade();
    const b = s.b;
    b.kind = 'clip'; b.clip = clip; b.ended = false; b.leaving = false;
    s.num[G_TIME + B] = 0; s.num[G_FADE_OUT + B] = this.fades[1];
    s.played = true;
  }

  /** Crossfades to the rest pose (the rest clip's first frame, or the last pose held) over fades[0]. */
  private toRest(): void {
    const s = this.state;
    this.beginFade();
    if (this.rest) {
      s.b.kind = 'rest'; s.b.clip = this.params.restClip;
    } else {
      this.freezeLast();
      s.b.kind = 'hold'; s.b.clip = '';
    }
    s.b.ended = true; s.b.leaving = true;
    s.num[G_TIME + B] = 0; s.num[G_FADE_OUT + B] = 0;
  }

  /** The incoming source becomes the outgoing one (or, mid-crossfade, a frozen copy of the output). */
  private beginFade(): void {
    const s = this.state, n = s.num;
    if (n[G_PROGRESS] < 1) {
      this.freezeLast();
      s.a.kind = 'hold'; s.a.clip = ''; s.a.ended = true; s.a.leaving = true;
      n[G_TIME + A] = 0; n[G_FADE_OUT + A] = 0;
    } else {
      copySource(s.a, s.b);
      n[G_TIME + A] = n[G_TIME + B]; n[G_FADE_OUT + A] = n[G_FADE_OUT + B];
    }
    n[G_PROGRESS] = 0;
    n[G_WEIGHT] = 0;
    n[G_FADE_TIME] = this.fades[0];
  }

  private freezeLast(): void {
    if (!this.state.hasLast) return;
    this.state.holdT.set(this.state.lastT);
    this.state.holdR.set(this.state.lastR);
  }

  receive(message: Message): void {
    const s = this.state;
    if (message.type === 'stop') {
      s.queue.length = 0;
      if (s.b.kind === 'clip' && !s.b.leaving) {
        s.b.leaving = true;
        this.fades[0] = s.num[G_FADE_OUT + B];
        this.toRest();
      }
      return;
    }
    if (message.type !== 'play') return;
    const d = (message.data ?? {}) as { clip?: unknown; policy?: unknown; fadeIn?: unknown; fadeOut?: unknown };
    if (typeof d.clip !== 'string' || d.clip === '') return;
    if (!this.ensure(d.clip)) {
      s.failed = true;
      this.bind.report(diagnostic('choreographer/unknown-clip', [this.bind.id, 'play', 'clip'], `The gesture "${this.bind.id}" has no clip "${d.clip}" in the character's library; nothing was played.`));
      return;
    }
    const fadeIn = finiteIn(d.fadeIn, this.params.fadeIn), fadeOut = finiteIn(d.fadeOut, this.params.fadeOut);
    const policy = d.policy === 'queue' || d.policy === 'replace' ? d.policy : this.params.policy;
    s.failed = false;
    const busy = s.b.kind === 'clip' && !s.b.leaving;
    if (policy === 'replace' || !busy) {
      s.queue.length = 0;
      if (s.b.kind === 'clip') s.b.leaving = true;
      this.fades[0] = fadeIn; this.fades[1] = fadeOut;
      this.start(d.clip);
      return;
    }
    if (s.queue.length >= this.params.queueLength) {
      this.bind.report(diagnostic('choreographer/bad-message', [this.bind.id, 'play'], `The gesture "${this.bind.id}" queue is full (${this.params.queueLength}); "${d.clip}" was dropped.`));
      return;
    }
    s.queue.push({ clip: d.clip, fadeIn, fadeOut });
  }

  status(): string {
    const s = this.state;
    if (s.failed) return 'failed';
    if ((s.b.kind === 'clip' && !s.b.ended) || (s.num[G_PROGRESS] < 1 && s.a.kind === 'clip' && !s.a.ended)) return 'playing';
    return s.played ? 'done' : 'idle';
  }
}

function finiteIn(v: unknown, fallback: number): number {
  return typeof v === 'number' && Number.isFinite(v) && v >= 0 ? v : fallback;
}

/** The gesture type, registered as "gesture". Default joints: the upper body. */
export const gestureType: ChoreographerType<GestureParams> = {
  type: 'gesture',
  kind: 'generator',
  paramsSchema: GestureParamsSchema,
  description: 'Plays named gesture clips with fades, queued or replaced; reports when each ends.',
  defaultJoints: (skeleton) => namedMask(skeleton, 'upperBody'),
  create: (params, bind) => new Gesture(params, bind),
  messages: { play: GesturePlaySchema, stop: z.strictObject({}) },
};
