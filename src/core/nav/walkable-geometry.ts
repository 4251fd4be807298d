/**
 * The scene's walkable geometry as one triangle soup: the ground rectangle and every mesh
 * (inline OBJ text, or a file the host resolves), scaled and placed. Box obstacles stay apart
 * (each navigator treats them its own way: the recast one rasterizes them or adds them to
 * its tile cache). Problems come back as diagnostics; nothing throws.
 */
import { diagnostic, type Diagnostic } from '../diagnostics/index.ts';
import type { NavTriangles } from './navigator.ts';
import type { NavEnvironmentDef, NavMeshSourceDef } from './nav-schema.ts';
import { readObj } from './obj.ts';

/**
 * Resolves a mesh file reference to triangles (the host reads files: Node reads them from
 * disk relative to the scene, a page fetches them or parses glTF). Returns an error message
 * when it cannot.
 */
export type NavMeshResolver = (src: string, format: 'obj' | 'gltf') => NavTriangles | { readonly error: string };

/** The triangles and what went wrong on the way. */
export interface WalkableGeometry {
  readonly triangles: NavTriangles;
  readonly diagnostics: readonly Diagnostic[];
}

function formatOf(m: NavMeshSourceDef): 'obj' | 'gltf' {
  if (m.format) return m.format;
  if (m.src && /\.(gltf|glb)$/i.test(m.src)) return 'gltf';
  return 'obj';
}

function meshTriangles(m: NavMeshSourceDef, i: number, resolve: NavMeshResolver | undefined, diags: Diagnostic[]): NavTriangles | undefined {
  const path = ['environment', 'meshes', i];
  if (m.obj !== undefined) {
    const r = readObj(m.obj);
    if (!r.ok) {
      diags.push(diagnostic('nav/mesh-unreadable', [...path, 'obj'], `inline OBJ, line ${r.line}: ${r.message}`));
      return undefined;
    }
    return r.mesh;
  }
  const src = m.src ?? '';
  if (!resolve) {
    diags.push(diagnostic('nav/mesh-unresolved', [...path, 'src'], `no mesh resolver was given to load "${src}"`));
    return undefined;
  }
  const got = resolve(src, formatOf(m));
  if ('error' in got) {
    diags.push(diagnostic('nav/mesh-unreadable', [...path, 'src'], `"${src}": ${got.error}`));
    return undefined;
  }
  return got;
}

/** Gathers the ground and the meshes of `env` into one triangle soup. Allocates: yes (load time). */
export function collectWalkableGeometry(env: NavEnvironmentDef, resolve?: NavMeshResolver): WalkableGeometry {
  const diags: Diagnostic[] = [];
  const parts: { t: NavTriangles; scale: number; offset: readonly number[] }[] = [];
  if (env.ground) {
    const [x0, z0] = env.ground.min, [x1, z1] = env.ground.max, y = env.ground.y;
    if (!(x1 > x0) || !(z1 > z0)) {
      diags.push(diagnostic('nav/degenerate-level', ['environment', 'ground'], `the ground rectangle [${x0}, ${z0}]..[${x1}, ${z1}] has no area`));
    } else {
      // Winding: the normal cross(v1 - v0, v2 - v0) points up (+Y), as Recast expects.
      parts.push({
        t: { positions: Float32Array.of(x0, y, z0, x1, y, z0, x1, y, z1, x0, y, z1), indices: Uint32Array.of(0, 2, 1, 0, 3, 2) },
        scale: 1, offset: [0, 0, 0],
      });
    }
  }
  env.meshes.forEach((m, i) => {
    const t = meshTriangles(m, i, resolve, diags);
    if (t) parts.push({ t, scale: m.scale, offset: m.position });
  });
  let nv = 0, ni = 0;
  for (const p of parts) { nv += p.t.positions.length; ni += p.t.indices.length; }
  const positions = new Float32Array(nv);
  const indices = new Uint32Array(ni);
  let vo = 0, io = 0;
  for (const p of parts) {
    const base = vo / 3;
    for (let k = 0; k < p.t.positions.length; k++) positions[vo + k] = p.t.positions[k] * p.scale + p.offset[k % 3];
    for (let k = 0; k < p.t.indices.length; k++) indices[io + k] = p.t.indices[k] + base;
    vo += p.t.positions.length;
    io += p.t.indices.length;
  }
  return { triangles: { positions, indices }, diagnostics: diags };
}

/**
 * Checks triangles before they reach a native builder, so bad data gives a diagnostic and
 * never a WASM abort: indices in range, finite positions, at least one triangle with area,
 * a bounded extent. Returns the problems found (empty when the soup is fit to build).
 */
export function checkTriangles(t: NavTriangles, maxExtent = 100000): Diagnostic[] {
  const nv = t.positions.length / 3;
  if (t.indices.length < 3 || nv < 3) return [diagnostic('nav/empty-level', ['environment'], 'the level has no walkable triangles (no ground and no meshes)')];
  if (t.indices.length % 3 !== 0 || t.positions.length % 3 !== 0) return [diagnostic('nav/degenerate-level', ['environment'], 'positions or indices are not a multiple of 3 long')];
  for (let i = 0; i < t.positions.length; i++) {
    const v = t.positions[i];
    if (!Number.isFinite(v) || Math.abs(v) > maxExtent) return [diagnostic('nav/degenerate-level', ['environment'], `vertex ${Math.floor(i / 3)} is not finite or lies beyond ${maxExtent} m`)];
  }
  let hasArea = false;
  for (let i = 0; i < t.indices.length; i += 3) {
    const a = t.indices[i], b = t.indices[i + 1], c = t.indices[i + 2];
    if (a >= nv || b >= nv || c >= nv) return [diagnostic('nav/degenerate-level', ['environment'], `triangle ${i / 3} names vertex ${Math.max(a, b, c)} of ${nv}`)];
    if (!hasArea) {
      const p = t.positions;
      const ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
      const vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
      const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      if (nx * nx + ny * ny + nz * nz > 1e-12) hasArea = true;
    }
  }
  if (!hasArea) return [diagnostic('nav/degenerate-level', ['environment'], 'every triangle of the level has zero area')];
  return [];
}
