/**
 * The ragdoll in a Rapier world: built from a start pose (one body per layout bone at its
 * joint, a capsule along the bone, spherical joints with swing/twist limits, revolute hinges
 * with flexion limits at elbows and knees, position motors pulling every joint back toward
 * the start pose), stepped at a fixed dt, read back as model-space joint rotations.
 *
 * The simulation frame is the character's model space at the start (the root frozen then),
 * so a replay needs only the start pose, the previous pose (for velocities), the ground
 * height and the impulses: the same inputs give the same bits (deterministic Rapier build).
 * Building allocates (a new world per reaction); stepping and reading allocate only inside
 * Rapier's bindings.
 */
import type * as RapierNs from '@dimforge/rapier3d-deterministic-compat';
import { qConjugate, qMultiply, qNormalize, qRotateVec3 } from '../../core/math/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../core/skeleton/index.ts';
import { JOINT_REVOLUTE, JOINT_ROOT, type RagdollLayout } from './ragdoll-layout.ts';

/** The initialized Rapier module (see loadRapier). */
export type RapierModule = typeof RapierNs;

/** How the ragdoll is built (from the node's params). */
export interface RagdollOptions {
  /** 'upperBody': hips and legs fixed at the start pose; 'fullBody': only the feet pinned. */
  readonly mode: 'upperBody' | 'fullBody';
  readonly stiffness: number;
  readonly damping: number;
  readonly mass: number;
  readonly radiusScale: number;
  readonly swingLimitDeg: number;
  readonly twistLimitDeg: number;
  readonly elbowMinDeg: number;
  readonly elbowMaxDeg: number;
  readonly kneeMinDeg: number;
  readonly kneeMaxDeg: number;
  readonly gravityScale: number;
  readonly substeps: number;
}

/** What a reaction starts from: local poses (float32, 3 + 4 per joint), ground and step. */
export interface RagdollStart {
  readonly t: Float32Array;
  readonly r: Float32Array;
  readonly prevT: Float32Array;
  readonly prevR: Float32Array;
  /** Model-space ground height under the root. */
  readonly groundY: number;
  readonly dt: number;
}

const DEG = Math.PI / 180;
/** Ragdoll colliders touch only the ground (membership 1, filter 2) and the ground them. */
const RAGDOLL_GROUPS = (0x0001 << 16) | 0x0002;
const GROUND_GROUPS = (0x0002 << 16) | 0x0001;

/** out = the shortest rotation taking +X (axis 0) or +Y (axis 1) to the unit vector d. */
function arcFrom(out: Float64Array, o: number, axis: number, d: Float64Array, dof: number): void {
  const ux = axis === 0 ? 1 : 0, uy = axis === 1 ? 1 : 0;
  const dx = d[dof], dy = d[dof + 1], dz = d[dof + 2];
  const dot = ux * dx + uy * dy;
  if (dot < -0.999999) {
    // Opposite: half a turn about an axis perpendicular to u.
    out[o] = axis === 0 ? 0 : 1; out[o + 1] = 0; out[o + 2] = axis === 0 ? 1 : 0; out[o + 3] = 0;
    return;
  }
  // cross(u, d), w = 1 + dot, normalized.
  out[o] = uy * dz; out[o + 1] = -ux * dz; out[o + 2] = ux * dy - uy * dx; out[o + 3] = 1 + dot;
  qNormalize(out, o, out, o);
}

/** One reaction's Rapier world and the scratch to read it. */

let liveWorlds = 0;
/** Rapier worlds of ragdolls in this thread not yet freed (ragdolls exist only while they act). */
export function liveRagdollWorlds(): number {
  return liveWorlds;
}

export class RagdollSim {
  private world: RapierNs.World | null = null;
  private readonly bodies: (RapierNs.RigidBody | null)[];
  /** 1 where the body is dynamic in this mode. */
  readonly dynamic: Uint8Array;
  /** Model-space start pose and previous pose (3 / 4 per joint). */
  readonly startWT: Float64Array;
  readonly startWR: Float64Array;
  private readonly prevWT: Float64Array;
  private readonly prevWR: Float64Array;
  /** Body transforms as last read (3 / 4 per body). */
  readonly bodyT: Float64Array;
  readonly bodyR: Float64Array;
  /** Per joint: the inertia (kg m^2) of the bodies it carries about it, scaling its motor. */
  private readonly carried: Float64Array;
  /** Rapier steps per frame (limits and motors hold better with shorter steps). */
  private readonly substeps: number;
  private readonly q = new Float64Array(16);
  private readonly v = new Float64Array(12);
  private readonly vec = { x: 0, y: 0, z: 0 };
  private readonly vec2 = { x: 0, y: 0, z: 0 };
  private readonly rot = { x: 0, y: 0, z: 0, w: 1 };
  private readonly rot2 = { x: 0, y: 0, z: 0, w: 1 };

  constructor(
    private readonly rapier: RapierModule,
    private readonly layout: RagdollLayout,
    private readonly skeleton: SkeletonDef,
    private readonly options: RagdollOptions,
  ) {
    const nb = layout.nBodies, n = skeleton.parents.length;
    this.bodies = new Array<RapierNs.RigidBody | null>(nb).fill(null);
    this.dynamic = new Uint8Array(nb);
    for (let b = 0; b < nb; b++) {
      const isLegOrHips = layout.leg[b] !== 0 || layout.parentBody[b] < 0;
      this.dynamic[b] = options.mode === 'upperBody' ? (isLegOrHips ? 0 : 1) : (layout.leg[b] === 2 ? 0 : 1);
    }
    this.startWT = new Float64Array(3 * n); this.startWR = new Float64Array(4 * n);
    this.prevWT = new Float64Array(3 * n); this.prevWR = new Float64Array(4 * n);
    this.bodyT = new Float64Array(3 * nb); this.bodyR = new Float64Array(4 * nb);
    this.carried = new Float64Array(nb);
    this.substeps = options.substeps;
  }

  /** Sums each body's mass times its squared distance to every ancestor body's joint (start pose). */
  private computeCarried(): void {
    const L = this.layout, wt = this.startWT, wr = this.startWR, v = this.v, c = this.carried;
    c.fill(0);
    for (let b = 0; b < L.nBodies; b++) {
      const j = L.joint[b], len = L.length[b];
      const m = Math.max(0.2, L.massShare[b] * this.options.mass);
      v[0] = L.dir[3 * b] * len * 0.5; v[1] = L.dir[3 * b + 1] * len * 0.5; v[2] = L.dir[3 * b + 2] * len * 0.5;
      qRotateVec3(v, 3, wr, 4 * j, v, 0);
      const cx = wt[3 * j] + v[3], cy = wt[3 * j + 1] + v[4], cz = wt[3 * j + 2] + v[5];
      for (let a = 0; a < L.nBodies; a++) {
        // A joint carries the bodies below it in the tree; a leg joint standing on a pinned
        // foot (full body) carries, with the other leg, everything else instead.
        let below = false;
        for (let x = b; x >= 0 && !below; x = L.parentBody[x]) below = x === a;
        const standing = this.options.mode === 'fullBody' && L.leg[a] !== 0;
        if (standing ? below : !below) continue;
        const aj = L.joint[a];
        const dx = cx - wt[3 * aj], dy = cy - wt[3 * aj + 1], dz = cz - wt[3 * aj + 2];
        c[a] += (standing ? 0.5 : 1) * m * (dx * dx + dy * dy + dz * dz + len * len / 12);
      }
    }
  }

  get active(): boolean {
    return this.world !== null;
  }

  /** Frees the world (the ragdoll sleeps). */
  dispose(): void {
    if (this.world !== null) liveWorlds--;
    this.world?.free();
    this.world = null;
    this.bodies.fill(null);
  }

  /** Builds a fresh world from `start`. Allocates. */
  build(start: RagdollStart): void {
    this.dispose();
    const R = this.rapier, L = this.layout, o = this.options, sk = this.skeleton;
    computeWorldTransforms(sk, start.t, start.r, this.startWT, this.startWR);
    computeWorldTransforms(sk, start.prevT, start.prevR, this.prevWT, this.prevWR);
    this.computeCarried();
    const world = new R.World({ x: 0, y: -9.81 * o.gravityScale, z: 0 });
    liveWorlds++;
    world.timestep = start.dt / this.substeps;
    // Four inner PGS iterations per solver pass: a loaded limit (a knee under the body) creeps past its
    // bound with one, and the motors fall well short of their stiffness.
    world.integrationParameters.numInternalPgsIterations = 4;
    this.world = world;
    const ground = R.ColliderDesc.cuboid(50, 0.5, 50).setTranslation(0, start.groundY - 0.5, 0).setCollisionGroups(GROUND_GROUPS).setFriction(0.9);
    world.createCollider(ground);
    const q = this.q, v = this.v, wt = this.startWT, wr = this.startWR;
    for (let b = 0; b < L.nBodies; b++) {
      const j = L.joint[b], j3 = 3 * j, j4 = 4 * j, len = L.length[b];
      // Centre-of-mass velocity (finite difference of the capsule middles) and angular velocity.
      v[0] = L.dir[3 * b] * len * 0.5; v[1] = L.dir[3 * b + 1] * len * 0.5; v[2] = L.dir[3 * b + 2] * len * 0.5;
      qRotateVec3(v, 3, wr, j4, v, 0);
      qRotateVec3(v, 6, this.prevWR, j4, v, 0);
      const inv = 1 / start.dt;
      const dyn = this.dynamic[b] === 1;
      const vx = dyn ? (wt[j3] + v[3] - this.prevWT[j3] - v[6]) * inv : 0;
      const vy = dyn ? (wt[j3 + 1] + v[4] - this.prevWT[j3 + 1] - v[7]) * inv : 0;
      const vz = dyn ? (wt[j3 + 2] + v[5] - this.prevWT[j3 + 2] - v[8]) * inv : 0;
      qConjugate(q, 0, this.prevWR, j4);
      qMultiply(q, 4, wr, j4, q, 0); // delta = now * conj(prev)
      if (q[7] < 0) { q[4] = -q[4]; q[5] = -q[5]; q[6] = -q[6]; q[7] = -q[7]; }
      const s = Math.sqrt(q[4] * q[4] + q[5] * q[5] + q[6] * q[6]);
      const k = s > 1e-9 ? (2 * Math.atan2(s, q[7])) / s * inv : 0;
      this.vec.x = dyn ? q[4] * k : 0; this.vec.y = dyn ? q[5] * k : 0; this.vec.z = dyn ? q[6] * k : 0;
      this.rot.x = wr[j4]; this.rot.y = wr[j4 + 1]; this.rot.z = wr[j4 + 2]; this.rot.w = wr[j4 + 3];
      const desc = (dyn ? R.RigidBodyDesc.dynamic() : R.RigidBodyDesc.kinematicPositionBased())
        .setTranslation(wt[j3], wt[j3 + 1], wt[j3 + 2]).setRotation(this.rot)
        .setLinvel(vx, vy, vz).setAngvel(this.vec).setAngularDamping(0.5).setLinearDamping(0.05).setCanSleep(false);
      const body = world.createRigidBody(desc);
      this.bodies[b] = body;
      // Capsule along the bone: Y axis of the capsule turned onto the bone direction.
      const radius = Math.min(0.15, Math.max(0.02, o.radiusScale * len));
      const half = Math.max(0.005, 0.5 * len - radius);
      arcFrom(q, 8, 1, L.dir, 3 * b);
      this.rot2.x = q[8]; this.rot2.y = q[9]; this.rot2.z = q[10]; this.rot2.w = q[11];
      const cd = R.ColliderDesc.capsule(half, radius)
        .setTranslation(L.dir[3 * b] * len * 0.5, L.dir[3 * b + 1] * len * 0.5, L.dir[3 * b + 2] * len * 0.5)
        .setRotation(this.rot2).setMass(Math.max(0.2, L.massShare[b] * o.mass)).setCollisionGroups(RAGDOLL_GROUPS).setFriction(0.9);
      world.createCollider(cd, body);
      if (L.kind[b] !== JOINT_ROOT) this.joinToParent(world, b, start);
    }
    this.read();
  }

  /** The joint from body b to its parent body, its frames, limits and motors. */
  private joinToParent(world: RapierNs.World, b: number, start: RagdollStart): void {
    const R = this.rapier, L = this.layout, o = this.options, q = this.q, v = this.v;
    const pb = L.parentBody[b], j = L.joint[b], pj = L.joint[pb];
    const wt = this.startWT, wr = this.startWR;
    // anchor1: the child joint in the parent body's frame; rel = conj(Rp) * Rc.
    qConjugate(q, 0, wr, 4 * pj);
    v[0] = wt[3 * j] - wt[3 * pj]; v[1] = wt[3 * j + 1] - wt[3 * pj + 1]; v[2] = wt[3 * j + 2] - wt[3 * pj + 2];
    qRotateVec3(v, 3, q, 0, v, 0);
    qMultiply(q, 4, q, 0, wr, 4 * j);
    const revolute = L.kind[b] === JOINT_REVOLUTE;
    // Frame 2 (child): +X onto the hinge axis (revolute) or the bone (spherical: X = twist).
    arcFrom(q, 8, 0, revolute ? L.hinge : L.dir, 3 * b);
    qMultiply(q, 12, q, 4, q, 8); // frame 1 = rel * frame 2: the frames agree in the start pose
    this.vec.x = v[3]; this.vec.y = v[4]; this.vec.z = v[5];
    this.vec2.x = 0; this.vec2.y = 0; this.vec2.z = 0;
    this.rot.x = q[12]; this.rot.y = q[13]; this.rot.z = q[14]; this.rot.w = q[15];
    this.rot2.x = q[8]; this.rot2.y = q[9]; this.rot2.z = q[10]; this.rot2.w = q[11];
    const parent = this.bodies[pb], child = this.bodies[b];
    if (parent === null || child === null) return;
    const AX = R.JointAxis;
    if (revolute) {
      const data = R.JointData.revolute(this.vec, this.vec2, { x: 1, y: 0, z: 0 });
      const joint = world.createImpulseJoint(data, parent, child, true) as RapierNs.RevoluteImpulseJoint;
      joint.setLocalFrame1(this.vec, this.rot);
      joint.setLocalFrame2(this.vec2, this.rot2);
      // Flexion limits in absolute terms, shifted by the start flexion (always admitting it).
      const theta0 = this.flexion(start, j, b);
      const isKnee = L.leg[b] === 1;
      const lo = (isKnee ? o.kneeMinDeg : o.elbowMinDeg) * DEG - theta0;
      const hi = (isKnee ? o.kneeMaxDeg : o.elbowMaxDeg) * DEG - theta0;
      joint.setLimits(Math.min(lo, 0), Math.max(hi, 0));
      joint.configureMotorModel(R.MotorModel.ForceBased);
      joint.configureMotorPosition(0, o.stiffness * this.carried[b], o.damping * this.carried[b]);
    } else {
      const data = R.JointData.spherical(this.vec, this.vec2);
      const joint = world.createImpulseJoint(data, parent, child, true) ;
      joint.setLocalFrame1(this.vec, this.rot);
      joint.setLocalFrame2(this.vec2, this.rot2);
      const raw = world.impulseJoints.raw;
      type RawAxis = Parameters<typeof raw.jointSetLimits>[1];
      raw.jointSetLimits(joint.handle, AX.AngX as number as RawAxis, -o.twistLimitDeg * DEG, o.twistLimitDeg * DEG);
      raw.jointSetLimits(joint.handle, AX.AngY as number as RawAxis, -o.swingLimitDeg * DEG, o.swingLimitDeg * DEG);
      raw.jointSetLimits(joint.handle, AX.AngZ as number as RawAxis, -o.swingLimitDeg * DEG, o.swingLimitDeg * DEG);
      type RawModel = Parameters<typeof raw.jointConfigureMotorModel>[2];
      for (const axis of [AX.AngX, AX.AngY, AX.AngZ]) {
        raw.jointConfigureMotorModel(joint.handle, axis as number as RawAxis, R.MotorModel.ForceBased as number as RawModel);
        raw.jointConfigureMotorPosition(joint.handle, axis as number as RawAxis, 0, o.stiffness * this.carried[b], o.damping * this.carried[b]);
      }
    }
  }

  /** The flexion (radians) of joint j's local rotation about body b's hinge, from rest. */
  flexion(start: { readonly r: Float32Array }, j: number, b: number): number {
    const q = this.q, rr = this.skeleton.restR, h = this.layout.hinge;
    qConjugate(q, 0, rr, 4 * j);
    qMultiply(q, 4, q, 0, start.r, 4 * j);
    if (q[7] < 0) { q[4] = -q[4]; q[5] = -q[5]; q[6] = -q[6]; q[7] = -q[7]; }
    const p = q[4] * h[3 * b] + q[5] * h[3 * b + 1] + q[6] * h[3 * b + 2];
    return 2 * Math.atan2(p, q[7]);
  }

  /** The dynamic body nearest to the model-space point at p[po..po+2] (its capsule's axis), or -1. */
  nearestBody(p: Float64Array, po: number): number {
    const L = this.layout, bt = this.bodyT, br = this.bodyR, v = this.v;
    let best = -1, bestD = Infinity;
    for (let b = 0; b < L.nBodies; b++) {
      if (this.dynamic[b] !== 1) continue;
      v[0] = L.dir[3 * b] * L.length[b]; v[1] = L.dir[3 * b + 1] * L.length[b]; v[2] = L.dir[3 * b + 2] * L.length[b];
      qRotateVec3(v, 3, br, 4 * b, v, 0);
      const ax = p[po] - bt[3 * b], ay = p[po + 1] - bt[3 * b + 1], az = p[po + 2] - bt[3 * b + 2];
      const ll = v[3] * v[3] + v[4] * v[4] + v[5] * v[5];
      let s = ll > 0 ? (ax * v[3] + ay * v[4] + az * v[5]) / ll : 0;
      s = s < 0 ? 0 : s > 1 ? 1 : s;
      const dx = ax - s * v[3], dy = ay - s * v[4], dz = az - s * v[5];
      const d = dx * dx + dy * dy + dz * dz;
      if (d < bestD) { bestD = d; best = b; }
    }
    return best;
  }

  /** Applies an impulse (N s) at a model-space point to body b: io = [px py pz ix iy iz]. */
  applyImpulse(b: number, io: Float64Array): void {
    const body = this.bodies[b];
    if (body === null || this.dynamic[b] !== 1) return;
    this.vec.x = io[3]; this.vec.y = io[4]; this.vec.z = io[5];
    this.vec2.x = io[0]; this.vec2.y = io[1]; this.vec2.z = io[2];
    body.applyImpulseAtPoint(this.vec, this.vec2, true);
  }

  /** One fixed step, then reads the bodies back. */
  step(): void {
    if (this.world === null) return;
    for (let k = 0; k < this.substeps; k++) this.world.step();
    this.read();
  }

  /** Copies every body's translation and rotation into bodyT / bodyR. */
  private read(): void {
    const bt = this.bodyT, br = this.bodyR, vec = this.vec, rot = this.rot;
    for (let b = 0; b < this.bodies.length; b++) {
      const body = this.bodies[b];
      if (body === null) continue;
      body.translation(vec);
      body.rotation(rot);
      bt[3 * b] = vec.x; bt[3 * b + 1] = vec.y; bt[3 * b + 2] = vec.z;
      br[4 * b] = rot.x; br[4 * b + 1] = rot.y; br[4 * b + 2] = rot.z; br[4 * b + 3] = rot.w;
    }
  }
}
