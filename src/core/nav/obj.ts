/**
 * A small Wavefront OBJ reader for walkable geometry: vertex positions (`v`) and faces (`f`,
 * with `v`, `v/vt`, `v//vn` or `v/vt/vn` corners, negative indices counted from the end),
 * polygons fan-triangulated. Everything else (normals, texture coordinates, groups,
 * materials) is skipped. Expected failures come back as a result, never a throw.
 */
import type { NavTriangles } from './navigator.ts';

/** The result of reading OBJ text. */
export type ObjReadResult =
  | { readonly ok: true; readonly mesh: NavTriangles; readonly nVertices: number; readonly nTriangles: number }
  | { readonly ok: false; readonly line: number; readonly message: string };

/** Growable float/uint buffers (bind-time only). */
function grow<T extends Float32Array | Uint32Array>(a: T, need: number, make: (n: number) => T): T {
  if (need <= a.length) return a;
  const b = make(Math.max(need, a.length * 2));
  b.set(a);
  return b;
}

/** Reads OBJ text into triangles. Allocates: yes (load time). */
export function readObj(text: string): ObjReadResult {
  let pos = new Float32Array(3 * 1024);
  let idx = new Uint32Array(3 * 1024);
  let nv = 0;
  let ni = 0;
  const corners: number[] = [];
  const lines = text.split(/\r?\n/);
  for (let li = 0; li < lines.length; li++) {
    const line = lines[li].trim();
    if (line.length < 2) continue;
    if (line[0] === 'v' && (line[1] === ' ' || line[1] === '\t')) {
      const parts = line.split(/\s+/);
      const x = Number(parts[1]), y = Number(parts[2]), z = Number(parts[3]);
      if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) {
        return { ok: false, line: li + 1, message: `vertex "${line.slice(0, 60)}" is not three finite numbers` };
      }
      pos = grow(pos, 3 * nv + 3, (n) => new Float32Array(n));
      pos[3 * nv] = x; pos[3 * nv + 1] = y; pos[3 * nv + 2] = z;
      nv++;
    } else if (line[0] === 'f' && (line[1] === ' ' || line[1] === '\t')) {
      const parts = line.split(/\s+/);
      corners.length = 0;
      for (let k = 1; k < parts.length; k++) {
        const slash = parts[k].indexOf('/');
        const raw = Number(slash < 0 ? parts[k] : parts[k].slice(0, slash));
        if (!Number.isInteger(raw) || raw === 0) return { ok: false, line: li + 1, message: `face corner "${parts[k]}" is not a vertex index` };
        const i = raw > 0 ? raw - 1 : nv + raw;
        if (i < 0 || i >= nv) return { ok: false, line: li + 1, message: `face corner ${raw} names a vertex that does not exist (${nv} so far)` };
        corners.push(i);
      }
      if (corners.length < 3) return { ok: false, line: li + 1, message: 'a face needs at least three corners' };
      for (let k = 1; k + 1 < corners.length; k++) {
        idx = grow(idx, ni + 3, (n) => new Uint32Array(n));
        idx[ni++] = corners[0]; idx[ni++] = corners[k]; idx[ni++] = corners[k + 1];
      }
    }
  }
  return { ok: true, mesh: { positions: pos.slice(0, 3 * nv), indices: idx.slice(0, ni) }, nVertices: nv, nTriangles: ni / 3 };
}
