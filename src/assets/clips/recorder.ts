/**
 * Records a clip frame by frame. Each frame starts from the rest pose in a full-skeleton
 * scratch pose (`localT`, `localR`, float64); the author writes the joints it moves, then
 * {@link ClipRecorder.endFrame} stores the frame. {@link ClipRecorder.finish} keeps exactly
 * the joints that ever leave their rest (so a clip's `joints` are the joints it animates),
 * names them by their canonical bone names, and adds translations only when some joint
 * (the hips) moves: then every channel carries its value, the rest offset for the others.
 */
import type { ClipDef, ClipEvent, FootContact } from '../../core/clip/index.ts';
import type { ClipRig } from './rig.ts';

/** Metadata for {@link ClipRecorder.finish}. */
export interface ClipMeta {
  readonly loop: boolean;
  readonly events?: readonly ClipEvent[];
  readonly velocity?: readonly [number, number, number];
  readonly speed?: number;
  readonly turnRate?: number;
  readonly footContacts?: readonly FootContact[];
  /**
   * Joints the clip may not animate (a gesture's legs and hips): finishing throws when one
   * of them left its rest, so a leak is a loud programmer error.
   */
  readonly forbidden?: Uint8Array;
}

/** Below these, a joint counts as at rest (radians of rotation, metres of translation). */
const REST_ANGLE = 1e-3;
const REST_OFFSET = 1e-5;

/** See the module comment. Bind-time: allocates. */
export class ClipRecorder {
  /** The frame being written: local translations (3 per joint) and rotations (4 per joint). */
  readonly localT: Float64Array;
  readonly localR: Float64Array;
  readonly nFrames: number;
  private readonly allT: Float64Array;
  private readonly allR: Float64Array;
  private frame = -1;

  constructor(readonly rig: ClipRig, readonly name: string, readonly fps: number, nFrames: number) {
    if (!(nFrames >= 2)) throw new Error(`[clips] clip "${name}" needs at least 2 frames`);
    const n = rig.nJoints;
    this.nFrames = nFrames;
    this.localT = new Float64Array(3 * n);
    this.localR = new Float64Array(4 * n);
    this.allT = new Float64Array(3 * n * nFrames);
    this.allR = new Float64Array(4 * n * nFrames);
  }

  /** Frame k's time in seconds. */
  time(k: number): number {
    return k / this.fps;
  }

  /** The clip's duration in seconds. */
  get duration(): number {
    return (this.nFrames - 1) / this.fps;
  }

  /** Starts frame k: the scratch pose is reset to the rest pose. */
  beginFrame(k: number): void {
    this.frame = k;
    this.localT.set(this.rig.skeleton.restT);
    this.localR.set(this.rig.skeleton.restR);
  }

  /**
   * Puts the hips at `t` (metres) with rotation `r`, both in the character frame (the
   * model space of the rest pose, the floor at y = 0): the hips' local transform, less the
   * rest offset of any joints above the hips.
   */
  setHips(t: Float64Array, r: Float64Array): void {
    const j = this.rig.hips, base = this.rig.hipsBase;
    this.localT[3 * j] = t[0] - base[0]; this.localT[3 * j + 1] = t[1] - base[1]; this.localT[3 * j + 2] = t[2] - base[2];
    this.localR[4 * j] = r[0]; this.localR[4 * j + 1] = r[1]; this.localR[4 * j + 2] = r[2]; this.localR[4 * j + 3] = r[3];
  }

  /** Stores the scratch pose as the current frame, each rotation in the previous frame's hemisphere. */
  endFrame(): void {
    const k = this.frame;
    if (k < 0) throw new Error('[clips] endFrame without beginFrame');
    const n = this.rig.nJoints;
    this.allT.set(this.localT, 3 * n * k);
    const r = this.allR, o = 4 * n * k;
    for (let j = 0; j < n; j++) {
      const q = this.localR, i = 4 * j;
      const x = q[i], y = q[i + 1], z = q[i + 2], w = q[i + 3];
      const l = Math.sqrt(x * x + y * y + z * z + w * w);
      let s = 1 / l;
      if (k > 0) {
        const p = o - 4 * n + i;
        if (r[p] * x + r[p + 1] * y + r[p + 2] * z + r[p + 3] * w < 0) s = -s;
      } else if (w < 0) s = -s;
      r[o + i] = x * s; r[o + i + 1] = y * s; r[o + i + 2] = z * s; r[o + i + 3] = w * s;
    }
    this.frame = -1;
  }

  /** Builds the ClipDef from the recorded frames (see the module comment). */
  finish(meta: ClipMeta): ClipDef {
    const { skeleton } = this.rig;
    const n = this.rig.nJoints, nf = this.nFrames;
    const base = skeleton.restR;
    const rotates = new Uint8Array(n), moves = new Uint8Array(n);
    for (let k = 0; k < nf; k++) {
      for (let j = 0; j < n; j++) {
        const i = 4 * (n * k + j), b = 4 * j;
        const dot = Math.abs(this.allR[i] * base[b] + this.allR[i + 1] * base[b + 1] + this.allR[i + 2] * base[b + 2] + this.allR[i + 3] * base[b + 3]);
        if (2 * Math.acos(Math.min(1, dot)) > REST_ANGLE) rotates[j] = 1;
        const p = 3 * (n * k + j);
        for (let a = 0; a < 3; a++) if (Math.abs(this.allT[p + a] - skeleton.restT[3 * j + a]) > REST_OFFSET) moves[j] = 1;
      }
    }
    const boneOf = new Map<number, string>();
    for (const [b, j] of Object.entries(skeleton.humanoid)) if (j !== undefined) boneOf.set(j, b);
    const channels: number[] = [];
    let anyMoves = false;
    for (let j = 0; j < n; j++) {
      if (rotates[j] === 0 && moves[j] === 0) continue;
      if (meta.forbidden && meta.forbidden[j] === 1) {
        throw new Error(`[clips] clip "${this.name}" animates "${skeleton.jointNames[j]}", which it may not`);
      }
      channels.push(j);
      if (moves[j] === 1) anyMoves = true;
    }
    const nc = channels.length;
    const r = new Float32Array(nf * nc * 4);
    const t = anyMoves ? new Float32Array(nf * nc * 3) : undefined;
    for (let k = 0; k < nf; k++) {
      for (let c = 0; c < nc; c++) {
        const j = channels[c];
        r.set(this.allR.subarray(4 * (n * k + j), 4 * (n * k + j) + 4), 4 * (nc * k + c));
        if (t) t.set(this.allT.subarray(3 * (n * k + j), 3 * (n * k + j) + 3), 3 * (nc * k + c));
      }
    }
    const clip: ClipDef = {
      name: this.name, fps: this.fps, nFrames: nf,
      joints: channels.map((j) => boneOf.get(j) ?? skeleton.jointNames[j]),
      r, ...(t ? { t } : {}), loop: meta.loop,
      ...(meta.events ? { events: [...meta.events].sort((a, b) => a.time - b.time) } : {}),
      ...(meta.velocity ? { velocity: meta.velocity } : {}),
      ...(meta.speed !== undefined ? { speed: meta.speed } : {}),
      ...(meta.turnRate !== undefined ? { turnRate: meta.turnRate } : {}),
      ...(meta.footContacts ? { footContacts: meta.footContacts } : {}),
    };
    return clip;
  }
}

/**
 * Records a clip of `duration` seconds at `fps` (rounded to whole frames): `pose(rec, t, k)`
 * writes frame k at time t into `rec.localT` / `rec.localR`, starting from the rest pose.
 * Returns the recorder, ready to {@link ClipRecorder.finish}. Bind-time: allocates.
 */
export function recordClip(
  rig: ClipRig, name: string, fps: number, duration: number,
  pose: (rec: ClipRecorder, t: number, k: number) => void,
): ClipRecorder {
  const rec = new ClipRecorder(rig, name, fps, Math.max(2, Math.round(duration * fps) + 1));
  for (let k = 0; k < rec.nFrames; k++) {
    rec.beginFrame(k);
    pose(rec, rec.time(k), k);
    rec.endFrame();
  }
  return rec;
}
