/**
 * Baking node transforms into joint transforms. Every joint's world position and rotation
 * come from the full node hierarchy (scales included); a correction (a rotation, a uniform
 * scale and an offset, applied in world space) turns the character upright, facing +Z, in
 * metres; then each joint's local transform is taken relative to its parent joint. Scales
 * thus end up in translations, and nodes between joints are folded into the child joint.
 */
import { computeWorldAffine, worldRotation, type NodeGraph } from './node-graph.ts';
import type { JointSet } from './joint-set.ts';

/** World-space correction: p' = scale * rotate(p) + offset, q' = rotation * q. */
export interface Correction {
  /** x y z w. */
  readonly rotation: readonly [number, number, number, number];
  readonly scale: number;
  readonly offset: readonly [number, number, number];
}

/** The correction that changes nothing. */
export const IDENTITY_CORRECTION: Correction = { rotation: [0, 0, 0, 1], scale: 1, offset: [0, 0, 0] };

/** Scratch for {@link bakeJointWorld}: world matrices per node, positions and rotations per joint. */
export interface BakeScratch {
  readonly world: Float64Array;
  /** Joint world positions, 3 per joint. */
  readonly p: Float64Array;
  /** Joint world rotations, 4 per joint. */
  readonly q: Float64Array;
}

/** Allocates the scratch for a graph and joint set. */
export function createBakeScratch(graph: NodeGraph, joints: JointSet): BakeScratch {
  const n = joints.nodes.length;
  return { world: new Float64Array(12 * graph.n), p: new Float64Array(3 * n), q: new Float64Array(4 * n) };
}

function rotate(q: readonly number[], x: number, y: number, z: number, out: Float64Array, o: number): void {
  const qx = q[0], qy = q[1], qz = q[2], qw = q[3];
  const tx = 2 * (qy * z - qz * y), ty = 2 * (qz * x - qx * z), tz = 2 * (qx * y - qy * x);
  out[o] = x + qw * tx + qy * tz - qz * ty;
  out[o + 1] = y + qw * ty + qz * tx - qx * tz;
  out[o + 2] = z + qw * tz + qx * ty - qy * tx;
}

/**
 * Joint world transforms for the node TRS in `t`, `r`, `s` (graph layout), corrected.
 * Writes `scratch.p` and `scratch.q`. Allocates: no.
 */
export function bakeJointWorld(
  graph: NodeGraph, joints: JointSet, t: Float64Array, r: Float64Array, s: Float64Array,
  correction: Correction, scratch: BakeScratch,
): void {
  const { world, p, q } = scratch;
  computeWorldAffine(graph, joints.needed, t, r, s, world);
  const cr = correction.rotation, k = correction.scale, off = correction.offset;
  const n = joints.nodes.length;
  for (let j = 0; j < n; j++) {
    const node = joints.nodes[j];
    const m = 12 * node;
    rotate(cr, world[m + 9], world[m + 10], world[m + 11], p, 3 * j);
    p[3 * j] = k * p[3 * j] + off[0];
    p[3 * j + 1] = k * p[3 * j + 1] + off[1];
    p[3 * j + 2] = k * p[3 * j + 2] + off[2];
    worldRotation(world, node, q, 4 * j);
    // q = cr * q
    const bx = q[4 * j], by = q[4 * j + 1], bz = q[4 * j + 2], bw = q[4 * j + 3];
    q[4 * j] = cr[3] * bx + cr[0] * bw + cr[1] * bz - cr[2] * by;
    q[4 * j + 1] = cr[3] * by + cr[1] * bw + cr[2] * bx - cr[0] * bz;
    q[4 * j + 2] = cr[3] * bz + cr[2] * bw + cr[0] * by - cr[1] * bx;
    q[4 * j + 3] = cr[3] * bw - cr[0] * bx - cr[1] * by - cr[2] * bz;
  }
}

/**
 * Joint j's local transform relative to its parent joint, from world transforms `p`, `q`.
 * Writes 3 floats into `outT` at `to` and 4 into `outR` at `ro`. Allocates: no.
 */
export function localFromWorld(
  parents: Int16Array, p: Float64Array, q: Float64Array, j: number,
  outT: Float32Array, to: number, outR: Float32Array, ro: number,
): void {
  const par = parents[j];
  const qx = q[4 * j], qy = q[4 * j + 1], qz = q[4 * j + 2], qw = q[4 * j + 3];
  if (par < 0) {
    outT[to] = p[3 * j]; outT[to + 1] = p[3 * j + 1]; outT[to + 2] = p[3 * j + 2];
    outR[ro] = qx; outR[ro + 1] = qy; outR[ro + 2] = qz; outR[ro + 3] = qw;
    return;
  }
  // conj(parent) rotates world offsets into the parent's frame
  const px = -q[4 * par], py = -q[4 * par + 1], pz = -q[4 * par + 2], pw = q[4 * par + 3];
  const dx = p[3 * j] - p[3 * par], dy = p[3 * j + 1] - p[3 * par + 1], dz = p[3 * j + 2] - p[3 * par + 2];
  const tx = 2 * (py * dz - pz * dy), ty = 2 * (pz * dx - px * dz), tz = 2 * (px * dy - py * dx);
  outT[to] = dx + pw * tx + py * tz - pz * ty;
  outT[to + 1] = dy + pw * ty + pz * tx - px * tz;
  outT[to + 2] = dz + pw * tz + px * ty - py * tx;
  // r = conj(parent) * q
  let rx = pw * qx + px * qw + py * qz - pz * qy;
  let ry = pw * qy + py * qw + pz * qx - px * qz;
  let rz = pw * qz + pz * qw + px * qy - py * qx;
  let rw = pw * qw - px * qx - py * qy - pz * qz;
  const len = Math.sqrt(rx * rx + ry * ry + rz * rz + rw * rw) || 1;
  rx /= len; ry /= len; rz /= len; rw /= len;
  if (rw < 0) { rx = -rx; ry = -ry; rz = -rz; rw = -rw; }
  outR[ro] = rx; outR[ro + 1] = ry; outR[ro + 2] = rz; outR[ro + 3] = rw;
}
