/**
 * The face choreographer (paper 4.4): a generator on the face joints (jaw, eyes; it may run
 * with none and drive only morph weights) that blinks at natural intervals, shows named
 * expressions from morph targets (RobotExpressive's Angry / Surprised / Sad, VRM's
 * happy / angry / sad / relaxed / surprised when the app lists them as morph targets) and
 * moves the jaw or a mouth morph at syllable rate while the character speaks.
 *
 * Blinks: intervals drawn from frame.rng in [blinkMin, blinkMax] seconds, each blink
 * `blinkTime` long (closing faster than opening), now and then (`doubleBlinkChance`) a
 * second one right after. They drive every morph whose name holds "blink" (Blink,
 * EyeBlink_L, blinkLeft, ...) or EyesClosed. Eyes joints, when present, make small saccades
 * (`saccadeDeg`, 0 turns them off). Speaking opens and closes the jaw (rotation about its
 * +X by up to `jawOpenDeg`) or mouth morphs (aa, A, mouthOpen, jawOpen) at `syllableRate`,
 * each syllable with its own opening, and closes smoothly at the end.
 *
 * A character with no face rig (no jaw, no eye joints, no blink, mouth or expression morphs)
 * reports choreographer/no-face-rig once at bind time, writes nothing, status 'unsupported'.
 *
 * Messages: `expression` { name, weight? in [0, 1] (default 1), fadeTime? } (one expression
 * at a time: the others fade out; weight 0 clears), `speak` { duration } or { text } (seconds
 * from its length), `stopSpeaking` {}. Broadcasts {type:'speakEnded'}. Status: 'idle',
 * 'speaking', 'unsupported'.
 */
import type { BindContext, Choreographer, ChoreographerType, FrameContext, Message } from '../../core/coordinator/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import { qMultiply } from '../../core/math/index.ts';
import type { Pose } from '../../core/pose/index.ts';
import { maskFromList } from '../../core/skeleton/index.ts';
import { z } from '../../core/zod.ts';
import { findFaceRig, normalizeFaceName, type FaceRig } from './face-rig.ts';

const DEG = Math.PI / 180;

/** Parameters of a face node. */
export const FaceParamsSchema = z.strictObject({
  blinkMin: z.number().finite().min(0.5).max(30).default(2),
  blinkMax: z.number().finite().min(0.5).max(30).default(6),
  blinkTime: z.number().finite().min(0.05).max(1).default(0.15),
  doubleBlinkChance: z.number().finite().min(0).max(1).default(0.15),
  /** The pause between the two blinks of a double blink, seconds. */
  doubleBlinkGap: z.number().finite().min(0).max(1).default(0.08),
  syllableRate: z.number().finite().min(0.5).max(12).default(4.5),
  jawOpenDeg: z.number().finite().min(0).max(45).default(14),
  /** The mouth morph's weight at a full syllable. */
  mouthWeight: z.number().finite().min(0).max(1).default(0.8),
  secondsPerCharacter: z.number().finite().min(0).max(1).default(0.07),
  expressionFade: z.number().finite().min(0).max(5).default(0.3),
  saccadeDeg: z.number().finite().min(0).max(20).default(3),
}).refine((p) => p.blinkMax >= p.blinkMin, { message: 'blinkMax must be at least blinkMin' });
/** Parsed face parameters. */
export type FaceParams = z.infer<typeof FaceParamsSchema>;

/** Data of the `expression`, `speak` and `stopSpeaking` messages. */
export const FaceExpressionSchema = z.strictObject({
  name: z.string().min(1).max(128),
  weight: z.number().finite().min(0).max(1).optional(),
  fadeTime: z.number().finite().min(0).max(10).optional(),
});
export const FaceSpeakSchema = z.union([
  z.strictObject({ duration: z.number().finite().min(0).max(600) }),
  z.strictObject({ text: z.string().max(100_000) }),
]);

/** Indices into FaceState.num. */
export const F_NEXT_BLINK = 0; // seconds to the next blink
export const F_BLINK_T = 1; // seconds into the current blink, -1 when none
export const F_DOUBLE = 2; // 1 while the blink is the second of a double
export const F_SPEAK_LEFT = 3; // seconds of speech left
export const F_SPEAK_T = 4; // seconds into speaking
export const F_MOUTH = 5; // mouth opening in [0, 1]
export const F_SYLLABLE = 6; // index of the current syllable
export const F_SYLLABLE_AMP = 7; // its opening
export const F_SACCADE_NEXT = 8;
export const F_EYE = 9; // 4: eye yaw, pitch (now), yaw, pitch (target), radians
export const F_STARTED = 13;
export const F_BLINK = 14; // the blink's closure this frame in [0, 1]
const F_COUNT = 15;

/** The face's plain-data state. */
export interface FaceState {
  speaking: boolean;
  /** Blinks begun so far. */
  blinks: number;
  num: Float64Array;
  /** Per morph target: expression weight now, its target and its fade rate (per second). */
  exprWeight: Float32Array;
  exprTarget: Float32Array;
  exprRate: Float32Array;
}

class Face implements Choreographer {
  readonly state: FaceState;
  private readonly rig: FaceRig;
  private readonly supported: boolean;
  private readonly isBlink: Uint8Array;
  private readonly isMouth: Uint8Array;
  private readonly q = new Float64Array(4);
  private readonly ended: Message;

  constructor(private readonly params: FaceParams, private readonly bind: BindContext) {
    this.rig = findFaceRig(bind.skeleton, bind.mask, bind.morphTargets);
    this.supported = this.rig.any;
    const m = bind.morphTargets.length;
    this.isBlink = new Uint8Array(m);
    this.isMouth = new Uint8Array(m);
    for (const i of this.rig.blink) this.isBlink[i] = 1;
    for (const i of this.rig.mouth) this.isMouth[i] = 1;
    this.ended = { type: 'speakEnded', data: { choreographer: bind.id } };
    const num = new Float64Array(F_COUNT);
    num[F_BLINK_T] = -1;
    this.state = { speaking: false, blinks: 0, num, exprWeight: new Float32Array(m), exprTarget: new Float32Array(m), exprRate: new Float32Array(m) };
    if (!this.supported) {
      bind.report(diagnostic('choreographer/no-face-rig', [bind.id], `The face "${bind.id}" found no jaw, no eye joints and no blink, mouth or expression morph targets; it does nothing.`));
    }
  }

  update(frame: FrameContext, shadow: Pose): void {
    if (!this.supported) return;
    const s = this.state, n = s.num, p = this.params, dt = frame.dt;
    if (n[F_STARTED] === 0) {
      n[F_STARTED] = 1;
      n[F_NEXT_BLINK] = p.blinkMin + frame.rng.next() * (p.blinkMax - p.blinkMin);
      n[F_SACCADE_NEXT] = 0.6 + 1.9 * frame.rng.next();
    }
    // blinking
    n[F_BLINK] = 0;
    if (n[F_BLINK_T] >= 0) {
      n[F_BLINK_T] += dt;
      if (n[F_BLINK_T] >= p.blinkTime) {
        n[F_BLINK_T] = -1;
        if (n[F_DOUBLE] === 0 && frame.rng.next() < p.doubleBlinkChance) {
          n[F_DOUBLE] = 1;
          n[F_NEXT_BLINK] = p.doubleBlinkGap;
        } else {
          n[F_DOUBLE] = 0;
          n[F_NEXT_BLINK] = p.blinkMin + frame.rng.next() * (p.blinkMax - p.blinkMin);
        }
      } else {
        // close in 40% of the blink, open in the rest
        const u = n[F_BLINK_T] / p.blinkTime;
        const k = u < 0.4 ? u / 0.4 : 1 - (u - 0.4) / 0.6;
        n[F_BLINK] = k * k * (3 - 2 * k);
      }
    } else {
      n[F_NEXT_BLINK] -= dt;
      if (n[F_NEXT_BLINK] <= 0) { n[F_BLINK_T] = 0; s.blinks++; }
    }
    this.speech(frame);
    this.expressions(frame);
    this.writeMorphs();
    this.writeJoints(frame, shadow);
  }

  /** The mouth opening: syllables while speaking, then a smooth close. */
  private speech(frame: FrameContext): void {
    const s = this.state, n = s.num, p = this.params, dt = frame.dt;
    if (s.speaking) {
      n[F_SPEAK_T] += dt;
      n[F_SPEAK_LEFT] -= dt;
      const phase = n[F_SPEAK_T] * p.syllableRate;
      const syllable = Math.floor(phase);
      if (syllable !== n[F_SYLLABLE]) { n[F_SYLLABLE] = syllable; n[F_SYLLABLE_AMP] = 0.55 + 0.45 * frame.rng.next(); }
      const open = n[F_SYLLABLE_AMP] * 0.5 * (1 - Math.cos(2 * Math.PI * phase));
      // never jump: follow the syllable at a bounded rate (a mouth opens in about 0.1 s)
      const step = 10 * dt;
      n[F_MOUTH] += open - n[F_MOUTH] > step ? step : open - n[F_MOUTH] < -step ? -step : open - n[F_MOUTH];
      if (n[F_SPEAK_LEFT] <= 0) {
        s.speaking = false;
        frame.bus.broadcast(this.ended);
      }
    } else if (n[F_MOUTH] > 0) {
      n[F_MOUTH] = n[F_MOUTH] - 8 * dt > 0 ? n[F_MOUTH] - 8 * dt : 0;
    }
  }

  /** Fades every expression weight toward its target. */
  private expressions(frame: FrameContext): void {
    const dt = frame.dt, s = this.state, w = s.exprWeight, target = s.exprTarget, rate = s.exprRate;
    for (let i = 0; i < w.length; i++) {
      if (rate[i] <= 0) continue;
      const d = target[i] - w[i], step = rate[i] * dt;
      if (d > step) w[i] += step;
      else if (d < -step) w[i] -= step;
      else { w[i] = target[i]; rate[i] = 0; }
    }
  }

  private writeMorphs(): void {
    const out = this.bind.morphWeights, w = this.state.exprWeight, blink = this.state.num[F_BLINK];
    const mouth = this.state.num[F_MOUTH] * this.params.mouthWeight;
    for (let i = 0; i < out.length; i++) {
      let v = w[i];
      if (this.isBlink[i] === 1 && blink > v) v = blink;
      if (this.isMouth[i] === 1 && mouth > v) v = mouth;
      out[i] = v;
    }
  }

  /** The jaw's opening and the eyes' saccades on top of their rest rotations. */
  private writeJoints(frame: FrameContext, shadow: Pose): void {
    const rig = this.rig, sk = this.bind.skeleton, n = this.state.num, q = this.q, p = this.params;
    if (rig.jaw >= 0) {
      const a = n[F_MOUTH] * p.jawOpenDeg * DEG * 0.5;
      q[0] = Math.sin(a); q[1] = 0; q[2] = 0; q[3] = Math.cos(a);
      this.writeJoint(shadow, rig.jaw, sk.restR);
    }
    if (rig.leftEye < 0 && rig.rightEye < 0) return;
    n[F_SACCADE_NEXT] -= frame.dt;
    if (n[F_SACCADE_NEXT] <= 0) {
      n[F_SACCADE_NEXT] = 0.6 + 1.9 * frame.rng.next();
      n[F_EYE + 2] = (2 * frame.rng.next() - 1) * p.saccadeDeg * DEG;
      n[F_EYE + 3] = (2 * frame.rng.next() - 1) * 0.6 * p.saccadeDeg * DEG;
    }
    // a saccade takes a few frames (about 40 ms to settle), not one
    const k = frame.dt / 0.02 > 1 ? 1 : frame.dt / 0.02;
    n[F_EYE] += (n[F_EYE + 2] - n[F_EYE]) * k * 0.5;
    n[F_EYE + 1] += (n[F_EYE + 3] - n[F_EYE + 1]) * k * 0.5;
    // yaw about +Y, then pitch about +X (positive looks down)
    const cy = Math.cos(n[F_EYE] / 2), sy = Math.sin(n[F_EYE] / 2), cp = Math.cos(n[F_EYE + 1] / 2), sp = Math.sin(n[F_EYE + 1] / 2);
    q[0] = cy * sp; q[1] = sy * cp; q[2] = -sy * sp; q[3] = cy * cp;
    if (rig.leftEye >= 0) this.writeJoint(shadow, rig.leftEye, sk.restR);
    if (rig.rightEye >= 0) this.writeJoint(shadow, rig.rightEye, sk.restR);
  }

  /** Joint j = its rest translation, rest rotation * q. */
  private writeJoint(shadow: Pose, j: number, restR: Float32Array): void {
    const t = this.bind.skeleton.restT, j3 = 3 * j;
    shadow.t[j3] = t[j3]; shadow.t[j3 + 1] = t[j3 + 1]; shadow.t[j3 + 2] = t[j3 + 2];
    qMultiply(shadow.r, 4 * j, restR, 4 * j, this.q, 0);
  }

  receive(message: Message): void {
    if (!this.supported) return;
    const s = this.state;
    const d = (message.data ?? {}) as { name?: unknown; weight?: unknown; fadeTime?: unknown; duration?: unknown; text?: unknown };
    if (message.type === 'expression') {
      if (typeof d.name !== 'string') return;
      const key = normalizeFaceName(d.name);
      const index = this.rig.normalized.indexOf(key);
      if (index < 0 || key === '') {
        this.bind.report(diagnostic('choreographer/bad-message', [this.bind.id, 'expression', 'name'], `The face "${this.bind.id}" has no morph target "${d.name}"; it has ${this.bind.morphTargets.join(', ') || 'none'}. Ignored.`));
        return;
      }
      const weight = typeof d.weight === 'number' && d.weight >= 0 && d.weight <= 1 ? d.weight : 1;
      const fade = typeof d.fadeTime === 'number' && Number.isFinite(d.fadeTime) && d.fadeTime >= 0 ? d.fadeTime : this.params.expressionFade;
      const w = s.exprWeight, target = s.exprTarget, rate = s.exprRate;
      for (let i = 0; i < w.length; i++) {
        const goal = i === index ? weight : 0;
        if (goal === w[i] && rate[i] === 0) continue;
        target[i] = goal;
        rate[i] = Math.abs(goal - w[i]) / (fade > 1e-3 ? fade : 1e-3);
        if (rate[i] === 0) rate[i] = 1;
      }
    } else if (message.type === 'speak') {
      let duration = NaN;
      if (typeof d.duration === 'number') duration = d.duration;
      else if (typeof d.text === 'string') duration = d.text.length * this.params.secondsPerCharacter;
      if (!Number.isFinite(duration) || duration <= 0) return;
      const n = s.num;
      if (!s.speaking) { n[F_SPEAK_T] = 0; n[F_SYLLABLE] = -1; }
      n[F_SPEAK_LEFT] = duration;
      s.speaking = true;
    } else if (message.type === 'stopSpeaking') {
      s.num[F_SPEAK_LEFT] = 0;
    }
  }

  status(): string {
    if (!this.supported) return 'unsupported';
    return this.state.speaking ? 'speaking' : 'idle';
  }
}

/** The face type, registered as "face". Default joints: jaw, leftEye and rightEye, whichever exist. */
export const faceType: ChoreographerType<FaceParams> = {
  type: 'face',
  kind: 'generator',
  paramsSchema: FaceParamsSchema,
  description: 'Blinks, shows expressions from morph targets and moves the jaw or mouth while speaking.',
  defaultJoints: (skeleton) => maskFromList(skeleton, ['jaw', 'leftEye', 'rightEye'].filter((b) => skeleton.humanoid[b as 'jaw'] !== undefined)).mask,
  create: (params, bind) => new Face(params, bind),
  messages: { expression: FaceExpressionSchema, speak: FaceSpeakSchema, stopSpeaking: z.strictObject({}) },
};
