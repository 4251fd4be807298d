/**
 * The gaze: a transformer that turns a chain from the spine to the eyes toward a world
 * target, on top of its input pose, with per-joint limits and shares and a delayed reaction.
 *
 * Angles. The target's yaw and pitch are measured in the character frame (model space: +Z
 * forward, +X left, Y up) from the head's input position. The total turn is shared out over
 * the body joints in chain order (each takes its share of what is left, clamped to its
 * limits, so what one joint cannot take goes on up the chain; a second pass, head first,
 * gives what is still left to joints with room); the eyes take what the body could not,
 * within their own limits. Joint j's cumulative turn is C_j = Ry(Y_j) * Rx(-P_j)
 * (Y_j, P_j: the sums of the yaw and pitch offsets of j and its chain ancestors; positive
 * pitch looks up), applied in model space on top of the input rotation. So the offset joint
 * j adds, in model space, is D_j = C_j * conj(C_parent): split D_j = swing * twist about the
 * model's up axis, the twist angle is the joint's yaw offset (about model up) and the swing
 * angle its pitch offset (about its side axis, the model X axis turned by the parents' yaw).
 * The limits bound exactly those two angles.
 *
 * Timing: the total yaw and pitch follow the desired ones by an exponential filter whose 90%
 * time is `reactionTime`. A target behind the character (|yaw| > behindDeg) keeps the side
 * the gaze was turning to and is clamped there, so it never flips as the target crosses
 * directly behind. `stop` eases back to zero offsets over the same reaction time.
 *
 * Messages: `gazeAt` { target: [x, y, z] world }, `stop` {}. Broadcast heard: IsRunning
 * { value }: the torso's (spine, chest, upperChest) limits shrink to runningTorsoScale of
 * themselves, easing there over the reaction time so the torso does not jump; the neck and
 * head take the rest. Status: 'idle' | 'tracking' | 'onTarget' (within 2 degrees of the
 * desired turn, which is clamped to the chain's reach).
 */
import type { BindContext, Choreographer, ChoreographerType, FrameContext, Message } from '../../core/coordinator/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import { qMultiply } from '../../core/math/index.ts';
import type { Pose } from '../../core/pose/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../core/skeleton/index.ts';
import { DEFAULT_GAZE_CHAIN, GAZE_MESSAGES, GazeParamsSchema, type GazeJoint, type GazeParams } from './gaze-params.ts';

const DEG = Math.PI / 180;
const LN10 = Math.log(10);
const ON_TARGET = 2 * DEG;
const IDLE = 0.5 * DEG;
const TORSO = ['spine', 'chest', 'upperChest'];
const EYES = ['leftEye', 'rightEye'];

/** Gaze status for the Actor layer. */
export type GazeStatus = 'idle' | 'tracking' | 'onTarget';

/** The gaze's plain-data state. Angles in radians. */
export interface GazeState {
  /** True between `gazeAt` and `stop`. */
  active: boolean;
  /** World target. */
  target: Float64Array;
  /** Current (filtered) total yaw and pitch. */
  yaw: number;
  pitch: number;
  /** Last desired (clamped) total yaw and pitch. */
  desiredYaw: number;
  desiredPitch: number;
  /** The side (+1 left, -1 right) kept while the target is behind. */
  side: number;
  running: boolean;
  /** Current scale of the torso's limits: eases toward runningTorsoScale (running) or 1 like the angles. */
  torsoScale: number;
  status: GazeStatus;
}

/** Resolves a joint or bone name on a skeleton; -1 when absent. */
function resolveJoint(skeleton: SkeletonDef, name: string): number {
  const j = skeleton.jointNames.indexOf(name);
  return j >= 0 ? j : ((skeleton.humanoid as Record<string, number | undefined>)[name] ?? -1);
}

function isBone(skeleton: SkeletonDef, j: number, bones: readonly string[]): boolean {
  const h = skeleton.humanoid as Record<string, number | undefined>;
  for (const b of bones) if (h[b] === j) return true;
  return false;
}

class Gaze implements Choreographer {
  readonly state: GazeState = {
    active: false, target: new Float64Array(3), yaw: 0, pitch: 0, desiredYaw: 0, desiredPitch: 0, side: 1, running: false, torsoScale: 1, status: 'idle',
  };
  /** Chain slots in skeleton order (parents first): joint, flags, share and limits (radians). */
  private readonly joints: Int16Array;
  private readonly isEye: Uint8Array;
  private readonly isTorso: Uint8Array;
  private readonly share: Float64Array;
  private readonly maxYaw: Float64Array;
  private readonly maxPitch: Float64Array;
  /** Slot of each skeleton joint in the chain, or -1. */
  private readonly slotOf: Int16Array;
  private readonly origin: number;
  /** Scratch: this frame's offsets per slot, cumulative angles per joint, input FK, quaternions. */
  private readonly slotYaw: Float64Array;
  private readonly slotPitch: Float64Array;
  private readonly cumYaw: Float64Array;
  private readonly cumPitch: Float64Array;
  private readonly worldT: Float64Array;
  private readonly worldR: Float64Array;
  private readonly q = new Float64Array(12);
  /** Scratch: [remaining yaw, remaining pitch, remaining share, total yaw reach, total pitch reach]. */
  private readonly acc = new Float64Array(5);

  constructor(private readonly params: GazeParams, private readonly skeleton: SkeletonDef, private readonly bind: BindContext) {
    const n = skeleton.parents.length;
    const found: { j: number; spec: GazeJoint }[] = [];
    for (const spec of params.chain) {
      const j = resolveJoint(skeleton, spec.joint);
      if (j >= 0 && bind.mask[j] === 1 && !found.some((f) => f.j === j)) found.push({ j, spec });
    }
    found.sort((a, b) => a.j - b.j);
    const k = found.length;
    this.joints = new Int16Array(k);
    this.isEye = new Uint8Array(k);
    this.isTorso = new Uint8Array(k);
    this.share = new Float64Array(k);
    this.maxYaw = new Float64Array(k);
    this.maxPitch = new Float64Array(k);
    this.slotOf = new Int16Array(n).fill(-1);
    let origin = -1;
    for (let s = 0; s < k; s++) {
      const { j, spec } = found[s];
      this.joints[s] = j;
      this.slotOf[j] = s;
      this.isEye[s] = isBone(skeleton, j, EYES) ? 1 : 0;
      this.isTorso[s] = isBone(skeleton, j, TORSO) ? 1 : 0;
      this.share[s] = this.isEye[s] === 1 ? 0 : spec.share;
      this.maxYaw[s] = spec.maxYawDeg * DEG;
      this.maxPitch[s] = spec.maxPitchDeg * DEG;
      if (this.isEye[s] === 0 || origin < 0) origin = j;
    }
    this.origin = origin;
    this.slotYaw = new Float64Array(k);
    this.slotPitch = new Float64Array(k);
    this.cumYaw = new Float64Array(n);
    this.cumPitch = new Float64Array(n);
    // Scratch (shared by the world's characters): written by FK at the start of each update.
    const fk = bind.shared('fk', () => ({ t: new Float64Array(3 * n), r: new Float64Array(4 * n) }));
    this.worldT = fk.t;
    this.worldR = fk.r;
    if (k === 0) {
      bind.report(diagnostic('choreographer/missing-joints', ['nodes', bind.id], `gaze "${bind.id}": none of its chain joints (${params.chain.map((c) => c.joint).join(', ')}) is on this skeleton and in its joints; it passes its input through.`));
    }
  }

  update(frame: FrameContext, shadow: Pose): void {
    if (this.joints.length === 0) return;
    const s = this.state;
    computeWorldTransforms(this.skeleton, shadow.t, shadow.r, this.worldT, this.worldR);
    // Exponential filter: 90% of a step in reactionTime.
    const a = 1 - Math.exp(-frame.dt * LN10 / this.params.reactionTime);
    s.torsoScale += ((s.running ? this.params.runningTorsoScale : 1) - s.torsoScale) * a;
    this.totalReach();
    this.desired(frame);
    s.yaw += (s.desiredYaw - s.yaw) * a;
    s.pitch += (s.desiredPitch - s.pitch) * a;
    this.distribute();
    this.apply(shadow);
    const dy = Math.abs(s.desiredYaw - s.yaw), dp = Math.abs(s.desiredPitch - s.pitch);
    if (!s.active) s.status = Math.abs(s.yaw) < IDLE && Math.abs(s.pitch) < IDLE ? 'idle' : 'tracking';
    else s.status = dy < ON_TARGET && dp < ON_TARGET ? 'onTarget' : 'tracking';
  }

  /** acc[3], acc[4] = the largest total yaw and pitch the chain can take (body + eyes). */
  private totalReach(): void {
    const scale = this.state.torsoScale;
    let yaw = 0, pitch = 0, eyeYaw = 0, eyePitch = 0;
    for (let s = 0; s < this.joints.length; s++) {
      if (this.isEye[s] === 1) {
        if (this.maxYaw[s] > eyeYaw) eyeYaw = this.maxYaw[s];
        if (this.maxPitch[s] > eyePitch) eyePitch = this.maxPitch[s];
      } else {
        const k = this.isTorso[s] === 1 ? scale : 1;
        yaw += this.maxYaw[s] * k;
        pitch += this.maxPitch[s] * k;
      }
    }
    this.acc[3] = yaw + eyeYaw;
    this.acc[4] = pitch + eyePitch;
  }

  /** The desired total yaw and pitch toward the target, with the behind-hysteresis, clamped. */
  private desired(frame: FrameContext): void {
    const s = this.state;
    if (!s.active) {
      s.desiredYaw = 0;
      s.desiredPitch = 0;
      return;
    }
    const root = frame.root, h = root.heading, c = Math.cos(h), sn = Math.sin(h);
    const wx = s.target[0] - root.position[0], wy = s.target[1] - root.position[1], wz = s.target[2] - root.position[2];
    // World to model: rotate by -heading about +Y.
    const o3 = 3 * this.origin;
    const dx = c * wx - sn * wz - this.worldT[o3], dy = wy - this.worldT[o3 + 1], dz = sn * wx + c * wz - this.worldT[o3 + 2];
    let yaw = Math.atan2(dx, dz);
    const pitch = Math.atan2(dy, Math.sqrt(dx * dx + dz * dz));
    const behind = Math.abs(yaw) > this.params.behindDeg * DEG;
    if (!behind) {
      if (Math.abs(yaw) > 1e-3) s.side = yaw > 0 ? 1 : -1;
    } else if ((yaw > 0 ? 1 : -1) !== s.side) {
      yaw += s.side * 2 * Math.PI;
    }
    const my = this.acc[3], mp = this.acc[4];
    s.desiredYaw = yaw > my ? my : yaw < -my ? -my : yaw;
    s.desiredPitch = pitch > mp ? mp : pitch < -mp ? -mp : pitch;
  }

  /** Shares the current total yaw and pitch out over the chain into slotYaw / slotPitch. */
  private distribute(): void {
    const acc = this.acc, scale = this.state.torsoScale;
    acc[0] = this.state.yaw;
    acc[1] = this.state.pitch;
    acc[2] = 0;
    for (let s = 0; s < this.joints.length; s++) acc[2] += this.share[s];
    for (let s = 0; s < this.joints.length; s++) {
      if (this.isEye[s] === 1) continue;
      const k = this.isTorso[s] === 1 ? scale : 1;
      const f = acc[2] > 0 ? this.share[s] / acc[2] : 0;
      const ly = this.maxYaw[s] * k, lp = this.maxPitch[s] * k;
      let y = acc[0] * f, p = acc[1] * f;
      y = y > ly ? ly : y < -ly ? -ly : y;
      p = p > lp ? lp : p < -lp ? -lp : p;
      this.slotYaw[s] = y;
      this.slotPitch[s] = p;
      acc[0] -= y;
      acc[1] -= p;
      acc[2] -= this.share[s];
    }
    // What joints at their limits could not take goes to body joints with room left, head first.
    for (let s = this.joints.length - 1; s >= 0; s--) {
      if (this.isEye[s] === 1) continue;
      const k = this.isTorso[s] === 1 ? scale : 1;
      const ly = this.maxYaw[s] * k, lp = this.maxPitch[s] * k;
      const y = this.slotYaw[s] + acc[0], p = this.slotPitch[s] + acc[1];
      const cy = y > ly ? ly : y < -ly ? -ly : y, cp = p > lp ? lp : p < -lp ? -lp : p;
      acc[0] -= cy - this.slotYaw[s];
      acc[1] -= cp - this.slotPitch[s];
      this.slotYaw[s] = cy;
      this.slotPitch[s] = cp;
    }
    for (let s = 0; s < this.joints.length; s++) {
      if (this.isEye[s] === 0) continue;
      const ly = this.maxYaw[s], lp = this.maxPitch[s];
      this.slotYaw[s] = acc[0] > ly ? ly : acc[0] < -ly ? -ly : acc[0];
      this.slotPitch[s] = acc[1] > lp ? lp : acc[1] < -lp ? -lp : acc[1];
    }
  }

  /** Writes each chain joint's local rotation: local' = conj(Win_p) * conj(C_p) * C_j * Win_p * local. */
  private apply(shadow: Pose): void {
    const parents = this.skeleton.parents, slotOf = this.slotOf, cy = this.cumYaw, cp = this.cumPitch;
    const q = this.q, wR = this.worldR, r = shadow.r;
    for (let j = 0; j < parents.length; j++) {
      const p = parents[j], s = slotOf[j];
      cy[j] = (p >= 0 ? cy[p] : 0) + (s >= 0 ? this.slotYaw[s] : 0);
      cp[j] = (p >= 0 ? cp[p] : 0) + (s >= 0 ? this.slotPitch[s] : 0);
      if (s < 0) continue;
      writeTurn(q, 0, cy, cp, j); // C_j
      if (p >= 0) {
        writeTurn(q, 4, cy, cp, p);
        q[4] = -q[4]; q[5] = -q[5]; q[6] = -q[6]; // conj(C_p)
        qMultiply(q, 0, q, 4, q, 0);
        const p4 = 4 * p;
        q[4] = -wR[p4]; q[5] = -wR[p4 + 1]; q[6] = -wR[p4 + 2]; q[7] = wR[p4 + 3];
        qMultiply(q, 8, q, 4, q, 0); // conj(Win_p) * D
        qMultiply(q, 0, q, 8, wR, p4); // ... * Win_p
      }
      qMultiply(q, 0, q, 0, r, 4 * j);
      const inv = 1 / Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      const j4 = 4 * j;
      r[j4] = q[0] * inv; r[j4 + 1] = q[1] * inv; r[j4 + 2] = q[2] * inv; r[j4 + 3] = q[3] * inv;
    }
  }

  receive(message: Message): void {
    const s = this.state;
    if (message.type === 'gazeAt') {
      const d = message.data as { target?: unknown } | undefined;
      const t = d?.target;
      if (!Array.isArray(t) || t.length !== 3 || !isFiniteNumber(t[0]) || !isFiniteNumber(t[1]) || !isFiniteNumber(t[2])) {
        this.bind.report(diagnostic('choreographer/bad-message', ['nodes', this.bind.id, 'messages', 'gazeAt', 'target'], `gaze "${this.bind.id}": a gazeAt target must be three finite numbers; ignored.`));
        return;
      }
      s.target[0] = t[0]; s.target[1] = t[1]; s.target[2] = t[2];
      s.active = true;
      s.status = 'tracking';
    } else if (message.type === 'stop') {
      s.active = false;
    }
  }

  onBroadcast(message: Message): void {
    if (message.type !== 'IsRunning') return;
    const v = (message.data as { value?: unknown } | undefined)?.value;
    if (typeof v === 'boolean') this.state.running = v;
  }

  status(): GazeStatus {
    return this.state.status;
  }
}

function isFiniteNumber(x: unknown): x is number {
  return typeof x === 'number' && Number.isFinite(x);
}

/** out = Ry(yaw[j]) * Rx(-pitch[j]): joint j's cumulative turn. Allocates: no. */
function writeTurn(out: Float64Array, o: number, yaw: Float64Array, pitch: Float64Array, j: number): void {
  const hy = yaw[j] / 2, hp = -pitch[j] / 2;
  const cy = Math.cos(hy), sy = Math.sin(hy), c = Math.cos(hp), sp = Math.sin(hp);
  out[o] = cy * sp; out[o + 1] = sy * c; out[o + 2] = -sy * sp; out[o + 3] = cy * c;
}

/** The gaze type, registered as "gaze". Default joints: spine, chest, upperChest, neck, head and the eyes the skeleton has. */
export const gazeType: ChoreographerType<GazeParams> = {
  type: 'gaze',
  kind: 'transformer',
  paramsSchema: GazeParamsSchema,
  description: 'Turns a spine-to-eyes chain toward a target with per-joint limits and a delayed reaction.',
  messages: GAZE_MESSAGES,
  defaultJoints: (skeleton) => {
    const mask = new Uint8Array(skeleton.parents.length);
    for (const spec of DEFAULT_GAZE_CHAIN) {
      const j = resolveJoint(skeleton, spec.joint);
      if (j >= 0) mask[j] = 1;
    }
    return mask;
  },
  create: (params, bind) => new Gaze(params, bind.skeleton, bind),
};
