/**
 * The three.js AnimationMixer adapter: a generator that drives an unmodified
 * THREE.AnimationMixer over a THREE.Bone hierarchy built from the character's skeleton, and
 * reads every bone's quaternion and position back into its shadow each frame. The
 * character's clips are converted to THREE.AnimationClips once, when first played. The
 * proof that an existing controller becomes a choreographer without changes to it.
 *
 * Timing follows clipPlayer: the pose of frame f is the mixer at time f dt (each update
 * advances the mixer by the previous frame's step, then reads the bones).
 *
 * Messages: `play` { clip, fadeIn? } (a cross-fade from the clip playing, crossFadeTo),
 * `stop` (stops every action; the shadow holds its last pose and the mixer no longer runs). Status: "playing", "idle" (nothing playing, or a one-shot clip at its end),
 * "failed" (the last clip asked for does not exist).
 *
 * Snapshots: the state records the clips, their action times, the mixer's time and the
 * fade; a restore puts the mixer back to exactly that (times set, the fade rescheduled at its
 * original start on the mixer's clock).
 */
import { AnimationMixer, LoopOnce, LoopRepeat, type AnimationAction, type Bone } from 'three';
import { clipEventMessages, type BindContext, type ClipEventMessage, type Choreographer, type ChoreographerType, type FrameContext, type Message } from '../../core/coordinator/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import type { Pose } from '../../core/pose/index.ts';
import { namedMask } from '../../core/skeleton/index.ts';
import { z } from '../../core/zod.ts';
import { createThreeBones } from '../three-bones/index.ts';
import { toThreeClip } from './three-clips.ts';

/** Parameters of a three.js mixer node. */
export const ThreeMixerParamsSchema = z.strictObject({
  /** The clip to start with. */
  clip: z.string().max(256).optional(),
  /** Overrides every clip's own loop flag. */
  loop: z.boolean().optional(),
  /** Playback rate (the mixer's timeScale). */
  speed: z.number().finite().min(0).max(10).default(1),
});
/** Parsed three.js mixer parameters. */
export type ThreeMixerParams = z.infer<typeof ThreeMixerParamsSchema>;

/** Messages: `play` { clip, fadeIn? (s) }, `stop`. */
export const ThreeMixerMessages = {
  play: z.strictObject({ clip: z.string().min(1).max(256), fadeIn: z.number().min(0).max(10).optional() }),
  stop: z.strictObject({}).optional(),
} as const;

/** The adapter's plain-data state. */
export interface ThreeMixerState {
  /** The clip playing (or held at its end), '' for none. */
  clip: string;
  /** Its action's time, after the last update. */
  time: number;
  playing: boolean;
  failed: boolean;
  /** The clip fading out, '' for none, its action time, and the fade's start (mixer clock) and length. */
  fadeFrom: string;
  fadeFromTime: number;
  fadeStart: number;
  fadeDuration: number;
  /** The mixer's own clock. */
  mixerTime: number;
  /** Seconds the mixer advances at the next update: the previous frame's step (so frame f shows time f dt, as clipPlayer does). */
  advance: number;
  /** Counts updates, so a restored state is told from the live mixer's. */
  serial: number;
}

class ThreeMixerAdapter implements Choreographer {
  readonly state: ThreeMixerState;
  private readonly bones: Bone[];
  private readonly mixer: AnimationMixer;
  private readonly actions = new Map<string, AnimationAction>();
  private readonly events = new Map<string, ClipEventMessage[]>();
  private current: AnimationAction | null = null;
  private fading: AnimationAction | null = null;
  private currentEvents: readonly ClipEventMessage[] = [];
  private currentDuration = 0;
  private currentLoops = false;
  private seenSerial = 0;
  private readonly joints: Int16Array;

  constructor(private readonly params: ThreeMixerParams, private readonly bind: BindContext) {
    const { root, bones } = createThreeBones(bind.skeleton);
    this.bones = bones;
    this.mixer = new AnimationMixer(root);
    this.mixer.timeScale = params.speed;
    const list: number[] = [];
    for (let j = 0; j < bind.mask.length; j++) if (bind.mask[j] === 1) list.push(j);
    this.joints = Int16Array.from(list);
    this.state = {
      clip: '', time: 0, playing: false, failed: false,
      fadeFrom: '', fadeFromTime: 0, fadeStart: 0, fadeDuration: 0, mixerTime: 0, advance: 0, serial: 0,
    };
    if (params.clip !== undefined) this.play(params.clip, 0);
  }

  /** The action for a clip, converted and bound on first use (bind-time work), or null. */
  private action(name: string): AnimationAction | null {
    let a = this.actions.get(name);
    if (a) return a;
    const def = this.bind.clips.get(name);
    if (!def) return null;
    a = this.mixer.clipAction(toThreeClip(def, this.bind.skeleton));
    const loop = this.params.loop ?? def.loop;
    a.setLoop(loop ? LoopRepeat : LoopOnce, Infinity);
    a.clampWhenFinished = true;
    this.actions.set(name, a);
    const id = this.bind.id;
    this.events.set(name, clipEventMessages(name, def.events, id));
    return a;
  }

  private play(name: string, fadeIn: number): void {
    const s = this.state;
    const next = this.action(name);
    if (next === null) {
      s.failed = true;
      this.bind.report(diagnostic('choreographer/unknown-clip', [this.bind.id, 'play'], `no clip "${name}"`));
      return;
    }
    s.failed = false;
    const prev = this.current;
    this.fading?.stop();
    this.fading = null;
    s.fadeFrom = '';
    next.stop();
    // Starts when the next update has advanced the mixer: the clip shows its time 0 this frame.
    next.reset().startAt(this.mixer.time + s.advance * this.mixer.timeScale).play();
    if (prev !== null && prev !== next && fadeIn > 0 && s.playing) {
      prev.crossFadeTo(next, fadeIn, false);
      this.fading = prev;
      s.fadeFrom = s.clip;
      s.fadeFromTime = prev.time;
      s.fadeStart = this.mixer.time;
      s.fadeDuration = fadeIn;
    } else if (prev !== null && prev !== next) {
      prev.stop();
    }
    this.select(next, name);
    s.clip = name;
    s.time = 0;
    s.playing = true;
  }

  private select(a: AnimationAction, name: string): void {
    this.current = a;
    this.currentEvents = this.events.get(name) ?? [];
    this.currentDuration = a.getClip().duration;
    this.currentLoops = a.loop === LoopRepeat;
  }

  /** Puts the mixer back to the state's clips, times and fade (after a snapshot restore). */
  private rebuild(): void {
    const s = this.state, m = this.mixer;
    m.stopAllAction();
    this.current = null;
    this.fading = null;
    const cur = s.clip !== '' ? this.action(s.clip) : null;
    if (cur === null) return;
    this.select(cur, s.clip);
    cur.reset().play();
    cur.time = s.time;
    if (!s.playing) cur.paused = true;
    if (s.fadeFrom !== '') {
      const from = this.action(s.fadeFrom);
      if (from !== null) {
        from.reset().play();
        from.time = s.fadeFromTime;
        m.time = s.fadeStart; // the fade's weight ramp is scheduled on the mixer's clock
        from.crossFadeTo(cur, s.fadeDuration, false);
        this.fading = from;
      }
    }
    m.time = s.mixerTime;
  }

  update(frame: FrameContext, shadow: Pose): void {
    const s = this.state;
    if (s.serial !== this.seenSerial) this.rebuild();
    const cur = this.current;
    if (cur === null) {
      // Stopped (or never started): the shadow keeps its last pose, the mixer is not run.
      s.serial++;
      this.seenSerial = s.serial;
      return;
    }
    const before = cur.time;
    this.mixer.update(s.advance);
    s.advance = frame.dt;
    s.mixerTime = this.mixer.time;
    s.time = cur.time;
    if (s.playing && !this.currentLoops && cur.time >= this.currentDuration) s.playing = false; // a one-shot clip at its end
    if (this.currentEvents.length > 0) this.broadcastEvents(frame, before, cur.time);
    const fading = this.fading;
    if (fading !== null) {
      s.fadeFromTime = fading.time;
      if (this.mixer.time - s.fadeStart >= s.fadeDuration) {
        fading.stop();
        this.fading = null;
        s.fadeFrom = '';
      }
    }
    const bones = this.bones, t = shadow.t, r = shadow.r, joints = this.joints;
    for (let k = 0; k < joints.length; k++) {
      const j = joints[k], b = bones[j], q = b.quaternion, p = b.position;
      r[4 * j] = q.x; r[4 * j + 1] = q.y; r[4 * j + 2] = q.z; r[4 * j + 3] = q.w;
      t[3 * j] = p.x; t[3 * j + 1] = p.y; t[3 * j + 2] = p.z;
    }
    s.serial++;
    this.seenSerial = s.serial;
  }

  /** Broadcasts the clip events between two action times (across a loop's wrap). */
  private broadcastEvents(frame: FrameContext, from: number, to: number): void {
    const list = this.currentEvents, d = this.currentDuration;
    const wrapped = this.currentLoops && to < from;
    for (let i = 0; i < list.length; i++) {
      const t = list[i].data.time;
      const hit = wrapped ? t >= from || t < to : (t >= from && t < to) || (!this.currentLoops && to >= d && t === d && from < d);
      if (hit) frame.bus.broadcast(list[i]);
    }
  }

  receive(message: Message): void {
    if (message.type === 'play') {
      const d = (message.data ?? {}) as { clip?: unknown; fadeIn?: unknown };
      if (typeof d.clip !== 'string') {
        this.bind.report(diagnostic('choreographer/bad-message', [this.bind.id, 'play'], 'play needs a clip name'));
        return;
      }
      const fade = typeof d.fadeIn === 'number' && Number.isFinite(d.fadeIn) && d.fadeIn > 0 ? d.fadeIn : 0;
      this.play(d.clip, fade);
    } else if (message.type === 'stop') {
      this.mixer.stopAllAction();
      this.fading = null;
      this.current = null;
      const s = this.state;
      s.clip = ''; s.fadeFrom = ''; s.playing = false; s.time = 0;
    } else {
      this.bind.report(diagnostic('choreographer/unknown-message', [this.bind.id, message.type], `threeMixer does not understand "${message.type}"`));
    }
  }

  status(): string {
    if (this.state.failed) return 'failed';
    return this.state.playing ? 'playing' : 'idle';
  }
}

/** The three.js AnimationMixer adapter, registered as "threeMixer". Default joints: the full body. */
export const threeMixerType: ChoreographerType<ThreeMixerParams> = {
  type: 'threeMixer',
  kind: 'generator',
  paramsSchema: ThreeMixerParamsSchema,
  messages: ThreeMixerMessages,
  description: 'Plays clips with an unmodified three.js AnimationMixer on bones built from the skeleton.',
  defaultJoints: (skeleton) => namedMask(skeleton, 'fullBody'),
  create: (params, bind) => new ThreeMixerAdapter(params, bind),
};
