/**
 * Fixture builders for the retargeting tests: a walk with planted feet (two-bone IK on the
 * reference humanoid's legs), skeleton variants (longer legs; rotated joint frames with the
 * same rest world pose), random clips, and a player that runs a clip through forward
 * kinematics frame by frame.
 */
import { bindClip, sampleClip, type ClipDef, type FootContact } from '../../../src/core/clip/index.ts';
import { createPose } from '../../../src/core/pose/index.ts';
import { computeWorldTransforms, createSkeletonDef, type HumanoidBoneName, type JointSpec, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { mulQuat, randomRotationUpTo } from '../../helpers/quat.ts';
import type { Rng } from '../../helpers/rng.ts';

/** World transforms of every frame of `clip` on `skeleton` (sampled at the frame times). */
export interface WorldFrames {
  readonly t: Float32Array[];
  readonly r: Float32Array[];
}

/**
 * Plays `clip` on `skeleton` from the rest pose and keeps each frame's world transforms
 * (clamped, not wrapped, so a looping clip's last frame is its own).
 */
export function playWorld(skeleton: SkeletonDef, clip: ClipDef, fps = clip.fps, nFrames = clip.nFrames): WorldFrames {
  const bound = bindClip({ ...clip, loop: false }, skeleton);
  const pose = createPose(skeleton);
  const n = skeleton.parents.length;
  const out: WorldFrames = { t: [], r: [] };
  for (let k = 0; k < nFrames; k++) {
    sampleClip(bound, { time: k / fps }, pose);
    const t = new Float32Array(3 * n), r = new Float32Array(4 * n);
    computeWorldTransforms(skeleton, pose.t, pose.r, t, r);
    out.t.push(t);
    out.r.push(r);
  }
  return out;
}

/** The rest world transforms of `skeleton`. */
export function restWorld(skeleton: SkeletonDef): { t: Float32Array; r: Float32Array } {
  const n = skeleton.parents.length;
  const t = new Float32Array(3 * n), r = new Float32Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, skeleton.restR, t, r);
  return { t, r };
}

function copySkeleton(s: SkeletonDef): { jointNames: string[]; parents: Int16Array; restT: Float32Array; restR: Float32Array; humanoid: SkeletonDef['humanoid'] } {
  return { jointNames: [...s.jointNames], parents: s.parents.slice(), restT: s.restT.slice(), restR: s.restR.slice(), humanoid: { ...s.humanoid } };
}

/**
 * The skeleton with legs `factor` times longer (knee, ankle and toe offsets scaled; the
 * pelvis as it was), its hips raised so that the feet still stand on the floor.
 */
export function withLongerLegs(s: SkeletonDef, factor: number): SkeletonDef {
  const out = copySkeleton(s);
  const h = s.humanoid;
  let raise = 0;
  for (const bone of ['leftLowerLeg', 'leftFoot', 'leftToes', 'rightLowerLeg', 'rightFoot', 'rightToes'] as const) {
    const j = h[bone] as number;
    if (bone.startsWith('left')) raise += -s.restT[3 * j + 1] * (factor - 1);
    for (let a = 0; a < 3; a++) out.restT[3 * j + a] *= factor;
  }
  out.restT[3 * (h.hips as number) + 1] += raise;
  return out;
}

/**
 * The skeleton with every joint's frame turned by a random rotation X_j and the rest
 * compensated, so that its rest world pose (positions and bone directions) is the same:
 * world rest rotation W'_j = W_j X_j, local r'_j = conj(X_parent) r_j X_j,
 * t'_j = conj(X_parent) t_j. Returns the skeleton and the X_j (4 per joint).
 */
export function withRotatedFrames(s: SkeletonDef, rng: Rng): { skeleton: SkeletonDef; frames: Float64Array } {
  const out = copySkeleton(s);
  const n = s.parents.length;
  const frames = new Float64Array(4 * n);
  for (let j = 0; j < n; j++) randomRotationUpTo(rng, Math.PI, frames, 4 * j);
  const conj = new Float64Array(4);
  for (let j = 0; j < n; j++) {
    const p = s.parents[j];
    const rx = mulQuat(s.restR, 4 * j, frames, 4 * j);
    if (p < 0) { out.restR.set(rx, 4 * j); continue; }
    conj.set([-frames[4 * p], -frames[4 * p + 1], -frames[4 * p + 2], frames[4 * p + 3]]);
    out.restR.set(mulQuat(conj, 0, rx, 0), 4 * j);
    const v = [s.restT[3 * j], s.restT[3 * j + 1], s.restT[3 * j + 2], 0];
    const rotated = mulQuat(mulQuat(conj, 0, v, 0), 0, frames, 4 * p);
    out.restT.set([rotated[0], rotated[1], rotated[2]], 3 * j);
  }
  return { skeleton: out, frames };
}

/** v turned by the unit quaternion q, as a tuple. */
export function rotateVec(q: ArrayLike<number>, v: ArrayLike<number>): [number, number, number] {
  const p = mulQuat(mulQuat(q, 0, [v[0], v[1], v[2], 0], 0), 0, [-q[0], -q[1], -q[2], q[3]], 0);
  return [p[0], p[1], p[2]];
}

/**
 * The skeleton hung under a new root joint `Armature` at `offset`, turned by `yawRad` about
 * +Y, with the hips' rest compensated so that the rest world pose is unchanged.
 */
export function withArmatureRoot(s: SkeletonDef, offset: [number, number, number], yawRad: number): SkeletonDef {
  const q: [number, number, number, number] = [0, Math.sin(yawRad / 2), 0, Math.cos(yawRad / 2)];
  const qc: [number, number, number, number] = [0, -q[1], 0, q[3]];
  const specs: JointSpec[] = [{ name: 'Armature', parent: null, t: offset, r: q }];
  for (let j = 0; j < s.parents.length; j++) {
    const p = s.parents[j];
    const t: [number, number, number] = [s.restT[3 * j], s.restT[3 * j + 1], s.restT[3 * j + 2]];
    const bone = (Object.entries(s.humanoid).find(([, i]) => i === j)?.[0]) as HumanoidBoneName | undefined;
    if (p < 0) {
      const rel = rotateVec(qc, [t[0] - offset[0], t[1] - offset[1], t[2] - offset[2]]);
      specs.push({ name: s.jointNames[j], parent: 'Armature', t: rel, r: qc, ...(bone ? { bone } : {}) });
    } else {
      specs.push({ name: s.jointNames[j], parent: s.jointNames[p], t, ...(bone ? { bone } : {}) });
    }
  }
  return createSkeletonDef(specs);
}

/** A clip of random rotations (up to `maxAngleRad` from rest) on every joint, hips travelling. */
export function randomClip(s: SkeletonDef, rng: Rng, nFrames = 12, maxAngleRad = 1): ClipDef {
  const n = s.parents.length;
  const r = new Float32Array(4 * n * nFrames), t = new Float32Array(3 * n * nFrames);
  const q = new Float64Array(4);
  for (let k = 0; k < nFrames; k++) {
    for (let j = 0; j < n; j++) {
      randomRotationUpTo(rng, maxAngleRad, q);
      r.set(mulQuat(s.restR, 4 * j, q, 0), 4 * (k * n + j));
      t.set(s.restT.subarray(3 * j, 3 * j + 3), 3 * (k * n + j));
    }
    const h = 3 * (k * n + (s.humanoid.hips as number));
    t[h] += 0.3 * (rng() - 0.5); t[h + 1] += 0.1 * (rng() - 0.5); t[h + 2] += 0.05 * k;
  }
  return { name: 'random', fps: 30, nFrames, joints: [...s.jointNames], r, t, loop: false };
}

/** Options for {@link makeWalkClip}. */
export interface WalkOptions {
  /** Ground speed, m/s. Default 1.4. */
  speed?: number;
  /** Stride period (two steps), s. Default 1. */
  periodS?: number;
  /** Fraction of the stride each foot is planted. Default 0.6. */
  duty?: number;
  fps?: number;
  cycles?: number;
  /** Heading of the walk about +Y, radians (0: along +Z). Default 0. */
  headingRad?: number;
  /** Sideways hips sway amplitude, m. Default 0.02. */
  swayM?: number;
}

function shortestArc(a: ArrayLike<number>, b: ArrayLike<number>): Float64Array {
  const d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0], w = 1 + d;
  const len = Math.hypot(x, y, z, w);
  return Float64Array.of(x / len, y / len, z / len, w / len);
}

function rotate(q: ArrayLike<number>, v: ArrayLike<number>): Float64Array {
  const p = mulQuat(mulQuat(q, 0, [v[0], v[1], v[2], 0], 0), 0, [-q[0], -q[1], -q[2], q[3]], 0);
  return Float64Array.of(p[0], p[1], p[2]);
}

function normalize(v: number[]): number[] {
  const l = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / l, v[1] / l, v[2] / l];
}

/**
 * A walk on a skeleton shaped like the reference humanoid (identity rests, legs along -Y):
 * the hips travel at `speed` with bob and sway, each foot is planted for `duty` of the stride
 * (exactly still: two-bone IK puts the ankle on its target) and swings in an arc otherwise.
 * Animates the hips and legs; loops (the last frame is the first one a stride further on).
 */
export function makeWalkClip(s: SkeletonDef, options: WalkOptions = {}): ClipDef {
  const speed = options.speed ?? 1.4, period = options.periodS ?? 1, duty = options.duty ?? 0.6;
  const fps = options.fps ?? 60, cycles = options.cycles ?? 2, heading = options.headingRad ?? 0, sway = options.swayM ?? 0.02;
  const h = s.humanoid;
  const rest = restWorld(s);
  const joints = ['hips', 'leftUpperLeg', 'leftLowerLeg', 'leftFoot', 'rightUpperLeg', 'rightLowerLeg', 'rightFoot'] as const;
  const idx = joints.map((b) => h[b] as number);
  const l1 = Math.hypot(...s.restT.subarray(3 * idx[2], 3 * idx[2] + 3));
  const l2 = Math.hypot(...s.restT.subarray(3 * idx[3], 3 * idx[3] + 3));
  const ankleY = rest.t[3 * idx[3] + 1];
  const hipOffset = Array.from(s.restT.subarray(3 * idx[1], 3 * idx[1] + 3));
  const half = (speed * period * duty) / 2;
  const reach = 0.96 * (l1 + l2);
  const hipsY = ankleY - hipOffset[1] + Math.sqrt(reach * reach - half * half);
  const nFrames = Math.round(cycles * period * fps) + 1;
  const nj = joints.length;
  const r = new Float32Array(4 * nj * nFrames), t = new Float32Array(3 * nj * nFrames);
  const yawQ = Float64Array.of(0, Math.sin(heading / 2), 0, Math.cos(heading / 2));
  const down = [0, -1, 0];
  for (let k = 0; k < nFrames; k++) {
    const time = k / fps;
    const phase = time / period;
    const hips = [sway * Math.sin(2 * Math.PI * phase), hipsY - 0.01 * (1 - Math.cos(4 * Math.PI * phase)) / 2, speed * time];
    const locals: Float64Array[] = [Float64Array.of(0, 0, 0, 1)];
    for (let side = 0; side < 2; side++) {
      const sign = side === 0 ? 1 : -1;
      const offset = [hipOffset[0] * sign, hipOffset[1], hipOffset[2]];
      const ph = phase + side * 0.5;
      const cycle = Math.floor(ph), f = ph - cycle;
      // contact z of stance `c`: where the hips will be at mid-stance, minus the stance start offset
      const contactZ = (c: number): number => speed * ((c - side * 0.5) * period) + half;
      let footZ: number, footY = ankleY;
      if (f < duty) footZ = contactZ(cycle);
      else {
        const u = (f - duty) / (1 - duty), sm = u * u * (3 - 2 * u);
        footZ = contactZ(cycle) + (contactZ(cycle + 1) - contactZ(cycle)) * sm;
        footY += 0.08 * Math.sin(Math.PI * sm);
      }
      const H = [hips[0] + offset[0], hips[1] + offset[1], hips[2] + offset[2]];
      const F = [offset[0], footY, footZ];
      const d = [F[0] - H[0], F[1] - H[1], F[2] - H[2]];
      const L = Math.min(Math.hypot(d[0], d[1], d[2]), 0.999 * (l1 + l2));
      const dh = normalize(d);
      const cosA = (l1 * l1 + L * L - l2 * l2) / (2 * l1 * L);
      const A = Math.acos(Math.max(-1, Math.min(1, cosA)));
      const pd = dh[2];
      const n = normalize([-pd * dh[0], -pd * dh[1], 1 - pd * dh[2]]);
      const u1 = [Math.cos(A) * dh[0] + Math.sin(A) * n[0], Math.cos(A) * dh[1] + Math.sin(A) * n[1], Math.cos(A) * dh[2] + Math.sin(A) * n[2]];
      const knee = [H[0] + l1 * u1[0], H[1] + l1 * u1[1], H[2] + l1 * u1[2]];
      const u2 = normalize([F[0] - knee[0], F[1] - knee[1], F[2] - knee[2]]);
      const thigh = shortestArc(down, u1);
      const shin = mulQuat(shortestArc(rotate(thigh, down), u2), 0, thigh, 0);
      locals.push(thigh, mulQuat([-thigh[0], -thigh[1], -thigh[2], thigh[3]], 0, shin, 0), Float64Array.of(-shin[0], -shin[1], -shin[2], shin[3]));
    }
    // turn the whole walk to its heading: the hips rotation and position
    locals[0] = mulQuat(yawQ, 0, locals[0], 0);
    const hp = rotate(yawQ, hips);
    for (let c = 0; c < nj; c++) {
      r.set(locals[c], 4 * (k * nj + c));
      t.set(c === 0 ? hp : s.restT.subarray(3 * idx[c], 3 * idx[c] + 3), 3 * (k * nj + c));
    }
  }
  const contacts: FootContact[] = [];
  for (let c = 0; c < cycles; c++) {
    contacts.push({ foot: 'left', start: c * period, end: (c + duty) * period });
    contacts.push({ foot: 'right', start: (c + 0.5) * period, end: (c + 0.5 + duty) * period });
  }
  return { name: 'walk', fps, nFrames, joints: [...joints], r, t, loop: true, footContacts: contacts };
}
