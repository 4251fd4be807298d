/**
 * `npm run bench -- fullstack [--json] [--frames F] [--warmup W] [--sizes 150,500,1000,2000] [--workers 0,1,2]`:
 * the full step of issue 7 in Node worker_threads: navigation (Recast, Detour crowd) and
 * behavior (30 Hz, a `wander` personal tree on every character) on the main thread, the
 * default character type's whole pose graph on every character in K pose workers (poses in
 * shared memory: runtime/workers' split world; 0 workers: everything in one thread, the
 * runtime's fallback without cross-origin isolation), with gaze active on half of the characters
 * (index % 2 === 0) and reach on a quarter (index % 4 === 1), both re-aimed every 30 frames
 * through the character's Body. Scene: bench/fullstack-scene.ts (one character per 4 m^2).
 *
 * Per size and worker count: W warm-up frames (default 120), then F measured frames (default
 * 300 for N <= 1000 and 180 above); per frame the wall time of `sim.step(1)` (median, p99)
 * and the split world's stage times (navigation, pose stage: hand-over to the last worker's
 * done). The pose-stage speedup is its median at 1 worker over that at 2 (N = 1000). Bytes
 * per character: `process.memoryUsage().rss` after the warm-up and a gc (every thread and
 * WASM memory included), the least-squares slope over N for each worker count. Each row
 * (a size and a worker count) runs in a fresh Node process with the same flags, so its rss is
 * that world's alone (`--row N,K` runs one row here and prints it).
 */
import { spawnSync } from 'node:child_process';
import { performance } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import { setTimeout as sleep } from 'node:timers/promises';
import { jsonPath } from '../src/core/diagnostics/index.ts';
import { createSceneSimulation, loadStandardEnv, validateSceneDocument, worldSceneOf, type SceneSimulation } from '../src/runtime/scene/index.ts';
import { createSplitWorld, type SplitWorld } from '../src/runtime/workers/index.ts';
import { spawnNodePoseWorker } from '../src/runtime/workers/spawn-node.ts';
import { fullstackScene } from './fullstack-scene.ts';
import defaultType from '../public/assets/character-types/default.json' with { type: 'json' };
import wanderTree from '../public/assets/behavior/trees/wander.json' with { type: 'json' };
import wanderStepTree from '../public/assets/behavior/trees/wander-step.json' with { type: 'json' };
import { option, quantile } from './util.ts';

const TREES: Record<string, unknown> = { wander: wanderTree, 'wander-step': wanderStepTree };

/** The bars of issue 7. */
const BAR_MEDIAN_1000_MS = 8;
const BAR_SPEEDUP_1000 = 1.8;
const BAR_BYTES_PER_CHAR = 16 * 1024;
const BAR_P99_2000_MS = 16.7;

interface Row {
  n: number; workers: number; medianMs: number; p99Ms: number; poseMedianMs: number; navMedianMs: number;
  /** Not in the JSON: the rest of the frame, the memory, and what the characters were doing. */
  absorbMedianMs: number; restMedianMs: number; checkpointMs: number; rss: number; rssGrowth: number; walking: number; gazing: number; reaching: number; diagnostics: number; setupS: number;
}

/** Least-squares slope of y over x. */
function slope(xs: readonly number[], ys: readonly number[]): number {
  const m = xs.length;
  if (m < 2) return NaN;
  const mx = xs.reduce((a, b) => a + b, 0) / m, my = ys.reduce((a, b) => a + b, 0) / m;
  let sxy = 0, sxx = 0;
  for (let i = 0; i < m; i++) { sxy += (xs[i] - mx) * (ys[i] - my); sxx += (xs[i] - mx) ** 2; }
  return sxy / sxx;
}

const gc = (): void => { (globalThis as { gc?: () => void }).gc?.(); };

/** Gaze on index % 2 === 0, reach on index % 4 === 1, (re-)aimed every 30 frames (staggered by index). */
function drive(sim: SceneSimulation, ids: readonly string[], frame: number): void {
  for (let i = 0; i < ids.length; i++) {
    const gaze = i % 2 === 0, reach = i % 4 === 1;
    if ((!gaze && !reach) || (frame + i) % 30 !== 0) continue;
    const body = (sim.character(ids[i]) as NonNullable<ReturnType<SceneSimulation['character']>>).body;
    const root = body.character.root, p = root.position;
    const s = Math.sin(root.heading), c = Math.cos(root.heading);
    const problems = gaze
      // 3 m ahead, 1 m to the side, at eye height
      ? body.start('GazeAt', { target: [p[0] + 3 * s + c, p[1] + 1.6, p[2] + 3 * c - s] })
      // 0.45 m ahead and 0.3 m to the side, at chest height (as the choreographers bench's `full`)
      : body.start('ReachFor', { target: [p[0] + 0.45 * s - 0.3 * c, p[1] + 1.15, p[2] + 0.45 * c + 0.3 * s] });
    if (problems.length > 0) throw new Error(`[fullstack] ${ids[i]}: ${problems[0].code}: ${problems[0].message}`);
  }
}

async function benchOne(n: number, workers: number, warmup: number, frames: number, env: Awaited<ReturnType<typeof loadStandardEnv>>): Promise<Row> {
  const doc = fullstackScene(n, { characterType: defaultType, trees: (ids) => ids.map((id) => TREES[id]) });
  const v = validateSceneDocument(doc, env.validation);
  if (!v.ok) throw new Error(`[fullstack] invalid scene: ${v.diagnostics.slice(0, 3).map((d) => `${d.code} at ${jsonPath(d.path)}: ${d.message}`).join('; ')}`);
  const ids = v.scene.characters.map((c) => c.id);
  gc();
  const rssBefore = process.memoryUsage().rss;
  const t0 = performance.now();
  // 0 workers: the one-thread simulation (the runtime's fallback without cross-origin isolation).
  // Checkpoints are timed once below instead of landing in some measured frames.
  const split: SplitWorld | undefined = workers > 0 ? await createSplitWorld(worldSceneOf(v.scene), env.simulation, { workers, spawn: spawnNodePoseWorker, checkpointEvery: 0 }) : undefined;
  let sim: SceneSimulation | undefined;
  try {
    sim = createSceneSimulation(v.scene, v.library, env.simulation, split);
    const world = sim.world;
    for (const d of world.navigation?.diagnostics ?? []) if (d.severity === 'error') throw new Error(`[fullstack] navigation: ${d.code}: ${d.message}`);
    const setupS = (performance.now() - t0) / 1000;
    let f = 0;
    for (; f < warmup; f++) { drive(sim, ids, f); sim.step(1); }
    gc();
    await sleep(50);
    gc();
    const rss = process.memoryUsage().rss;
    const wall = new Float64Array(frames), pose = new Float64Array(frames), nav = new Float64Array(frames), absorb = new Float64Array(frames), rest = new Float64Array(frames);
    for (let k = 0; k < frames; k++, f++) {
      drive(sim, ids, f);
      const a = performance.now();
      sim.step(1);
      wall[k] = performance.now() - a;
      if (split) { nav[k] = split.stageMs[0]; pose[k] = split.stageMs[1]; absorb[k] = split.stageMs[2]; } else { nav[k] = NaN; pose[k] = NaN; absorb[k] = NaN; }
      rest[k] = wall[k] - nav[k] - pose[k] - absorb[k];
    }
    // What the characters were doing at the end (a sanity check that the work is there).
    let walking = 0, gazing = 0, reaching = 0;
    for (const c of world.characters) {
      const vel = c.root.velocity;
      if (Math.hypot(vel[0], vel[2]) > 0.2) walking++;
      const g = c.coordinator.status('gaze'), r = c.coordinator.status('reach');
      if (g !== undefined && g !== 'idle') gazing++;
      if (r !== undefined && r !== 'idle') reaching++;
    }
    // One checkpoint (each worker snapshots its coordinators and posts a clone; the split world takes one every 600 frames by default).
    let checkpointMs = NaN;
    if (split) { const c0 = performance.now(); split.checkpoint(); checkpointMs = performance.now() - c0; }
    for (const s of [wall, pose, nav, absorb, rest]) s.sort();
    const r3 = (x: number) => Math.round(x * 1000) / 1000;
    return {
      n, workers, medianMs: r3(quantile(wall, 0.5)), p99Ms: r3(quantile(wall, 0.99)), poseMedianMs: r3(quantile(pose, 0.5)), navMedianMs: r3(quantile(nav, 0.5)),
      absorbMedianMs: r3(quantile(absorb, 0.5)), restMedianMs: r3(quantile(rest, 0.5)), rss, rssGrowth: rss - rssBefore, walking, gazing, reaching, diagnostics: sim.diagnostics().length, setupS, checkpointMs: r3(checkpointMs),
    };
  } finally {
    if (sim) sim.dispose(); else split?.dispose();
    gc();
    await sleep(300); // let the terminated workers' isolates and WASM memories go
  }
}

const pass = (ok: boolean): string => (ok ? 'PASS' : 'FAIL');

/** Runs the benchmark; prints a table and, with --json, one JSON line. */
const ROW_PREFIX = 'FULLSTACK-ROW ';

/**
 * Runs one row in a fresh Node process (same flags), so that its rss holds that world alone:
 * nothing an earlier size left behind. Returns the row it prints.
 */
function runRowInChild(n: number, workers: number, warmup: number, frames: number): Row {
  const script = fileURLToPath(new URL('./run.ts', import.meta.url));
  const r = spawnSync(process.execPath, [...process.execArgv, script, 'fullstack', '--row', `${n},${workers}`, '--warmup', String(warmup), '--frames', String(frames)], {
    encoding: 'utf8', maxBuffer: 64 * 1024 * 1024, stdio: ['ignore', 'pipe', 'inherit'],
  });
  const line = r.stdout.split('\n').find((l) => l.startsWith(ROW_PREFIX));
  if (r.status !== 0 || line === undefined) throw new Error(`[fullstack] row n=${n} workers=${workers} failed (exit ${r.status}): ${r.stdout.slice(-2000)}`);
  // NaN (no stage times in one thread) travels as null in JSON
  return JSON.parse(line.slice(ROW_PREFIX.length), (_k, v: unknown) => (v === null ? NaN : v)) as Row;
}

export async function run(args: string[]): Promise<void> {
  const json = args.includes('--json');
  const framesOpt = option(args, '--frames', '');
  const warmup = Number(option(args, '--warmup', '120'));
  const sizes = option(args, '--sizes', '150,500,1000,2000').split(',').map(Number);
  const workerCounts = option(args, '--workers', '0,1,2').split(',').map(Number);
  const rowOpt = option(args, '--row', '');
  if (rowOpt !== '') {
    // One row in this process (the parent runs each row in a fresh one): print it as JSON.
    const [n, w] = rowOpt.split(',').map(Number);
    const frames = framesOpt !== '' ? Number(framesOpt) : n <= 1000 ? 300 : 180;
    const row = await benchOne(n, w, warmup, frames, await loadStandardEnv());
    console.log(`${ROW_PREFIX}${JSON.stringify(row)}`);
    return;
  }
  const rows: Row[] = [];
  const started = performance.now();
  for (const n of sizes) {
    const frames = framesOpt !== '' ? Number(framesOpt) : n <= 1000 ? 300 : 180;
    for (const w of workerCounts) {
      const row = runRowInChild(n, w, warmup, frames);
      rows.push(row);
      if (!json) console.error(`  [fullstack] n=${n} workers=${w}: ${frames} frames, median ${row.medianMs} ms (setup ${row.setupS.toFixed(1)} s)`);
    }
  }
  const totalS = (performance.now() - started) / 1000;

  console.log(`fullstack: ${rows.length} runs in ${totalS.toFixed(0)} s, warm-up ${warmup} frames; times in ms per 60 Hz frame (wall of sim.step(1))`);
  console.log('    n  workers  median    p99  nav med  pose med  absorb med  rest med  ckpt ms  rss MiB  +MiB  walking  gazing  reaching  diags');
  for (const r of rows) {
    console.log(`${String(r.n).padStart(5)}  ${String(r.workers).padStart(7)}  ${r.medianMs.toFixed(2).padStart(6)}  ${r.p99Ms.toFixed(2).padStart(5)}  ${r.navMedianMs.toFixed(2).padStart(7)}  ${r.poseMedianMs.toFixed(2).padStart(8)}  ${r.absorbMedianMs.toFixed(2).padStart(10)}  ${r.restMedianMs.toFixed(2).padStart(8)}  ${r.checkpointMs.toFixed(1).padStart(7)}  ${(r.rss / 2 ** 20).toFixed(0).padStart(7)}  ${(r.rssGrowth / 2 ** 20).toFixed(0).padStart(4)}  ${String(r.walking).padStart(7)}  ${String(r.gazing).padStart(6)}  ${String(r.reaching).padStart(8)}  ${String(r.diagnostics).padStart(5)}`);
  }
  console.log('(pose = roots to shared memory, the workers\' frame, their replies; rest = behavior at 30 Hz, props and balls; walking/gazing/reaching: characters doing so at the last frame)');

  const find = (n: number, w: number) => rows.find((r) => r.n === n && r.workers === w);
  const slopes = workerCounts.map((w) => {
    const rs = rows.filter((r) => r.workers === w);
    return { workers: w, bytes: slope(rs.map((r) => r.n), rs.map((r) => r.rss)), growth: slope(rs.map((r) => r.n), rs.map((r) => r.rssGrowth)) };
  });
  const kib = (b: number) => (Number.isFinite(b) ? `${(b / 1024).toFixed(1)} KiB per character` : 'n/a (one size)');
  for (const s of slopes) console.log(`rss slope over N, ${s.workers} worker${s.workers === 1 ? '' : 's'}: ${kib(s.bytes)} (cross-check, slope of the growth over the run (+MiB): ${kib(s.growth)})`);
  // The bar's figure: the configuration the bars are about (2 workers), else the first.
  const memSlope = slopes.find((s) => s.workers === 2) ?? slopes[0];
  const bytesPerChar = Number.isFinite(memSlope?.bytes) ? Math.round(memSlope.bytes) : null;
  const p1 = find(1000, 1), p2 = find(1000, 2);
  const speedupAt1000 = p1 && p2 && p2.poseMedianMs > 0 ? Math.round((p1.poseMedianMs / p2.poseMedianMs) * 1000) / 1000 : null;
  const m1000 = p2?.medianMs, p2000 = find(2000, 2)?.p99Ms;

  console.log('');
  console.log('bar                                          measured         result');
  const bar = (name: string, measured: string, ok: boolean | null) => console.log(`${name.padEnd(44)} ${measured.padEnd(16)} ${ok === null ? 'n/a' : pass(ok)}`);
  bar(`N=1000, 2 workers: median < ${BAR_MEDIAN_1000_MS} ms`, m1000 === undefined ? '-' : `${m1000.toFixed(2)} ms`, m1000 === undefined ? null : m1000 < BAR_MEDIAN_1000_MS);
  bar(`N=1000: pose-stage speedup 1->2 >= ${BAR_SPEEDUP_1000}`, speedupAt1000 === null ? '-' : `${speedupAt1000.toFixed(2)}x`, speedupAt1000 === null ? null : speedupAt1000 >= BAR_SPEEDUP_1000);
  bar(`bytes/char (rss slope, ${memSlope?.workers ?? '-'} w) <= 16 KiB`, bytesPerChar === null ? '-' : `${(bytesPerChar / 1024).toFixed(1)} KiB`, bytesPerChar === null ? null : bytesPerChar <= BAR_BYTES_PER_CHAR);
  bar(`N=2000, 2 workers: p99 < ${BAR_P99_2000_MS} ms (stretch)`, p2000 === undefined ? '-' : `${p2000.toFixed(2)} ms`, p2000 === undefined ? null : p2000 < BAR_P99_2000_MS);

  if (json) {
    console.log(JSON.stringify({
      bench: 'fullstack',
      rows: rows.map(({ n, workers, medianMs, p99Ms, poseMedianMs, navMedianMs }) => ({ n, workers, medianMs, p99Ms, poseMedianMs, navMedianMs })),
      speedupAt1000, bytesPerChar,
    }));
  }
}
