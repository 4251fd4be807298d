/**
 * A skeleton prepared for shape analysis: rest world positions (float64), children lists,
 * subtree sizes and reaches, and the ancestor queries the bone mapping checks with.
 * Bind-time only: allocates.
 */
import { computeWorldTransforms, type SkeletonDef } from '../../core/skeleton/index.ts';

/**
 * Rigs with more joints than this are mapped by declaration and names only: the shape
 * analysis costs joints x depth, and no humanoid needs thousands of joints.
 */
export const MAX_SHAPE_JOINTS = 2048;

/** Analysis view of a skeleton. */
export interface Rig {
  readonly skeleton: SkeletonDef;
  readonly n: number;
  readonly parents: Int16Array;
  readonly names: readonly string[];
  /** Rest world positions, 3 per joint. */
  readonly w: Float64Array;
  readonly children: readonly (readonly number[])[];
  /** Joints in the subtree, the joint included. */
  readonly count: Int32Array;
  /** Farthest distance from the joint to any joint of its subtree (0 on rigs over {@link MAX_SHAPE_JOINTS}). */
  readonly reach: Float64Array;
  /** Parent links from the root. */
  readonly depth: Int32Array;
  /** Diagonal of the rest pose's bounding box (0 for a single joint). */
  readonly size: number;
}

/** Builds the analysis view. */
export function createRig(skeleton: SkeletonDef): Rig {
  const n = skeleton.parents.length;
  const wt = new Float32Array(3 * n), wr = new Float32Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, skeleton.restR, wt, wr);
  const w = Float64Array.from(wt);
  const children: number[][] = [];
  for (let j = 0; j < n; j++) children.push([]);
  for (let j = 0; j < n; j++) if (skeleton.parents[j] >= 0) children[skeleton.parents[j]].push(j);
  const count = new Int32Array(n).fill(1);
  for (let j = n - 1; j >= 0; j--) if (skeleton.parents[j] >= 0) count[skeleton.parents[j]] += count[j];
  const reach = new Float64Array(n);
  const depth = new Int32Array(n);
  for (let j = 0; j < n; j++) depth[j] = skeleton.parents[j] >= 0 ? depth[skeleton.parents[j]] + 1 : 0;
  for (let j = 0; j < n && n <= MAX_SHAPE_JOINTS; j++) {
    // every joint pushes its distance up to each ancestor (n * depth, fine at bind time)
    for (let a = skeleton.parents[j]; a >= 0; a = skeleton.parents[a]) {
      const d = dist(w, j, a);
      if (d > reach[a]) reach[a] = d;
    }
  }
  let lo0 = Infinity, lo1 = Infinity, lo2 = Infinity, hi0 = -Infinity, hi1 = -Infinity, hi2 = -Infinity;
  for (let j = 0; j < n; j++) {
    lo0 = Math.min(lo0, w[3 * j]); hi0 = Math.max(hi0, w[3 * j]);
    lo1 = Math.min(lo1, w[3 * j + 1]); hi1 = Math.max(hi1, w[3 * j + 1]);
    lo2 = Math.min(lo2, w[3 * j + 2]); hi2 = Math.max(hi2, w[3 * j + 2]);
  }
  const size = n > 0 ? Math.sqrt((hi0 - lo0) ** 2 + (hi1 - lo1) ** 2 + (hi2 - lo2) ** 2) : 0;
  return { skeleton, n, parents: skeleton.parents, names: skeleton.jointNames, w, children, count, reach, depth, size };
}

/** Distance between the rest positions of joints a and b. */
export function dist(w: Float64Array, a: number, b: number): number {
  const dx = w[3 * a] - w[3 * b], dy = w[3 * a + 1] - w[3 * b + 1], dz = w[3 * a + 2] - w[3 * b + 2];
  return Math.sqrt(dx * dx + dy * dy + dz * dz);
}

/** True when a is a strict ancestor of b. */
export function isAncestor(rig: Rig, a: number, b: number): boolean {
  if (a < 0 || b < 0 || rig.depth[a] >= rig.depth[b]) return false;
  let p = b;
  while (rig.depth[p] > rig.depth[a]) p = rig.parents[p];
  return p === a;
}

/** Marks the strict descendants of joint a (one pass, parents first). */
export function descendantsOf(rig: Rig, a: number): Uint8Array {
  const out = new Uint8Array(rig.n);
  for (let j = a + 1; j < rig.n; j++) {
    const p = rig.parents[j];
    if (p === a || (p >= 0 && out[p])) out[j] = 1;
  }
  return out;
}

/** The lowest common ancestor of the joints (each counts as its own ancestor), or -1. */
export function commonAncestor(rig: Rig, joints: readonly number[]): number {
  if (joints.length === 0) return -1;
  let path: number[] = [];
  for (let p = joints[0]; p >= 0; p = rig.parents[p]) path.push(p);
  for (let k = 1; k < joints.length; k++) {
    const mine = new Set<number>();
    for (let p = joints[k]; p >= 0; p = rig.parents[p]) mine.add(p);
    path = path.filter((p) => mine.has(p));
  }
  return path.length > 0 ? path[0] : -1;
}

/** Farthest distance from joint `from` to any joint in the subtree of its child `child`. */
export function reachThrough(rig: Rig, from: number, child: number): number {
  let best = 0;
  const stack = [child];
  while (stack.length > 0) {
    const v = stack.pop() as number;
    best = Math.max(best, dist(rig.w, from, v));
    for (const c of rig.children[v]) stack.push(c);
  }
  return best;
}

/** Unit vector from a to b in `out` (zero when they coincide); returns the length. */
export function direction(w: Float64Array, a: number, b: number, out: Float64Array): number {
  const dx = w[3 * b] - w[3 * a], dy = w[3 * b + 1] - w[3 * a + 1], dz = w[3 * b + 2] - w[3 * a + 2];
  const len = Math.sqrt(dx * dx + dy * dy + dz * dz);
  if (len > 0) { out[0] = dx / len; out[1] = dy / len; out[2] = dz / len; } else { out[0] = 0; out[1] = 0; out[2] = 0; }
  return len;
}

/** Mean rest position of a joint's subtree (the joint included), written into `out`. */
export function subtreeCentroid(rig: Rig, j: number, out: Float64Array): void {
  let x = 0, y = 0, z = 0, k = 0;
  const stack = [j];
  while (stack.length > 0) {
    const v = stack.pop() as number;
    x += rig.w[3 * v]; y += rig.w[3 * v + 1]; z += rig.w[3 * v + 2]; k++;
    for (const c of rig.children[v]) stack.push(c);
  }
  out[0] = x / k; out[1] = y / k; out[2] = z / k;
}
