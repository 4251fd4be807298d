/**
 * Step 2 of import: the glTF node hierarchy as flat arrays (parents, local TRS in float64),
 * checked to be a forest, and world transforms computed with full 3x4 matrices so that any
 * node scale (Mixamo's 0.01, an armature at 100, a non-uniform one) is honoured exactly.
 */
import type { GLTF } from '@gltf-transform/core';
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { qFromBasis } from '../../core/math/index.ts';

/** The node forest. Layout: t 3, r 4 (x y z w), s 3 floats per node, float64. */
export interface NodeGraph {
  readonly n: number;
  readonly names: readonly (string | undefined)[];
  /** Parent node index or -1. */
  readonly parent: Int32Array;
  readonly children: readonly (readonly number[])[];
  /** Every node once, parents before children (depth-first, in children order). */
  readonly order: Int32Array;
  readonly t: Float64Array;
  readonly r: Float64Array;
  readonly s: Float64Array;
  readonly hasMesh: Uint8Array;
  /** True when some node's scale mirrors (negative determinant). */
  readonly negativeScale: boolean;
}

/** The graph, or why it is not a forest. */
export type NodeGraphResult = { ok: true; graph: NodeGraph } | { ok: false; diagnostics: Diagnostic[] };

function finiteArray(v: unknown, n: number): v is number[] {
  if (!Array.isArray(v) || v.length !== n) return false;
  for (let i = 0; i < n; i++) if (typeof v[i] !== 'number' || !Number.isFinite(v[i])) return false;
  return true;
}

/** Splits a column-major 4x4 matrix into TRS (a negative determinant flips the x scale). */
function decompose(m: readonly number[], t: Float64Array, r: Float64Array, s: Float64Array, i: number): boolean {
  t[3 * i] = m[12]; t[3 * i + 1] = m[13]; t[3 * i + 2] = m[14];
  let sx = Math.sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  const sy = Math.sqrt(m[4] * m[4] + m[5] * m[5] + m[6] * m[6]);
  const sz = Math.sqrt(m[8] * m[8] + m[9] * m[9] + m[10] * m[10]);
  const det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) + m[8] * (m[1] * m[6] - m[2] * m[5]);
  const mirrored = det < 0;
  if (mirrored) sx = -sx;
  s[3 * i] = sx; s[3 * i + 1] = sy; s[3 * i + 2] = sz;
  if (sx === 0 || sy === 0 || sz === 0) {
    r[4 * i] = 0; r[4 * i + 1] = 0; r[4 * i + 2] = 0; r[4 * i + 3] = 1;
  } else {
    qFromBasis(r, 4 * i, m[0] / sx, m[1] / sx, m[2] / sx, m[4] / sy, m[5] / sy, m[6] / sy, m[8] / sz, m[9] / sz, m[10] / sz);
  }
  return mirrored;
}

/** Reads and checks `json.nodes`. Never throws. */
export function buildNodeGraph(json: GLTF.IGLTF): NodeGraphResult {
  const defs = (json.nodes ?? []) as unknown[];
  const n = defs.length;
  const bad = (path: (string | number)[], message: string): NodeGraphResult => ({ ok: false, diagnostics: [diagnostic('import/bad-hierarchy', path, message)] });
  const parent = new Int32Array(n).fill(-1);
  const children: number[][] = [];
  const names: (string | undefined)[] = [];
  const t = new Float64Array(3 * n), r = new Float64Array(4 * n), s = new Float64Array(3 * n);
  const hasMesh = new Uint8Array(n);
  let negativeScale = false;
  for (let i = 0; i < n; i++) {
    const d = defs[i] as GLTF.INode | null;
    if (typeof d !== 'object' || d === null) return bad(['nodes', i], `nodes[${i}] is not an object.`);
    names.push(typeof d.name === 'string' && d.name.length > 0 ? d.name : undefined);
    hasMesh[i] = d.mesh !== undefined ? 1 : 0;
    r[4 * i + 3] = 1; s[3 * i] = 1; s[3 * i + 1] = 1; s[3 * i + 2] = 1;
    if (d.matrix !== undefined) {
      if (!finiteArray(d.matrix, 16)) return { ok: false, diagnostics: [diagnostic('import/bad-transform', ['nodes', i, 'matrix'], `nodes[${i}].matrix is not 16 finite numbers.`)] };
      if (decompose(d.matrix, t, r, s, i)) negativeScale = true;
    } else {
      for (const [key, arr, len] of [['translation', t, 3], ['rotation', r, 4], ['scale', s, 3]] as const) {
        const v = d[key];
        if (v === undefined) continue;
        if (!finiteArray(v, len)) return { ok: false, diagnostics: [diagnostic('import/bad-transform', ['nodes', i, key], `nodes[${i}].${key} is not ${len} finite numbers.`)] };
        for (let k = 0; k < len; k++) arr[len * i + k] = v[k];
      }
      const q = 4 * i;
      const len = Math.sqrt(r[q] * r[q] + r[q + 1] * r[q + 1] + r[q + 2] * r[q + 2] + r[q + 3] * r[q + 3]);
      if (!(len > 1e-6)) return { ok: false, diagnostics: [diagnostic('import/bad-transform', ['nodes', i, 'rotation'], `nodes[${i}].rotation is not a rotation (zero length).`)] };
      for (let k = 0; k < 4; k++) r[q + k] /= len;
      if (s[3 * i] * s[3 * i + 1] * s[3 * i + 2] < 0) negativeScale = true;
    }
    const kids = d.children ?? [];
    if (!Array.isArray(kids)) return bad(['nodes', i, 'children'], `nodes[${i}].children is not an array.`);
    children.push([]);
  }
  for (let i = 0; i < n; i++) {
    const kids = ((defs[i] as GLTF.INode).children ?? []) as unknown[];
    for (const c of kids) {
      if (typeof c !== 'number' || !Number.isInteger(c) || c < 0 || c >= n) return bad(['nodes', i, 'children'], `nodes[${i}] lists child ${String(c)}, which is not a node.`);
      if (c === i) return bad(['nodes', i, 'children'], `nodes[${i}] lists itself as its child.`);
      if (parent[c] !== -1) return bad(['nodes', i, 'children'], `node ${c} has two parents (${parent[c]} and ${i}).`);
      parent[c] = i;
      children[i].push(c);
    }
  }
  // Depth-first from every root; a node never reached sits on a cycle.
  const order = new Int32Array(n);
  let k = 0;
  const stack: number[] = [];
  for (let i = 0; i < n; i++) {
    if (parent[i] !== -1) continue;
    stack.push(i);
    while (stack.length > 0) {
      const v = stack.pop() as number;
      order[k++] = v;
      const kids = children[v];
      for (let c = kids.length - 1; c >= 0; c--) stack.push(kids[c]);
    }
  }
  if (k !== n) return bad(['nodes'], `The node hierarchy has a cycle (${n - k} nodes are their own ancestors).`);
  return { ok: true, graph: { n, names, parent, children, order, t, r, s, hasMesh, negativeScale } };
}

/**
 * World 3x4 matrices (12 floats per node, column-major: x, y, z columns then translation)
 * from local TRS arrays laid out as in {@link NodeGraph}. Writes `out`; computes only the
 * nodes in `order` (parents first). Allocates: no.
 */
export function computeWorldAffine(
  graph: NodeGraph, order: Int32Array, t: Float64Array, r: Float64Array, s: Float64Array, out: Float64Array,
): void {
  const parent = graph.parent;
  for (let oi = 0; oi < order.length; oi++) {
    const i = order[oi];
    const x = r[4 * i], y = r[4 * i + 1], z = r[4 * i + 2], w = r[4 * i + 3];
    const sx = s[3 * i], sy = s[3 * i + 1], sz = s[3 * i + 2];
    // local = [R * diag(s) | t]
    const l0 = (1 - 2 * (y * y + z * z)) * sx, l1 = 2 * (x * y + z * w) * sx, l2 = 2 * (x * z - y * w) * sx;
    const l3 = 2 * (x * y - z * w) * sy, l4 = (1 - 2 * (x * x + z * z)) * sy, l5 = 2 * (y * z + x * w) * sy;
    const l6 = 2 * (x * z + y * w) * sz, l7 = 2 * (y * z - x * w) * sz, l8 = (1 - 2 * (x * x + y * y)) * sz;
    const tx = t[3 * i], ty = t[3 * i + 1], tz = t[3 * i + 2];
    const o = 12 * i;
    const p = parent[i];
    if (p < 0) {
      out[o] = l0; out[o + 1] = l1; out[o + 2] = l2; out[o + 3] = l3; out[o + 4] = l4; out[o + 5] = l5;
      out[o + 6] = l6; out[o + 7] = l7; out[o + 8] = l8; out[o + 9] = tx; out[o + 10] = ty; out[o + 11] = tz;
      continue;
    }
    const q = 12 * p;
    const a0 = out[q], a1 = out[q + 1], a2 = out[q + 2], a3 = out[q + 3], a4 = out[q + 4], a5 = out[q + 5];
    const a6 = out[q + 6], a7 = out[q + 7], a8 = out[q + 8];
    out[o] = a0 * l0 + a3 * l1 + a6 * l2; out[o + 1] = a1 * l0 + a4 * l1 + a7 * l2; out[o + 2] = a2 * l0 + a5 * l1 + a8 * l2;
    out[o + 3] = a0 * l3 + a3 * l4 + a6 * l5; out[o + 4] = a1 * l3 + a4 * l4 + a7 * l5; out[o + 5] = a2 * l3 + a5 * l4 + a8 * l5;
    out[o + 6] = a0 * l6 + a3 * l7 + a6 * l8; out[o + 7] = a1 * l6 + a4 * l7 + a7 * l8; out[o + 8] = a2 * l6 + a5 * l7 + a8 * l8;
    out[o + 9] = a0 * tx + a3 * ty + a6 * tz + out[q + 9];
    out[o + 10] = a1 * tx + a4 * ty + a7 * tz + out[q + 10];
    out[o + 11] = a2 * tx + a5 * ty + a8 * tz + out[q + 11];
  }
}

/**
 * The rotation part of world matrix `i` (scale and shear removed by Gram-Schmidt), as a
 * quaternion written into `out` at `o`. A mirrored matrix loses its mirror. Allocates: no.
 */
export function worldRotation(world: Float64Array, i: number, out: Float64Array, o: number): void {
  const m = 12 * i;
  let xx = world[m], xy = world[m + 1], xz = world[m + 2];
  let len = Math.sqrt(xx * xx + xy * xy + xz * xz) || 1;
  xx /= len; xy /= len; xz /= len;
  let yx = world[m + 3], yy = world[m + 4], yz = world[m + 5];
  const d = yx * xx + yy * xy + yz * xz;
  yx -= d * xx; yy -= d * xy; yz -= d * xz;
  len = Math.sqrt(yx * yx + yy * yy + yz * yz) || 1;
  yx /= len; yy /= len; yz /= len;
  const zx = xy * yz - xz * yy, zy = xz * yx - xx * yz, zz = xx * yy - xy * yx;
  qFromBasis(out, o, xx, xy, xz, yx, yy, yz, zx, zy, zz);
}
