/**
 * The reach: a transformer that moves one arm's hand to a world target by cyclic coordinate
 * descent (CCD) from the shoulder to the hand, after the paper (ADAPT 4.4): up to
 * maxIterations sweeps a frame, stopping early within tolerance; after each joint's step the
 * joint is clamped to its limits (reach-limits.ts). Relaxation: each frame first pulls every
 * joint `relaxation` of the way toward a comfortable pose (arm down, a little forward and
 * out, elbow bent 20 degrees); if half the iterations do not reach the target from there,
 * the rest start again from last frame's output without it, so it never prevents reaching.
 * Damping: per frame, each joint turns at most maxJointSpeedDeg * dt away from last frame's
 * output, so the arm moves smoothly from wherever its input pose had it.
 *
 * The end effector is the hand joint's position (the wrist). For a target beyond the
 * stretched arm the CCD ends with the arm straight and pointing at it. The CCD starts each
 * frame from last frame's output; the first frame of a reach starts from the input pose
 * (clamped to the limits: an input far outside them shows a jump on that frame).
 * `stop` holds the arm's pose (relative to its parent) and fades it out to the input over
 * fadeTime; the limits bound the reach's own solution, not that fade.
 *
 * Messages: `reachFor` { target: [x, y, z] world }, `stop` {}. Status: 'idle' | 'reaching' |
 * 'reached' (hand within tolerance) | 'outOfRange' (beyond the arm, pointed at; or the limits
 * keep the hand away and the arm has settled) | 'releasing'.
 */
import type { BindContext, Choreographer, ChoreographerType, FrameContext, Message } from '../../core/coordinator/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import { qMultiply, qRotateVec3 } from '../../core/math/index.ts';
import type { Pose } from '../../core/pose/index.ts';
import { computeWorldTransforms, maskFromList, type SkeletonDef } from '../../core/skeleton/index.ts';
import { BALL, clampJoint, createArmChain, fromTo, slerpBy, type ArmChain } from './reach-limits.ts';
import { REACH_MESSAGES, ReachParamsSchema, type ReachParams } from './reach-params.ts';

const DEG = Math.PI / 180;
/** A target further than this fraction of the arm's length from the upper arm counts as out of range. */
const STRETCH = 0.999;
/** Cosine of the angle (2 degrees) within which the arm counts as pointing at an out-of-range target. */
const POINTED = Math.cos(2 * DEG);
/** Frames without visible motion after which an unreached target counts as out of range. */
const SETTLE_FRAMES = 10;
const SETTLE_RAD = 0.02 * DEG;

/** Reach status for the Actor layer. */
export type ReachStatus = 'idle' | 'reaching' | 'reached' | 'outOfRange' | 'releasing';

/** The reach's plain-data state. */
export interface ReachState {
  /** True between `reachFor` and `stop`. */
  active: boolean;
  /** True while `stop` fades the effect out. */
  releasing: boolean;
  /** Set by `reachFor`: the next frame starts from what is shown now. */
  restart: boolean;
  /** World target. */
  target: Float64Array;
  /** Last frame's output rotation per joint, relative to rest (4 per joint; shoulder, upper arm, elbow). */
  q: Float64Array;
  /** Effect weight: 1 while reaching, down to 0 while releasing. */
  weight: number;
  settledFrames: number;
  /** Distance from the hand to the target after the last frame, metres. */
  error: number;
  status: ReachStatus;
}

/** Sweeps before the stall test may end a frame's CCD early. */
const STALL_MIN_SWEEPS = 16;
/** A sweep that brings the hand less than this much closer (metres) counts as a stall. */
const STALL_EPSILON = 2e-6;

class Reach implements Choreographer {
  readonly state: ReachState = {
    active: false, releasing: false, restart: false, target: new Float64Array(3), q: new Float64Array(12),
    weight: 0, settledFrames: 0, error: 0, status: 'idle',
  };
  private readonly chain: ArmChain | null;
  private readonly n: number;
  /** Scratch: input FK, the working rotations, the chain's FK and small vectors/quaternions. */
  private readonly worldT: Float64Array;
  private readonly worldR: Float64Array;
  private readonly work = new Float64Array(12);
  private readonly input = new Float64Array(12);
  /** pos: joints then effector (3 each); frame: parent * rest per joint; rot: model rotation per joint. */
  private readonly pos = new Float64Array(12);
  private readonly frameR = new Float64Array(12);
  private readonly rot = new Float64Array(12);
  /** base (position 0..2, rotation 3..6), model-space target (7..9), unused (10..12), hand-target distance (13), vectors (14..23). */
  private readonly v = new Float64Array(24);
  private readonly q = new Float64Array(16);
  /** Scalars kept in an array so that none crosses a call: [relaxation or weight, slerp fraction, angle]. */
  private readonly t = new Float64Array(3);

  constructor(private readonly params: ReachParams, private readonly skeleton: SkeletonDef, private readonly bind: BindContext) {
    let chain = createArmChain(skeleton, params.side, params.limits);
    if (!Array.isArray(chain)) {
      // A left reach needs its node to list the left arm's joints (the default joints are the right arm's).
      const outside = Array.from(chain.joints).filter((j) => bind.mask[j] !== 1);
      if (outside.length > 0) chain = outside.map((j) => `${skeleton.jointNames[j]} (on the skeleton but not in the node's joints)`);
    }
    if (Array.isArray(chain)) {
      bind.report(diagnostic('choreographer/missing-joints', ['nodes', bind.id], `reach "${bind.id}" (${params.side} arm) is missing ${chain.join(', ')}; it passes its input through.`));
      this.chain = null;
      this.n = 0;
    } else {
      this.chain = chain;
      this.n = chain.joints.length;
    }
    this.worldT = new Float64Array(3 * skeleton.parents.length);
    this.worldR = new Float64Array(4 * skeleton.parents.length);
  }

  update(frame: FrameContext, shadow: Pose): void {
    const chain = this.chain, s = this.state;
    if (chain === null || (!s.active && !s.releasing)) return;
    computeWorldTransforms(this.skeleton, shadow.t, shadow.r, this.worldT, this.worldR);
    this.readInput(chain, shadow);
    const v = this.v;
    if (chain.base >= 0) {
      const b3 = 3 * chain.base, b4 = 4 * chain.base;
      v[0] = this.worldT[b3]; v[1] = this.worldT[b3 + 1]; v[2] = this.worldT[b3 + 2];
      v[3] = this.worldR[b4]; v[4] = this.worldR[b4 + 1]; v[5] = this.worldR[b4 + 2]; v[6] = this.worldR[b4 + 3];
    } else {
      v[0] = 0; v[1] = 0; v[2] = 0; v[3] = 0; v[4] = 0; v[5] = 0; v[6] = 1;
    }
    if (s.restart) this.begin(chain);
    if (s.releasing) {
      s.weight -= frame.dt / this.params.fadeTime;
      if (s.weight <= 0) {
        s.weight = 0;
        s.releasing = false;
        s.status = 'idle';
        return;
      }
      s.status = 'releasing';
      this.write(chain, shadow);
      return;
    }
    // World target to model space: rotate by -heading about +Y.
    const root = frame.root, h = root.heading, c = Math.cos(h), sn = Math.sin(h);
    const wx = s.target[0] - root.position[0], wz = s.target[2] - root.position[2];
    v[7] = c * wx - sn * wz; v[8] = s.target[1] - root.position[1]; v[9] = sn * wx + c * wz;
    this.work.set(s.q);
    this.solve(chain, shadow);
    this.damp(chain, frame);
    this.fk(chain, shadow, s.q);
    this.targetError();
    this.updateStatus(chain);
    this.write(chain, shadow);
  }

  /** The input pose's rotations of the chain, relative to rest, into `input`. */
  private readInput(chain: ArmChain, shadow: Pose): void {
    const q = this.q, r = shadow.r;
    for (let i = 0; i < this.n; i++) {
      const j4 = 4 * chain.joints[i], i4 = 4 * i;
      q[0] = -chain.rest[i4]; q[1] = -chain.rest[i4 + 1]; q[2] = -chain.rest[i4 + 2]; q[3] = chain.rest[i4 + 3];
      qMultiply(this.input, i4, q, 0, r, j4);
    }
  }

  /** A new reach starts from what is shown: the input, or the fading pose when releasing. */
  private begin(chain: ArmChain): void {
    const s = this.state;
    s.restart = false;
    this.t[0] = s.weight;
    for (let i = 0; i < this.n; i++) {
      if (s.releasing) slerpBy(s.q, 4 * i, this.input, 4 * i, s.q, 4 * i, this.t, 0);
      else { s.q[4 * i] = this.input[4 * i]; s.q[4 * i + 1] = this.input[4 * i + 1]; s.q[4 * i + 2] = this.input[4 * i + 2]; s.q[4 * i + 3] = this.input[4 * i + 3]; }
      clampJoint(chain, s.q, 4 * i, i, this.q);
    }
    s.releasing = false;
    s.weight = 1;
    s.settledFrames = 0;
    s.status = 'reaching';
  }

  /** Forward kinematics of the chain with rotations `q`: pos, frameR, rot. */
  private fk(chain: ArmChain, shadow: Pose, q: Float64Array): void {
    const v = this.v, pos = this.pos, fr = this.frameR, rot = this.rot, t = shadow.t;
    // The running transform starts at the base: position v[0..2], rotation v[3..6].
    v[14] = v[0]; v[15] = v[1]; v[16] = v[2];
    v[17] = v[3]; v[18] = v[4]; v[19] = v[5]; v[20] = v[6];
    for (let i = 0; i <= this.n; i++) {
      const j3 = 3 * (i < this.n ? chain.joints[i] : chain.effector), i3 = 3 * i;
      v[21] = t[j3]; v[22] = t[j3 + 1]; v[23] = t[j3 + 2];
      qRotateVec3(pos, i3, v, 17, v, 21);
      pos[i3] += v[14]; pos[i3 + 1] += v[15]; pos[i3 + 2] += v[16];
      if (i === this.n) break;
      qMultiply(fr, 4 * i, v, 17, chain.rest, 4 * i);
      qMultiply(rot, 4 * i, fr, 4 * i, q, 4 * i);
      v[14] = pos[i3]; v[15] = pos[i3 + 1]; v[16] = pos[i3 + 2];
      v[17] = rot[4 * i]; v[18] = rot[4 * i + 1]; v[19] = rot[4 * i + 2]; v[20] = rot[4 * i + 3];
    }
  }

  /** v[13] = the distance from the effector (pos, after fk) to the model-space target v[7..9]. */
  private targetError(): void {
    const v = this.v, pos = this.pos, e3 = 3 * this.n;
    const ex = pos[e3] - v[7], ey = pos[e3 + 1] - v[8], ez = pos[e3 + 2] - v[9];
    v[13] = Math.sqrt(ex * ex + ey * ey + ez * ez);
  }

  /**
   * CCD on `work`: sweeps from the elbow to the shoulder until within tolerance. The first
   * sweep is preceded by the relaxation step; if the first half of the iterations does not
   * reach the target from there, the second half starts again from last frame's output
   * without it, so relaxation never keeps a reachable target from being reached.
   */
  private solve(chain: ArmChain, shadow: Pose): void {
    const work = this.work, q = this.q, relax = this.params.relaxation, max = this.params.maxIterations;
    this.t[0] = relax;
    if (relax > 0) {
      for (let i = 0; i < this.n; i++) {
        slerpBy(work, 4 * i, work, 4 * i, chain.comfort, 4 * i, this.t, 0);
        clampJoint(chain, work, 4 * i, i, q);
      }
      const half = max > 1 ? max >> 1 : max;
      if (this.sweeps(chain, shadow, half) || half === max) return;
      work.set(this.state.q);
      this.sweeps(chain, shadow, max - half);
      return;
    }
    this.sweeps(chain, shadow, max);
  }

  /** Up to `count` CCD sweeps on `work`; true when it ends within tolerance. */
  private sweeps(chain: ArmChain, shadow: Pose, count: number): boolean {
    const v = this.v, pos = this.pos, work = this.work, q = this.q, e3 = 3 * this.n, tol = this.params.tolerance;
    let last = Infinity;
    for (let it = 0; it < count; it++) {
      this.fk(chain, shadow, work);
      this.targetError();
      if (v[13] <= tol) return true;
      // Stalled (a target out of range, or one the limits keep away): more sweeps would not
      // bring the hand closer, so stop rather than spend the rest of the iterations.
      if (it >= STALL_MIN_SWEEPS && last - v[13] < STALL_EPSILON) return false;
      last = v[13];
      for (let i = this.n - 1; i >= 0; i--) {
        this.fk(chain, shadow, work);
        this.targetError();
        const i3 = 3 * i;
        // joint -> effector and joint -> target, model space, in v[14..16] and v[17..19]
        v[14] = pos[e3] - pos[i3]; v[15] = pos[e3 + 1] - pos[i3 + 1]; v[16] = pos[e3 + 2] - pos[i3 + 2];
        v[17] = v[7] - pos[i3]; v[18] = v[8] - pos[i3 + 1]; v[19] = v[9] - pos[i3 + 2];
        if (chain.kind[i] === BALL) this.stepBall(chain, i);
        else this.stepHinge(chain, i);
        clampJoint(chain, work, 4 * i, i, q);
      }
    }
    this.fk(chain, shadow, work);
    this.targetError();
    return v[13] <= tol;
  }

  /** work[i] = conj(F) * fromTo(e, t) * F * work[i], F = the joint's parent frame times its rest. */
  private stepBall(chain: ArmChain, i: number): void {
    const q = this.q, fr = this.frameR, work = this.work, i4 = 4 * i;
    fromTo(q, 0, this.v, 14, this.v, 17);
    qMultiply(q, 0, q, 0, fr, i4);
    q[4] = -fr[i4]; q[5] = -fr[i4 + 1]; q[6] = -fr[i4 + 2]; q[7] = fr[i4 + 3];
    qMultiply(q, 0, q, 4, q, 0);
    qMultiply(work, i4, q, 0, work, i4);
    normalize(work, i4);
  }

  /** Turns the hinge about its axis by the angle between e and t projected on its plane. */
  private stepHinge(chain: ArmChain, i: number): void {
    const v = this.v, work = this.work, i4 = 4 * i, a3 = 3 * i, ax = chain.axis;
    qRotateVec3(v, 21, this.frameR, i4, ax, a3); // hinge axis, model space
    const hx = v[21], hy = v[22], hz = v[23];
    const de = v[14] * hx + v[15] * hy + v[16] * hz, dt = v[17] * hx + v[18] * hy + v[19] * hz;
    const ex = v[14] - de * hx, ey = v[15] - de * hy, ez = v[16] - de * hz;
    const tx = v[17] - dt * hx, ty = v[18] - dt * hy, tz = v[19] - dt * hz;
    if (ex * ex + ey * ey + ez * ez < 1e-12 || tx * tx + ty * ty + tz * tz < 1e-12) return;
    const cross = hx * (ey * tz - ez * ty) + hy * (ez * tx - ex * tz) + hz * (ex * ty - ey * tx);
    const angle = Math.atan2(cross, ex * tx + ey * ty + ez * tz);
    const current = 2 * Math.atan2(work[i4] * ax[a3] + work[i4 + 1] * ax[a3 + 1] + work[i4 + 2] * ax[a3 + 2], work[i4 + 3]);
    const half = (current + angle) / 2, sh = Math.sin(half);
    work[i4] = ax[a3] * sh; work[i4 + 1] = ax[a3 + 1] * sh; work[i4 + 2] = ax[a3 + 2] * sh; work[i4 + 3] = Math.cos(half);
  }

  /**
   * state.q moves toward `work` by at most maxJointSpeed * dt per joint, staying inside the
   * limits: the step is the largest fraction of the way (found by bisection when clamping
   * the slerped rotation would turn it further) whose clamped rotation is within the bound.
   */
  private damp(chain: ArmChain, frame: FrameContext): void {
    const s = this.state, work = this.work, q = this.q, t = this.t, max = this.params.maxJointSpeedDeg * DEG * frame.dt;
    let moved = 0;
    for (let i = 0; i < this.n; i++) {
      const i4 = 4 * i;
      const d = Math.abs(s.q[i4] * work[i4] + s.q[i4 + 1] * work[i4 + 1] + s.q[i4 + 2] * work[i4 + 2] + s.q[i4 + 3] * work[i4 + 3]);
      const angle = 2 * Math.acos(d > 1 ? 1 : d);
      if (angle <= max) {
        s.q[i4] = work[i4]; s.q[i4 + 1] = work[i4 + 1]; s.q[i4 + 2] = work[i4 + 2]; s.q[i4 + 3] = work[i4 + 3];
        if (angle > moved) moved = angle;
        continue;
      }
      let lo = 0, hi = max / angle;
      t[1] = hi;
      this.candidate(chain, i);
      if (t[2] <= max) lo = hi;
      else {
        for (let b = 0; b < 12; b++) {
          t[1] = (lo + hi) / 2;
          this.candidate(chain, i);
          if (t[2] <= max) lo = t[1];
          else hi = t[1];
        }
        t[1] = lo;
        this.candidate(chain, i);
      }
      if (t[2] > moved) moved = t[2];
      s.q[i4] = q[8]; s.q[i4 + 1] = q[9]; s.q[i4 + 2] = q[10]; s.q[i4 + 3] = q[11];
    }
    s.settledFrames = moved < SETTLE_RAD ? s.settledFrames + 1 : 0;
  }

  /** q[8..11] = clamp(slerp(state.q[i], work[i], t[1])); t[2] = its angle from state.q[i]. */
  private candidate(chain: ArmChain, i: number): void {
    const s = this.state, q = this.q, i4 = 4 * i;
    slerpBy(q, 8, s.q, i4, this.work, i4, this.t, 1);
    clampJoint(chain, q, 8, i, q);
    const d = Math.abs(s.q[i4] * q[8] + s.q[i4 + 1] * q[9] + s.q[i4 + 2] * q[10] + s.q[i4 + 3] * q[11]);
    this.t[2] = 2 * Math.acos(d > 1 ? 1 : d);
  }

  /**
   * Status from the output pose's FK (pos) and error (v[13]): reached within tolerance; out of
   * range when the target is beyond the stretched arm from the upper arm and the arm points
   * at it (within POINTED), or when the arm has stopped moving short of the target.
   */
  private updateStatus(chain: ArmChain): void {
    const s = this.state, v = this.v, pos = this.pos, u3 = 3 * chain.upper, e3 = 3 * this.n;
    s.error = v[13];
    const tx = v[7] - pos[u3], ty = v[8] - pos[u3 + 1], tz = v[9] - pos[u3 + 2];
    const hx = pos[e3] - pos[u3], hy = pos[e3 + 1] - pos[u3 + 1], hz = pos[e3 + 2] - pos[u3 + 2];
    const lt = Math.sqrt(tx * tx + ty * ty + tz * tz), lh = Math.sqrt(hx * hx + hy * hy + hz * hz);
    const pointed = (tx * hx + ty * hy + tz * hz) >= POINTED * lt * lh;
    if (s.error <= this.params.tolerance) s.status = 'reached';
    else if ((lt > STRETCH * chain.reach && pointed) || s.settledFrames >= SETTLE_FRAMES) s.status = 'outOfRange';
    else s.status = 'reaching';
  }

  /** Writes the chain's local rotations: rest * q, blended from the input by the weight while releasing. */
  private write(chain: ArmChain, shadow: Pose): void {
    const s = this.state, r = shadow.r, q = this.q;
    this.t[0] = s.weight;
    for (let i = 0; i < this.n; i++) {
      const i4 = 4 * i, j4 = 4 * chain.joints[i];
      if (s.weight < 1) slerpBy(q, 0, this.input, i4, s.q, i4, this.t, 0);
      else { q[0] = s.q[i4]; q[1] = s.q[i4 + 1]; q[2] = s.q[i4 + 2]; q[3] = s.q[i4 + 3]; }
      qMultiply(q, 4, chain.rest, i4, q, 0);
      normalize(q, 4);
      r[j4] = q[4]; r[j4 + 1] = q[5]; r[j4 + 2] = q[6]; r[j4 + 3] = q[7];
    }
  }

  receive(message: Message): void {
    const s = this.state;
    if (message.type === 'reachFor') {
      const t = (message.data as { target?: unknown } | undefined)?.target;
      if (!Array.isArray(t) || t.length !== 3 || !isFiniteNumber(t[0]) || !isFiniteNumber(t[1]) || !isFiniteNumber(t[2])) {
        this.bind.report(diagnostic('choreographer/bad-message', ['nodes', this.bind.id, 'messages', 'reachFor', 'target'], `reach "${this.bind.id}": a reachFor target must be three finite numbers; ignored.`));
        return;
      }
      s.target[0] = t[0]; s.target[1] = t[1]; s.target[2] = t[2];
      if (!s.active) s.restart = true;
      s.active = true;
      if (s.status === 'idle' || s.status === 'releasing') s.status = 'reaching';
    } else if (message.type === 'stop' && s.active) {
      s.active = false;
      s.releasing = true;
      s.restart = false;
      s.status = 'releasing';
    }
  }

  status(): ReachStatus {
    return this.state.status;
  }
}

function isFiniteNumber(x: unknown): x is number {
  return typeof x === 'number' && Number.isFinite(x);
}

function normalize(q: Float64Array, o: number): void {
  const inv = 1 / Math.sqrt(q[o] * q[o] + q[o + 1] * q[o + 1] + q[o + 2] * q[o + 2] + q[o + 3] * q[o + 3]);
  q[o] *= inv; q[o + 1] *= inv; q[o + 2] *= inv; q[o + 3] *= inv;
}

/** The reach type, registered as "reach". Default joints: the right arm's shoulder, upper arm, lower arm and hand. */
export const reachType: ChoreographerType<ReachParams> = {
  type: 'reach',
  kind: 'transformer',
  paramsSchema: ReachParamsSchema,
  description: 'Reaches one hand for a target by CCD with joint limits, damping and relaxation.',
  messages: REACH_MESSAGES,
  defaultJoints: (skeleton, params) => {
    const side = params?.side ?? 'right';
    return maskFromList(skeleton, [`${side}Shoulder`, `${side}UpperArm`, `${side}LowerArm`, `${side}Hand`]).mask;
  },
  create: (params, bind) => new Reach(params, bind.skeleton, bind),
};
