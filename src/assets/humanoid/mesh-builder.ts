/**
 * A small skinned-mesh builder: surfaces made of rings of points (tubes, ellipsoids), each
 * ring with a colour and joint influences, closed by pole fans. `build()` keeps the four
 * strongest influences per vertex, normalizes them to sum 1, orients every surface outwards
 * and computes smooth vertex normals (area-weighted, averaged over coincident vertices of
 * one surface, so a colour seam made of two rings at one place does not show as a crease).
 */
import type { V3 } from './proportions.ts';

/** A linear-light RGB colour, 0..1 per channel. */
export type Rgb = readonly [number, number, number];

/** Joint influences of a vertex: `[jointIndex, weight]` pairs, weights not yet normalized. */
export type Influences = readonly (readonly [number, number])[];

/** One ring of a surface: its points in order around it, a colour and influences. */
export interface Ring {
  readonly points: readonly V3[];
  readonly color: Rgb;
  /** One set for the whole ring, or one per point. */
  readonly influences: Influences | readonly Influences[];
}

/** Options of {@link MeshBuilder.surface}. */
export interface SurfaceOptions {
  /** A point that closes the first ring with a fan (a dome when it lies off the ring's plane). */
  readonly startPole?: V3;
  /** A point that closes the last ring with a fan. */
  readonly endPole?: V3;
  /** Orient the triangles towards the centroid instead (the inner side of a shell). */
  readonly inward?: boolean;
  /**
   * Smoothing group: surfaces of one named group share normals where their vertices
   * coincide (a seamless join); by default each surface is its own group.
   */
  readonly group?: string;
}

/** The built mesh, flat typed arrays ready for glTF attributes. */
export interface SkinnedMeshData {
  /** 3 floats per vertex, metres, model space at rest. */
  readonly positions: Float32Array;
  /** 3 floats per vertex, unit length. */
  readonly normals: Float32Array;
  /** 3 floats per vertex, linear RGB. */
  readonly colors: Float32Array;
  /** 4 joint indices per vertex (unused slots 0 with weight 0). */
  readonly joints: Uint8Array;
  /** 4 weights per vertex, summing to 1, strongest first. */
  readonly weights: Float32Array;
  /** Triangle list, counter-clockwise seen from outside. */
  readonly indices: Uint16Array;
}

/** Accumulates surfaces; {@link MeshBuilder.build} turns them into {@link SkinnedMeshData}. */
export class MeshBuilder {
  private readonly positions: number[] = [];
  private readonly colors: number[] = [];
  private readonly influences: Influences[] = [];
  private readonly groups: number[] = [];
  private readonly indices: number[] = [];
  private nGroups = 0;
  private readonly named = new Map<string, number>();

  /** Number of vertices so far. */
  get vertexCount(): number {
    return this.groups.length;
  }

  private vertex(p: V3, color: Rgb, inf: Influences, group: number): number {
    this.positions.push(p[0], p[1], p[2]);
    this.colors.push(color[0], color[1], color[2]);
    this.influences.push(inf);
    this.groups.push(group);
    return this.groups.length - 1;
  }

  /**
   * Adds a surface through `rings` (each ring the same number of points, at least 3), joining
   * consecutive rings with quads and closing the ends with the given poles. Its triangles are
   * oriented outwards (away from the surface's centroid; inwards with `inward`) whichever way
   * the rings run.
   */
  surface(rings: readonly Ring[], options: SurfaceOptions = {}): void {
    const nSeg = rings[0].points.length;
    if (nSeg < 3 || rings.some((r) => r.points.length !== nSeg)) throw new Error('[humanoid] every ring of a surface needs the same number (>= 3) of points');
    const group = this.groupId(options.group);
    const first = this.vertexCount;
    const tris: number[] = [];
    const base: number[] = [];
    for (const ring of rings) {
      base.push(this.vertexCount);
      for (let k = 0; k < nSeg; k++) {
        const inf = isPerPoint(ring.influences) ? ring.influences[k] : ring.influences;
        this.vertex(ring.points[k], ring.color, inf, group);
      }
    }
    for (let i = 0; i + 1 < rings.length; i++) {
      for (let k = 0; k < nSeg; k++) {
        const k1 = (k + 1) % nSeg;
        const a = base[i] + k, b = base[i] + k1, c = base[i + 1] + k, d = base[i + 1] + k1;
        tris.push(a, b, c, b, d, c);
      }
    }
    if (options.startPole) {
      const ring = rings[0];
      const pole = this.vertex(options.startPole, ring.color, averageInfluences(ring.influences), group);
      for (let k = 0; k < nSeg; k++) tris.push(base[0] + ((k + 1) % nSeg), base[0] + k, pole);
    }
    if (options.endPole) {
      const last = rings.length - 1;
      const ring = rings[last];
      const pole = this.vertex(options.endPole, ring.color, averageInfluences(ring.influences), group);
      for (let k = 0; k < nSeg; k++) tris.push(base[last] + k, base[last] + ((k + 1) % nSeg), pole);
    }
    if (this.facesInward(tris, first) !== (options.inward ?? false)) {
      for (let t = 0; t < tris.length; t += 3) {
        const swap = tris[t + 1];
        tris[t + 1] = tris[t + 2];
        tris[t + 2] = swap;
      }
    }
    for (const i of tris) this.indices.push(i);
  }

  private groupId(name: string | undefined): number {
    if (name === undefined) return this.nGroups++;
    let id = this.named.get(name);
    if (id === undefined) {
      id = this.nGroups++;
      this.named.set(name, id);
    }
    return id;
  }

  /** True when the triangles' normals point, on balance, towards the centroid of their vertices. */
  private facesInward(tris: readonly number[], first: number): boolean {
    const P = this.positions;
    let cx = 0, cy = 0, cz = 0;
    const n = this.vertexCount - first;
    for (let v = first; v < this.vertexCount; v++) {
      cx += P[3 * v]; cy += P[3 * v + 1]; cz += P[3 * v + 2];
    }
    cx /= n; cy /= n; cz /= n;
    let sum = 0;
    for (let t = 0; t < tris.length; t += 3) {
      const a = 3 * tris[t], b = 3 * tris[t + 1], c = 3 * tris[t + 2];
      const ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
      const vx = P[c] - P[a], vy = P[c + 1] - P[a + 1], vz = P[c + 2] - P[a + 2];
      const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      const mx = (P[a] + P[b] + P[c]) / 3 - cx, my = (P[a + 1] + P[b + 1] + P[c + 1]) / 3 - cy, mz = (P[a + 2] + P[b + 2] + P[c + 2]) / 3 - cz;
      sum += nx * mx + ny * my + nz * mz;
    }
    return sum < 0;
  }

  /** Finishes the mesh. Throws when it has more vertices than 16-bit indices address. */
  build(): SkinnedMeshData {
    const n = this.vertexCount;
    if (n > 65535) throw new Error(`[humanoid] ${n} vertices do not fit 16-bit indices`);
    const positions = Float32Array.from(this.positions);
    const colors = Float32Array.from(this.colors);
    const joints = new Uint8Array(4 * n);
    const weights = new Float32Array(4 * n);
    for (let v = 0; v < n; v++) writeInfluences(this.influences[v], joints, weights, 4 * v);
    const normals = computeNormals(positions, this.indices, this.groups);
    return { positions, normals, colors, joints, weights, indices: Uint16Array.from(this.indices) };
  }
}

function isPerPoint(inf: Influences | readonly Influences[]): inf is readonly Influences[] {
  return inf.length > 0 && Array.isArray(inf[0][0]);
}

function averageInfluences(inf: Influences | readonly Influences[]): Influences {
  if (!isPerPoint(inf)) return inf;
  const out: [number, number][] = [];
  for (const set of inf) for (const [j, w] of set) out.push([j, w / inf.length]);
  return out;
}

/**
 * Writes the four strongest of `inf` (duplicates merged, ties to the lower joint index)
 * into `joints` and `weights` at `o`, normalized so the four float32 weights sum to 1.
 */
function writeInfluences(inf: Influences, joints: Uint8Array, weights: Float32Array, o: number): void {
  const merged = new Map<number, number>();
  for (const [j, w] of inf) if (w > 0) merged.set(j, (merged.get(j) ?? 0) + w);
  const sorted = [...merged].sort((a, b) => b[1] - a[1] || a[0] - b[0]).slice(0, 4);
  if (sorted.length === 0) throw new Error('[humanoid] a vertex has no joint influence');
  let sum = 0;
  for (const [, w] of sorted) sum += w;
  let rest = 0;
  for (let s = 1; s < sorted.length; s++) {
    joints[o + s] = sorted[s][0];
    weights[o + s] = Math.fround(sorted[s][1] / sum);
    rest += weights[o + s];
  }
  joints[o] = sorted[0][0];
  weights[o] = Math.fround(1 - rest);
}

/** Area-weighted vertex normals, then averaged over coincident vertices of one group. */
function computeNormals(P: Float32Array, indices: readonly number[], groups: readonly number[]): Float32Array {
  const n = groups.length;
  const acc = new Float64Array(3 * n);
  for (let t = 0; t < indices.length; t += 3) {
    const a = 3 * indices[t], b = 3 * indices[t + 1], c = 3 * indices[t + 2];
    const ux = P[b] - P[a], uy = P[b + 1] - P[a + 1], uz = P[b + 2] - P[a + 2];
    const vx = P[c] - P[a], vy = P[c + 1] - P[a + 1], vz = P[c + 2] - P[a + 2];
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    for (const i of [a, b, c]) {
      acc[i] += nx; acc[i + 1] += ny; acc[i + 2] += nz;
    }
  }
  const byPlace = new Map<string, number[]>();
  for (let v = 0; v < n; v++) {
    const key = `${groups[v]}:${Math.round(P[3 * v] * 1e5)}:${Math.round(P[3 * v + 1] * 1e5)}:${Math.round(P[3 * v + 2] * 1e5)}`;
    const list = byPlace.get(key);
    if (list) list.push(v);
    else byPlace.set(key, [v]);
  }
  const out = new Float32Array(3 * n);
  for (const list of byPlace.values()) {
    let x = 0, y = 0, z = 0;
    for (const v of list) {
      x += acc[3 * v]; y += acc[3 * v + 1]; z += acc[3 * v + 2];
    }
    const len = Math.sqrt(x * x + y * y + z * z);
    const s = len > 0 ? 1 / len : 0;
    for (const v of list) {
      out[3 * v] = len > 0 ? x * s : 0;
      out[3 * v + 1] = len > 0 ? y * s : 1;
      out[3 * v + 2] = len > 0 ? z * s : 0;
    }
  }
  return out;
}

/**
 * Points of a superellipse ring around `center` in the plane spanned by unit vectors `u`
 * and `v`: `u * ru * c(θ) + v * rv * s(θ)` for θ = 2πk/n, where c and s are cos and sin
 * raised to 2/exponent (keeping sign). Exponent 2 gives an ellipse, 4 a rounded box. For n
 * divisible by 4 the ring passes exactly through ±u·ru and ±v·rv.
 */
export function ringPoints(center: V3, u: V3, v: V3, ru: number, rv: number, n: number, exponent = 2): V3[] {
  const out: V3[] = [];
  const p = 2 / exponent;
  for (let k = 0; k < n; k++) {
    const theta = (2 * Math.PI * k) / n;
    const c = exactTrig(k, n, 'cos') ?? Math.cos(theta);
    const s = exactTrig(k, n, 'sin') ?? Math.sin(theta);
    const a = Math.sign(c) * Math.abs(c) ** p * ru;
    const b = Math.sign(s) * Math.abs(s) ** p * rv;
    out.push([center[0] + u[0] * a + v[0] * b, center[1] + u[1] * a + v[1] * b, center[2] + u[2] * a + v[2] * b]);
  }
  return out;
}

/** cos or sin of 2πk/n exactly at the quarter turns (0, ±1), undefined elsewhere. */
function exactTrig(k: number, n: number, which: 'cos' | 'sin'): number | undefined {
  if ((4 * k) % n !== 0) return undefined;
  const quarter = (4 * k) / n;
  const cos = [1, 0, -1, 0][quarter];
  const sin = [0, 1, 0, -1][quarter];
  return which === 'cos' ? cos : sin;
}

/**
 * Weights along a chain of joints: `stops` in increasing `at` (a coordinate along the
 * chain, metres); the first stop's joint owns everything before the second stop, and each
 * later joint takes over with a smoothstep from `at - half` to `at + half`. The weights sum to 1.
 */
export function chainInfluences(x: number, stops: readonly { readonly joint: number; readonly at: number; readonly half: number }[]): Influences {
  const f = stops.map((s, i) => (i === 0 ? 1 : smoothstep(s.at - s.half, s.at + s.half, x)));
  const out: [number, number][] = [];
  for (let i = 0; i < stops.length; i++) {
    let w = f[i];
    for (let k = i + 1; k < stops.length; k++) w *= 1 - f[k];
    if (w > 1e-4) out.push([stops[i].joint, w]);
  }
  return out;
}

function smoothstep(a: number, b: number, x: number): number {
  if (x <= a) return 0;
  if (x >= b) return 1;
  const t = (x - a) / (b - a);
  return t * t * (3 - 2 * t);
}
