/**
 * The clip player: a generator that plays one clip at a time from the clip library on its
 * shadow's joints, loops or holds at the end, and broadcasts the clip's named events
 * (footstep, grab, release, ...) as it plays through them.
 *
 * Messages: `play` { clip?, time? } starts a clip (or restarts the current one), `stop`
 * freezes it, `speed` { value } sets the playback rate. Status: "playing", "done" (a
 * non-looping clip reached its end), "stopped" or "empty".
 */
import type { BoundClip, SampledClip } from '../../core/clip/index.ts';
import { clipEventMessages, type BindContext, type ClipEventMessage, type Choreographer, type ChoreographerType, type FrameContext, type Message } from '../../core/coordinator/index.ts';
import type { Pose } from '../../core/pose/index.ts';
import { namedMask } from '../../core/skeleton/index.ts';
import { z } from '../../core/zod.ts';

/** Parameters of a clip player node. */
export const ClipPlayerParamsSchema = z.strictObject({
  /** The clip to start with; none plays until a `play` message names one. */
  clip: z.string().max(256).optional(),
  /** Playback rate; 1 = authored speed. */
  speed: z.number().finite().default(1),
  /** Overrides the clip's own loop flag. */
  loop: z.boolean().optional(),
  /** Start time in seconds. */
  startTime: z.number().finite().default(0),
  /** Start at a random phase drawn from the character's RNG on the first frame. */
  randomPhase: z.boolean().default(false),
});
/** Parsed clip player parameters. */
export type ClipPlayerParams = z.infer<typeof ClipPlayerParamsSchema>;

/** The clip player's plain-data state. */
export interface ClipPlayerState {
  clip: string;
  /** Clip time in seconds of the next sample. */
  time: number;
  speed: number;
  playing: boolean;
  done: boolean;
  started: boolean;
}

class ClipPlayer implements Choreographer {
  readonly state: ClipPlayerState;
  /** The clip `state.clip` names, resolved when the name changes (never per frame). */
  private currentName = '';
  private current: SampledClip | null = null;
  private currentEvents: readonly ClipEventMessage[] = [];
  private readonly events = new Map<string, ClipEventMessage[]>();
  /** This frame's clip-time span [from, to) for broadcastEvents. */
  private readonly span = new Float64Array(2);

  constructor(
    private readonly params: ClipPlayerParams,
    private readonly bind: BindContext,
  ) {
    this.state = {
      clip: params.clip ?? '', time: params.startTime, speed: params.speed,
      playing: params.clip !== undefined, done: false, started: false,
    };
  }

  /**
   * The sampled clip for `state.clip`, resolved again only when the name has changed. The
   * lookup lives in its own method: a function that creates a closure allocates a context on
   * every call, even on the path that does not create it.
   */
  private resolve(): SampledClip | null {
    if (this.state.clip === this.currentName) return this.current;
    return this.resolveChanged();
  }

  /** Looks up the sampled clip and its event messages for a new `state.clip`. Bind-time work. */
  private resolveChanged(): SampledClip | null {
    const name = this.state.clip;
    this.currentName = name;
    this.current = name === '' ? null : (this.bind.clip(name) ?? null);
    let events = this.events.get(name);
    if (!events) {
      const id = this.bind.id;
      events = clipEventMessages(name, this.current?.bound.clip.events, id);
      this.events.set(name, events);
    }
    this.currentEvents = events;
    return this.current;
  }

  private loops(b: BoundClip): boolean {
    return this.params.loop ?? b.clip.loop;
  }

  update(frame: FrameContext, shadow: Pose): void {
    const s = this.state;
    const sampled = this.resolve();
    if (sampled === null) return;
    const b = sampled.bound;
    if (!s.started) {
      s.started = true;
      if (this.params.randomPhase && b.duration > 0) s.time = frame.rng.next() * b.duration;
    }
    sampled.sample(s, shadow);
    if (!s.playing) return;
    const prev = s.time;
    let next = prev + frame.dt * s.speed;
    const loop = this.loops(b);
    if (!loop && next >= b.duration) {
      next = b.duration;
      s.done = true;
      s.playing = false;
    }
    // The span goes over in an array: double arguments to a call V8 does not inline are boxed.
    this.span[0] = prev; this.span[1] = next;
    if (this.currentEvents.length > 0) this.broadcastEvents(frame, b, loop);
    s.time = loop && b.duration > 0 && next >= b.duration ? next - b.duration : next;
  }

  /** Broadcasts the events in [span[0], span[1]) of clip time, across a loop's wrap. */
  private broadcastEvents(frame: FrameContext, b: BoundClip, loop: boolean): void {
    const list = this.currentEvents;
    const from = this.span[0], to = this.span[1], d = b.duration;
    for (let i = 0; i < list.length; i++) {
      const t = list[i].data.time;
      const hit = (t >= from && t < to) || (loop && to > d && t + d >= from && t + d < to) || (!loop && to >= d && t === d && from < d);
      if (hit) frame.bus.broadcast(list[i]);
    }
  }

  receive(message: Message): void {
    const s = this.state;
    const data = (message.data ?? {}) as { clip?: unknown; time?: unknown; value?: unknown };
    if (message.type === 'play') {
      if (typeof data.clip === 'string') s.clip = data.clip;
      s.time = typeof data.time === 'number' && Number.isFinite(data.time) ? data.time : 0;
      s.playing = s.clip !== '';
      s.done = false;
    } else if (message.type === 'stop') {
      s.playing = false;
    } else if (message.type === 'speed' && typeof data.value === 'number' && Number.isFinite(data.value)) {
      s.speed = data.value;
    }
  }

  status(): string {
    if (this.state.clip === '') return 'empty';
    if (this.state.done) return 'done';
    return this.state.playing ? 'playing' : 'stopped';
  }
}

/** The clip player type, registered as "clipPlayer". Default joints: the full body. */
export const clipPlayerType: ChoreographerType<ClipPlayerParams> = {
  type: 'clipPlayer',
  kind: 'generator',
  paramsSchema: ClipPlayerParamsSchema,
  description: 'Plays clips from the library on its joints; broadcasts clip events.',
  defaultJoints: (skeleton) => namedMask(skeleton, 'fullBody'),
  create: (params, bind: BindContext) => new ClipPlayer(params, bind),
};
