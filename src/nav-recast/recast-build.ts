/**
 * Builds a Detour navmesh (solo, tiled or with a tile cache) from the navigation layer's
 * build input with recast-navigation-js. Input is checked first, so an empty or degenerate
 * level, or a voxel grid too large to allocate, gives a diagnostic instead of a WASM abort.
 * Nothing is freed or replaced here: the caller swaps the result in on success, so a failed
 * build leaves the previous navmesh working.
 *
 * Box obstacles: in 'solo' and 'tiled' mode they are rasterized with the ground and the
 * polygons left inside their footprints (their tops, and the ground a tall box encloses) are
 * disabled; in 'tilecache' mode they are tile cache obstacles, which can change at run time.
 */
import { Raw, TileCacheMeshProcess, exportNavMesh, exportTileCache, importNavMesh, importTileCache, type NavMesh, type OffMeshConnectionParams, type TileCache } from '@recast-navigation/core';
import { generateSoloNavMesh, generateTileCache } from '@recast-navigation/generators';
import { diagnostic, type Diagnostic } from '../core/diagnostics/index.ts';
import { generateTiledWithProgress } from './tiled-build.ts';
import { BOX_STRIDE, appendBoxTriangles, boxFootprintDistance, compileBoxes, checkTriangles, type NavBoxDef, type NavBuildInput, type NavBuildParams } from '../core/nav/index.ts';

/** What a successful build holds; the navigator owns it from then on and destroys it. */
export interface RecastBuilt {
  readonly navMesh: NavMesh;
  readonly tileCache?: TileCache;
  readonly meshProcess?: TileCacheMeshProcess;
  readonly polys: number;
  readonly tiles: number;
  readonly buildMs: number;
  readonly fromStored: boolean;
  readonly diagnostics: readonly Diagnostic[];
}

/** The result of a build. */
export type RecastBuildOutcome = { readonly ok: true; readonly built: RecastBuilt } | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/** Most voxel columns a solo build may allocate, and a tiled one. */
const MAX_SOLO_CELLS = 16e6;
const MAX_TILED_CELLS = 400e6;
/** Detour's 32-bit poly refs leave at most 14 bits for tiles. */
const MAX_TILES = 1 << 14;
/** A stored navmesh: 'ADNM', a kind byte (0 navmesh, 1 tile cache), then recast's export. */
const STORE_MAGIC = [0x41, 0x44, 0x4e, 0x4d];

/** Recast's config, in voxels, from the metric build parameters. */
export function recastConfig(p: NavBuildParams) {
  const cs = p.cellSize, ch = p.cellHeight;
  return {
    cs, ch,
    walkableRadius: Math.ceil(p.agentRadius / cs - 1e-9),
    walkableHeight: Math.ceil(p.agentHeight / ch - 1e-9),
    walkableClimb: Math.floor(p.agentMaxClimb / ch + 1e-9),
    walkableSlopeAngle: p.agentMaxSlopeDeg,
    // The generators square these two (they take a size in cells, not an area).
    minRegionArea: Math.sqrt(p.minRegionArea) / cs,
    mergeRegionArea: Math.sqrt(p.mergeRegionArea) / cs,
    maxEdgeLen: p.maxEdgeLength / cs,
    maxSimplificationError: p.maxSimplificationError !== undefined ? p.maxSimplificationError / cs : 1.3,
    maxVertsPerPoly: 6,
    // The generators multiply these by cs and ch.
    detailSampleDist: p.detailSampleDistance / cs,
    detailSampleMaxError: p.detailSampleMaxError / ch,
    tileSize: p.tileSizeVoxels,
  };
}

function bounds(positions: ArrayLike<number>): [[number, number, number], [number, number, number]] {
  const lo: [number, number, number] = [Infinity, Infinity, Infinity], hi: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const v = positions[i + k];
      if (v < lo[k]) lo[k] = v;
      if (v > hi[k]) hi[k] = v;
    }
  }
  return [lo, hi];
}

function offMeshLinks(input: NavBuildInput): OffMeshConnectionParams[] {
  return input.offMeshLinks.map((l, i) => ({
    startPosition: { x: l.start[0], y: l.start[1], z: l.start[2] },
    endPosition: { x: l.end[0], y: l.end[1], z: l.end[2] },
    radius: l.radius, bidirectional: l.bidirectional, area: 0, flags: 1, userId: 1000 + i,
  }));
}

/** Counts tiles and polygons; disables polygons whose centre lies inside a box footprint. */
function survey(navMesh: NavMesh, boxes: readonly NavBoxDef[], climb: number): { tiles: number; polys: number } {
  const compiled = compileBoxes(boxes);
  let tiles = 0, polys = 0;
  for (let t = 0; t < navMesh.getMaxTiles(); t++) {
    const tile = navMesh.getTile(t);
    const header = tile.header();
    if (!header) continue;
    tiles++;
    const n = header.polyCount();
    polys += n;
    if (boxes.length === 0) continue;
    const base = navMesh.getPolyRefBase(tile);
    for (let i = 0; i < n; i++) {
      const poly = tile.polys(i);
      if (poly.getType() === 1) continue;
      const nv = poly.vertCount();
      let x = 0, y = 0, z = 0;
      for (let k = 0; k < nv; k++) {
        const vi = 3 * poly.verts(k);
        x += tile.verts(vi); y += tile.verts(vi + 1); z += tile.verts(vi + 2);
      }
      x /= nv; y /= nv; z /= nv;
      for (let b = 0; b < boxes.length; b++) {
        const o = BOX_STRIDE * b;
        const inY = y >= compiled[o + 1] - compiled[o + 4] - climb && y <= compiled[o + 1] + compiled[o + 4] + climb;
        if (inY && boxFootprintDistance(compiled, o, x, z) < 0) {
          navMesh.setPolyFlags(base + i, 0);
          break;
        }
      }
    }
  }
  return { tiles, polys };
}

/** Wraps recast's export with this project's header. */
export function packStoredNavMesh(navMesh: NavMesh, tileCache: TileCache | undefined): Uint8Array {
  const body = tileCache ? exportTileCache(navMesh, tileCache) : exportNavMesh(navMesh);
  const out = new Uint8Array(5 + body.length);
  out.set(STORE_MAGIC, 0);
  out[4] = tileCache ? 1 : 0;
  out.set(body, 5);
  return out;
}

/** Recast's own set headers: 'MSET' or 'TSET' (as little-endian int32), version 1. */
function looksLikeRecastSet(body: Uint8Array, tileCache: boolean): boolean {
  if (body.length < 12 + 40) return false;
  const view = new DataView(body.buffer, body.byteOffset, body.byteLength);
  const magic = view.getInt32(0, true), version = view.getInt32(4, true), numTiles = view.getInt32(8, true);
  const want = tileCache ? ('T'.charCodeAt(0) << 24) | ('S'.charCodeAt(0) << 16) | ('E'.charCodeAt(0) << 8) | 'T'.charCodeAt(0)
    : ('M'.charCodeAt(0) << 24) | ('S'.charCodeAt(0) << 16) | ('E'.charCodeAt(0) << 8) | 'T'.charCodeAt(0);
  return magic === want && version === 1 && numTiles >= 0 && numTiles <= MAX_TILES * 8;
}

function createMeshProcess(links: OffMeshConnectionParams[]): TileCacheMeshProcess {
  return new TileCacheMeshProcess((params, areas, flags) => {
    for (let i = 0; i < params.polyCount(); i++) {
      areas.set(i, 0);
      flags.set(i, 1);
    }
    // Detour keeps each link in the tile that holds its start point.
    if (links.length > 0) params.setOffMeshConnections(links);
  });
}

/**
 * A box as a tile cache obstacle, grown by the agent radius: the tile cache carves obstacles
 * out of layers that were already eroded, so they need the clearance added here.
 */
export function addTileCacheBox(tileCache: TileCache, b: NavBoxDef, agentRadius: number) {
  const hx = 0.5 * b.size[0] + agentRadius, hz = 0.5 * b.size[2] + agentRadius;
  return tileCache.addBoxObstacle({ x: b.center[0], y: b.center[1], z: b.center[2] }, { x: hx, y: 0.5 * b.size[1], z: hz }, b.rotationY);
}

function addBoxObstacles(tileCache: TileCache, navMesh: NavMesh, input: NavBuildInput): Diagnostic[] {
  const out: Diagnostic[] = [];
  input.boxes.forEach((b, i) => {
    const added = addTileCacheBox(tileCache, b, input.params.agentRadius);
    if (!added.success) out.push(diagnostic('nav/obstacle-failed', ['environment', 'boxes', i], `box obstacle not added (status ${added.status})`));
    // The tile cache queues at most 64 requests: apply them as they come.
    for (let k = 0; k < 1000 && !tileCache.update(navMesh).upToDate; k++) { /* keep applying */ }
  });
  return out;
}

function loadStored(input: NavBuildInput): RecastBuildOutcome | undefined {
  const data = input.stored;
  if (!data) return undefined;
  const isTileCache = data[4] === 1;
  const body = data.subarray(5);
  const headerOk = data.length > 5 && STORE_MAGIC.every((b, i) => data[i] === b) && (data[4] === 0 || data[4] === 1);
  if (!headerOk || !looksLikeRecastSet(body, isTileCache) || isTileCache !== (input.params.mode === 'tilecache')) return undefined;
  const copy = new Uint8Array(body);
  if (isTileCache) {
    const meshProcess = createMeshProcess(offMeshLinks(input));
    const r = importTileCache(copy, meshProcess);
    // Obstacles are not part of the export: add the static boxes again.
    const diagnostics = addBoxObstacles(r.tileCache, r.navMesh, input);
    const { tiles, polys } = survey(r.navMesh, [], 0);
    return { ok: true, built: { navMesh: r.navMesh, tileCache: r.tileCache, meshProcess, tiles, polys, buildMs: 0, fromStored: true, diagnostics } };
  }
  const r = importNavMesh(copy);
  const { tiles, polys } = survey(r.navMesh, input.boxes, input.params.agentMaxClimb);
  return { ok: true, built: { navMesh: r.navMesh, tiles, polys, buildMs: 0, fromStored: true, diagnostics: [] } };
}

/** Builds (or loads the stored) navmesh for `input`. Allocates: yes (build time). */
export function buildRecastNavMesh(input: NavBuildInput): RecastBuildOutcome {
  const diagnostics: Diagnostic[] = [];
  if (input.stored) {
    const stored = loadStored(input);
    if (stored) return stored;
    diagnostics.push(diagnostic('nav/stored-navmesh-invalid', ['environment', 'navmesh'], 'the stored navmesh is not a recast export for this build mode; building from the geometry'));
  }
  const p = input.params;
  const mode = p.mode;
  const pos: number[] = Array.from(input.triangles.positions);
  const idx: number[] = Array.from(input.triangles.indices);
  if (mode !== 'tilecache') for (const b of input.boxes) appendBoxTriangles(b, pos, idx);
  const problems = checkTriangles({ positions: Float32Array.from(pos), indices: Uint32Array.from(idx) });
  if (problems.length > 0) return { ok: false, diagnostics: [...diagnostics, ...problems] };
  const cfg = recastConfig(p);
  const [lo, hi] = bounds(pos);
  const cellsX = Math.ceil((hi[0] - lo[0]) / cfg.cs), cellsZ = Math.ceil((hi[2] - lo[2]) / cfg.cs);
  const cells = cellsX * cellsZ;
  const tiles = Math.ceil(cellsX / cfg.tileSize) * Math.ceil(cellsZ / cfg.tileSize);
  if ((mode === 'solo' && cells > MAX_SOLO_CELLS) || (mode !== 'solo' && (cells > MAX_TILED_CELLS || tiles * (mode === 'tilecache' ? 4 : 1) > MAX_TILES))) {
    return {
      ok: false,
      diagnostics: [...diagnostics, diagnostic('nav/level-too-large', ['environment', 'build'], `a ${cellsX} x ${cellsZ} voxel grid (${tiles} tiles) is too large for mode '${mode}' at cell size ${cfg.cs} m; use a larger cellSize or mode 'tiled'`)],
    };
  }
  if (cellsX < 1 || cellsZ < 1) return { ok: false, diagnostics: [...diagnostics, diagnostic('nav/degenerate-level', ['environment'], 'the level has no horizontal extent')] };
  const links = offMeshLinks(input);
  const progress = input.onProgress ?? (() => undefined);
  progress(0.05, 'checked');
  const t0 = performance.now();
  if (mode === 'tilecache') {
    const meshProcess = createMeshProcess(links);
    const r = generateTileCache(pos, idx, { ...cfg, expectedLayersPerTile: 4, maxObstacles: p.maxObstacles + input.boxes.length, tileCacheMeshProcess: meshProcess });
    if (!r.success) {
      Raw.destroy(meshProcess.raw);
      return { ok: false, diagnostics: [...diagnostics, diagnostic('nav/build-failed', ['environment', 'build'], `tile cache build failed: ${r.error}`)] };
    }
    progress(0.8, 'obstacles');
    diagnostics.push(...addBoxObstacles(r.tileCache, r.navMesh, input));
    const s = survey(r.navMesh, [], 0);
    if (s.polys === 0) {
      r.tileCache.destroy();
      r.navMesh.destroy();
      Raw.destroy(meshProcess.raw);
      return { ok: false, diagnostics: [...diagnostics, diagnostic('nav/build-failed', ['environment', 'build'], 'the navmesh has no polygons (nothing is walkable for an agent of this size)')] };
    }
    progress(1, 'done');
    return { ok: true, built: { navMesh: r.navMesh, tileCache: r.tileCache, meshProcess, ...s, buildMs: performance.now() - t0, fromStored: false, diagnostics } };
  }
  const r = mode === 'solo'
    ? generateSoloNavMesh(pos, idx, { ...cfg, offMeshConnections: links })
    : generateTiledWithProgress(pos, idx, { ...cfg, offMeshConnections: links }, [lo, hi], (done, total) => progress(0.05 + 0.9 * (done / total), 'tiles'));
  if (!r.success) return { ok: false, diagnostics: [...diagnostics, diagnostic('nav/build-failed', ['environment', 'build'], `${mode} navmesh build failed: ${r.error}`)] };
  const s = survey(r.navMesh, input.boxes, p.agentMaxClimb);
  progress(1, 'done');
  if (s.polys === 0) {
    r.navMesh.destroy();
    return { ok: false, diagnostics: [...diagnostics, diagnostic('nav/build-failed', ['environment', 'build'], 'the navmesh has no polygons (nothing is walkable for an agent of this size)')] };
  }
  return { ok: true, built: { navMesh: r.navMesh, ...s, buildMs: performance.now() - t0, fromStored: false, diagnostics } };
}

