/**
 * `npm run bench -- crowd [--json] [--seconds S] [--latency F]`: the navigation layer over the recast
 * navigator (Detour crowd, avoidance quality 'high') for 150, 500, 1000 and 2000 agents in a
 * plaza with box obstacles. Every second a sixth of the agents get new random targets, all
 * in the same frame; the layer's path queue spreads those requests over frames (each is
 * answered within F frames, default 15; --latency 1 shows the burst unspread). Reports the median and 95th percentile of the time of one
 * navigation update (queue, steering, Detour, overlap pass, bookkeeping) after 2 s of warm-up,
 * the slowest update,
 * and the median of Detour's crowd update alone. Seeded: the same run every time.
 */
import { NavEnvironmentSchema, createNavLayer, collectWalkableGeometry, defaultCharacterNav, type NavEnvironmentDef, type Navigator } from '../src/core/nav/index.ts';
import { createRng, type Rng } from '../src/core/world/index.ts';
import { createRecastNavigator, initRecast } from '../src/nav-recast/index.ts';
import { quantile } from './util.ts';

/** The plaza: a square sized for n agents (about 0.2 per square metre), with seeded box obstacles. */
export function plazaEnvironment(n: number): NavEnvironmentDef {
  const half = Math.ceil(Math.sqrt(n / 0.2) / 2);
  const rng = createRng(77);
  const boxes = [];
  const nBoxes = Math.round((half * half) / 60);
  for (let k = 0; k < nBoxes; k++) {
    boxes.push({ center: [rng.range(-half + 4, half - 4), 1, rng.range(-half + 4, half - 4)], size: [rng.range(0.6, 3), 2, rng.range(0.6, 3)], rotationY: rng.range(0, 3.14) });
  }
  return NavEnvironmentSchema.parse({ ground: { min: [-half, -half], max: [half, half] }, boxes, build: { mode: 'tiled', cellSize: 0.25, tileSizeVoxels: 64 }, crowd: { avoidanceQuality: 'high', maxAgents: n } });
}

function randomPoint(nav: Navigator, rng: Rng, half: number, out: Float64Array): number[] {
  for (;;) {
    const p = [rng.range(-half + 1, half - 1), 0, rng.range(-half + 1, half - 1)];
    if (nav.nearestPoint(p, 0.3, out)) return [out[0], out[1], out[2]];
  }
}

interface Row { n: number; medianMs: number; p95Ms: number; maxMs: number; detourMedianMs: number; maxPathsPerFrame: number; maxPathWaitFrames: number; maxOverlap: number }

function benchOne(n: number, seconds: number, latencyFrames: number): Row {
  const env = plazaEnvironment(n);
  const half = env.ground!.max[0];
  const nav = createRecastNavigator();
  const built = nav.build({ triangles: collectWalkableGeometry(env).triangles, ground: env.ground, boxes: env.boxes, offMeshLinks: [], params: env.build, crowd: env.crowd, maxAgents: n, maxAgentRadius: 0.5 });
  if (!built.ok) throw new Error(`[crowd] plaza build failed: ${built.diagnostics[0].message}`);
  // Time Detour's update alone by wrapping the navigator's step.
  const detourMs: number[] = [];
  const timed: Navigator = Object.create(nav);
  timed.step = (clock) => { const t0 = performance.now(); nav.step(clock); detourMs.push(performance.now() - t0); };
  const layer = createNavLayer(timed, n, { pathQueue: { latencyFrames, minPerFrame: 4 } });
  const rng = createRng(1234 + n);
  const tmp = new Float64Array(3);
  const spec = defaultCharacterNav();
  for (let i = 0; i < n; i++) {
    const at = randomPoint(nav, rng, half, tmp);
    layer.addAgent({ id: `a${i}`, position: at, ...spec, goals: [randomPoint(nav, rng, half, tmp)] });
  }
  const rate = 60, warm = 2 * rate, frames = warm + seconds * rate;
  const updateMs: number[] = [];
  let maxPaths = 0, cursor = 0;
  const clock = { dt: 1 / rate, frame: 0, time: 0 };
  for (let f = 0; f < frames; f++) {
    if (f % rate === 0) {
      // A sixth of the agents, all in this frame: the burst the path queue spreads out.
      for (let k = 0; k < Math.ceil(n / 6); k++) { layer.setGoals(cursor, [randomPoint(nav, rng, half, tmp)]); cursor = (cursor + 1) % n; }
    }
    clock.frame = f; clock.time = f / rate;
    const t0 = performance.now();
    layer.step(clock);
    const ms = performance.now() - t0;
    if (f >= warm) { updateMs.push(ms); maxPaths = Math.max(maxPaths, layer.lastPathsServed); }
  }
  const u = updateMs.sort((a, b) => a - b), d = detourMs.slice(warm).sort((a, b) => a - b);
  const r3 = (x: number) => Math.round(x * 1000) / 1000;
  const row = { n, medianMs: r3(quantile(u, 0.5)), p95Ms: r3(quantile(u, 0.95)), maxMs: r3(u[u.length - 1]), detourMedianMs: r3(quantile(d, 0.5)), maxPathsPerFrame: maxPaths, maxPathWaitFrames: layer.maxPathWaitFrames, maxOverlap: r3(layer.lastOverlap) };
  layer.dispose();
  nav.destroy();
  return row;
}

/** Runs the bench. */
export async function run(args: string[]): Promise<void> {
  const json = args.includes('--json');
  const si = args.indexOf('--seconds');
  const seconds = si >= 0 ? Number(args[si + 1]) : 8;
  const li = args.indexOf('--latency');
  const latency = li >= 0 ? Number(args[li + 1]) : 15;
  await initRecast();
  const rows: Row[] = [];
  const sizes = [150, 500, 1000, 2000];
  for (const n of sizes) rows.push(benchOne(n, seconds, latency));
  console.log('agents  median ms  p95 ms  p95/median  max ms  detour median ms  paths/frame max  path wait max');
  for (const r of rows) {
    console.log(`${String(r.n).padEnd(7)} ${r.medianMs.toFixed(2).padStart(9)}  ${r.p95Ms.toFixed(2).padStart(6)}  ${(r.p95Ms / r.medianMs).toFixed(2).padStart(10)}  ${r.maxMs.toFixed(2).padStart(6)}  ${r.detourMedianMs.toFixed(2).padStart(16)}  ${String(r.maxPathsPerFrame).padStart(15)}  ${String(r.maxPathWaitFrames).padStart(13)}`);
  }
  if (json) console.log(JSON.stringify({ bench: 'crowd', rows }));
}
