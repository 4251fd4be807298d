/**
 * nav.html: builds a tiled navmesh in a module Web Worker (src/nav-recast/navmesh-worker.ts)
 * from an inline level (ground and boxes), shows "building navmesh: tile k of n" as the worker
 * reports, then the polygon count and the build time. `window.__navProgress` records every
 * progress text shown and `window.__navResult` the outcome, for e2e/nav-build.spec.ts.
 */
import { NavEnvironmentSchema, appendBoxTriangles, collectWalkableGeometry, type NavEnvironmentDef } from '../../core/nav/index.ts';
import { createNavWorkerClient, type NavWorkerBuildInput, type NavWorkerPort } from '../../nav-recast/navmesh-worker-protocol.ts';

/** What the page reports when the build ends. */
export interface NavPageResult {
  readonly ok: boolean;
  readonly polys: number;
  readonly tiles: number;
  readonly buildMs: number;
  readonly wallMs: number;
  readonly storedBytes: number;
  readonly diagnostics: readonly string[];
}

declare global {
  interface Window {
    __navProgress?: string[];
    __navResult?: NavPageResult;
  }
}

/** The level: a 40 x 24 m ground with a few boxes, built in 32-voxel tiles (about 100 tiles). */
const level: NavEnvironmentDef = NavEnvironmentSchema.parse({
  ground: { min: [-20, -12], max: [20, 12] },
  boxes: [
    { center: [0, 1, 0], size: [2, 2, 10] },
    { center: [-10, 1, 5], size: [4, 2, 2] },
    { center: [10, 1, -5], size: [3, 2, 3], rotationY: 0.6 },
  ],
  build: { mode: 'tiled', tileSizeVoxels: 32 },
});

/** The tile count the worker's tiled build will report (same bounds and grid as recast-build.ts). */
function expectedTiles(env: NavEnvironmentDef, positions: Float32Array): number {
  const pos = Array.from(positions), idx: number[] = [];
  for (const b of env.boxes) appendBoxTriangles(b, pos, idx);
  let x0 = Infinity, x1 = -Infinity, z0 = Infinity, z1 = -Infinity;
  for (let i = 0; i < pos.length; i += 3) {
    x0 = Math.min(x0, pos[i]); x1 = Math.max(x1, pos[i]);
    z0 = Math.min(z0, pos[i + 2]); z1 = Math.max(z1, pos[i + 2]);
  }
  const cs = env.build.cellSize, ts = env.build.tileSizeVoxels;
  return Math.ceil(Math.ceil((x1 - x0) / cs) / ts) * Math.ceil(Math.ceil((z1 - z0) / cs) / ts);
}

/** The progress text for one worker report (tiled builds map 0.05..0.95 to tiles 0..n). */
export function progressText(fraction: number, stage: string, tiles: number): string {
  if (stage === 'tiles') {
    const k = Math.min(tiles, Math.max(1, Math.round(((fraction - 0.05) / 0.9) * tiles)));
    return `building navmesh: tile ${k} of ${tiles}`;
  }
  return `building navmesh: ${stage} (${Math.round(fraction * 100)}%)`;
}

async function main(): Promise<void> {
  const bar = document.getElementById('nav-progress') as HTMLProgressElement;
  const status = document.getElementById('nav-status') as HTMLElement;
  const result = document.getElementById('nav-result') as HTMLElement;
  const shown: string[] = [];
  window.__navProgress = shown;
  const triangles = collectWalkableGeometry(level).triangles;
  const tiles = expectedTiles(level, triangles.positions);
  const input: NavWorkerBuildInput = {
    triangles, ground: level.ground, boxes: level.boxes, offMeshLinks: level.offMeshLinks,
    params: level.build, crowd: level.crowd, maxAgents: 8, maxAgentRadius: 0.5,
  };
  const worker = new Worker(new URL('../../nav-recast/navmesh-worker.ts', import.meta.url), { type: 'module' });
  worker.addEventListener('error', (e) => {
    status.dataset.state = 'error';
    status.textContent = `navmesh worker failed: ${e.message}`;
  });
  // A Worker is such a port; its onmessage takes a full MessageEvent, hence the cast.
  const client = createNavWorkerClient(worker as unknown as NavWorkerPort);
  status.dataset.state = 'building';
  status.textContent = 'building navmesh: starting the worker';
  const t0 = performance.now();
  const r = await client.build(input, (fraction, stage) => {
    const text = progressText(fraction, stage, tiles);
    bar.value = fraction;
    status.textContent = text;
    if (shown[shown.length - 1] !== text) shown.push(text);
  });
  const wallMs = performance.now() - t0;
  client.dispose();
  const out: NavPageResult = r.ok
    ? { ok: true, polys: r.stats.polys, tiles: r.stats.tiles, buildMs: r.stats.buildMs, wallMs, storedBytes: r.stored.byteLength, diagnostics: r.diagnostics.map((d) => d.code) }
    : { ok: false, polys: 0, tiles: 0, buildMs: 0, wallMs, storedBytes: 0, diagnostics: r.diagnostics.map((d) => `${d.code}: ${d.message}`) };
  window.__navResult = out;
  bar.value = 1;
  status.dataset.state = out.ok ? 'done' : 'failed';
  status.textContent = out.ok ? 'navmesh built' : 'navmesh build failed';
  result.textContent = out.ok
    ? `${out.polys} polygons in ${out.tiles} tiles, built in ${out.buildMs.toFixed(1)} ms (${out.wallMs.toFixed(0)} ms with the worker start), ${out.storedBytes} bytes stored`
    : out.diagnostics.join('; ');
}

void main();
