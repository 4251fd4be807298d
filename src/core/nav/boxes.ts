/**
 * Box obstacles as flat numbers: each box compiled once into 8 floats
 *   [0] cx  [1] cy  [2] cz  [3] hx  [4] hy  [5] hz  [6] cos(rotationY)  [7] sin(rotationY)
 * (h* are half sizes), so per-frame tests read a Float64Array and never allocate. A point's
 * box-local coordinates are lx = dx cos - dz sin, lz = dx sin + dz cos (dx, dz from the centre),
 * the inverse of the rotation about +Y that the scene's rotationY describes.
 */
import type { NavBoxDef } from './nav-schema.ts';

/** Floats per compiled box. */
export const BOX_STRIDE = 8;

/** Writes box `box` into out at offset (layout above). Bind-time. */
export function compileBox(box: NavBoxDef, out: Float64Array, offset: number): void {
  out[offset] = box.center[0];
  out[offset + 1] = box.center[1];
  out[offset + 2] = box.center[2];
  out[offset + 3] = 0.5 * box.size[0];
  out[offset + 4] = 0.5 * box.size[1];
  out[offset + 5] = 0.5 * box.size[2];
  out[offset + 6] = Math.cos(box.rotationY);
  out[offset + 7] = Math.sin(box.rotationY);
}

/** Compiles a list of boxes (layout above). Bind-time. */
export function compileBoxes(boxes: readonly NavBoxDef[]): Float64Array {
  const out = new Float64Array(BOX_STRIDE * boxes.length);
  for (let i = 0; i < boxes.length; i++) compileBox(boxes[i], out, BOX_STRIDE * i);
  return out;
}

/**
 * Signed horizontal distance from (x, z) to the footprint of compiled box `b` at `o`:
 * negative inside, metres. Allocates: no.
 */
export function boxFootprintDistance(b: Float64Array, o: number, x: number, z: number): number {
  const dx = x - b[o], dz = z - b[o + 2];
  const c = b[o + 6], s = b[o + 7];
  const qx = Math.abs(dx * c - dz * s) - b[o + 3];
  const qz = Math.abs(dx * s + dz * c) - b[o + 5];
  const ox = qx > 0 ? qx : 0, oz = qz > 0 ? qz : 0;
  const outside = Math.sqrt(ox * ox + oz * oz);
  const inside = qx > qz ? qx : qz;
  return outside + (inside < 0 ? inside : 0);
}

/**
 * Pushes (p[o], p[o+2]) out of box `b` at `bo` until it is at least radii[ri] from the
 * footprint; returns true when it moved. Writes into p. The radius is read from an array so
 * that no double is boxed across the call. Allocates: no.
 */
export function pushOutOfBox(b: Float64Array, bo: number, radii: Float64Array, ri: number, p: Float64Array, o: number): boolean {
  const radius = radii[ri];
  const dx = p[o] - b[bo], dz = p[o + 2] - b[bo + 2];
  const c = b[bo + 6], s = b[bo + 7];
  let lx = dx * c - dz * s;
  let lz = dx * s + dz * c;
  const ex = b[bo + 3] + radius, ez = b[bo + 5] + radius;
  if (lx <= -ex || lx >= ex || lz <= -ez || lz >= ez) return false;
  const hx = b[bo + 3], hz = b[bo + 5];
  const cx = lx < -hx ? -hx : lx > hx ? hx : lx;
  const cz = lz < -hz ? -hz : lz > hz ? hz : lz;
  const ddx = lx - cx, ddz = lz - cz;
  const d2 = ddx * ddx + ddz * ddz;
  if (d2 > 0) {
    // Outside the footprint but within the radius: push radially from the nearest point.
    if (d2 >= radius * radius) return false;
    const d = Math.sqrt(d2);
    lx = cx + (ddx / d) * radius;
    lz = cz + (ddz / d) * radius;
  } else {
    // Inside the footprint: leave through the nearest side.
    const px = ex - Math.abs(lx), pz = ez - Math.abs(lz);
    if (px < pz) lx = lx < 0 ? -ex : ex; else lz = lz < 0 ? -ez : ez;
  }
  p[o] = b[bo] + lx * c + lz * s;
  p[o + 2] = b[bo + 2] - lx * s + lz * c;
  return true;
}

/**
 * True when the segment from p[po] to q[qo] (x, z of 3-float points) crosses the footprint of
 * box `b` at `o` grown by grows[gi] metres on each side (a slab test in box-local
 * coordinates). Numbers come in arrays, so no double is boxed across the call. Allocates: no.
 */
export function segmentHitsBox(b: Float64Array, o: number, grows: Float64Array, gi: number, p: Float64Array, po: number, q: Float64Array, qo: number): boolean {
  const grow = grows[gi], x0 = p[po], z0 = p[po + 2], x1 = q[qo], z1 = q[qo + 2];
  const c = b[o + 6], s = b[o + 7];
  const ax = x0 - b[o], az = z0 - b[o + 2], bx = x1 - b[o], bz = z1 - b[o + 2];
  const lx0 = ax * c - az * s, lz0 = ax * s + az * c;
  const dlx = bx * c - bz * s - lx0, dlz = bx * s + bz * c - lz0;
  const hx = b[o + 3] + grow, hz = b[o + 5] + grow;
  let t0 = 0, t1 = 1;
  if (Math.abs(dlx) < 1e-12) { if (lx0 <= -hx || lx0 >= hx) return false; } else {
    let ta = (-hx - lx0) / dlx, tb = (hx - lx0) / dlx;
    if (ta > tb) { const t = ta; ta = tb; tb = t; }
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
    if (t0 >= t1) return false;
  }
  if (Math.abs(dlz) < 1e-12) { if (lz0 <= -hz || lz0 >= hz) return false; } else {
    let ta = (-hz - lz0) / dlz, tb = (hz - lz0) / dlz;
    if (ta > tb) { const t = ta; ta = tb; tb = t; }
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
    if (t0 >= t1) return false;
  }
  return true;
}

/** The 8 corners and 12 triangles of a box (outward faces), appended to pos / idx. Bind-time. */
export function appendBoxTriangles(box: NavBoxDef, pos: number[], idx: number[]): void {
  const b = new Float64Array(BOX_STRIDE);
  compileBox(box, b, 0);
  const base = pos.length / 3;
  for (let k = 0; k < 8; k++) {
    const lx = (k & 1 ? 1 : -1) * b[3], ly = (k & 2 ? 1 : -1) * b[4], lz = (k & 4 ? 1 : -1) * b[5];
    pos.push(b[0] + lx * b[6] + lz * b[7], b[1] + ly, b[2] - lx * b[7] + lz * b[6]);
  }
  // Corner k has bit 0 = +x, bit 1 = +y, bit 2 = +z.
  const quads = [[0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5], [0, 2, 3, 1], [4, 5, 7, 6]];
  for (const [a, c, d, e] of quads) idx.push(base + a, base + c, base + d, base + a, base + d, base + e);
}
