/**
 * `npm run scenario -- <scene.json> [--frames N --hash] [--duration S] [--json]`: runs a
 * scene document headless in Node, without rendering, at the world's fixed rate, behavior
 * included (src/runtime/scene: createSceneSimulation over the standard environment).
 *
 * With --frames N (default 600 with --hash), it runs N frames and, with --hash, prints the
 * pose hash (DESIGN.md section 8, 8 hex digits) as its last line.
 *
 * Otherwise it is the navigation scenario runner: it runs for S simulated seconds (default
 * 600) or until every character with goals has reached its last goal (or failed) and prints
 * SteerBench-style metrics (src/core/nav/nav-metrics.ts). With --json it prints one JSON object:
 *   {"agents":N,"arrived":K,"simSeconds":...,"agentCollisions":C,"obstacleCollisions":O,
 *    "meanTimeToGoalS":...,"meanPathRatio":...,"energy":...,"wallMsPerFrame":...}
 * (the table also shows failures, the largest overlap and the longest path wait). Exit
 * status 0 when every agent arrived, 3 when some did not.
 *
 * --workers K runs the coordinators in K pose workers (worker_threads; src/runtime/workers),
 * navigation and behavior on the main thread; 0 (the default) runs everything in one thread.
 * Both give the same hash.
 * Mesh files the environment names are read relative to the scene file (OBJ; glTF needs
 * the asset pipeline). A scene that fails validation exits 1 with its diagnostics.
 */
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { jsonPath } from '../src/core/diagnostics/index.ts';
import { readObj, runNavScenario, type NavMeshResolver } from '../src/core/nav/index.ts';
import { createSceneSimulation, loadStandardEnv, validateSceneDocument, worldSceneOf } from '../src/runtime/scene/index.ts';
import { createSplitWorld } from '../src/runtime/workers/index.ts';
import { spawnNodePoseWorker } from '../src/runtime/workers/spawn-node.ts';

const USAGE = 'usage: npm run scenario -- <scene.json> [--frames N] [--hash] [--workers K] [--duration S] [--json]';
function usage(message: string): never {
  console.error(`scenario: ${message}\n${USAGE}`);
  process.exit(2);
}

let parsed;
try {
  parsed = parseArgs({
    allowPositionals: true,
    options: { frames: { type: 'string' }, hash: { type: 'boolean', default: false }, workers: { type: 'string' }, duration: { type: 'string' }, json: { type: 'boolean', default: false } },
  });
} catch (e) {
  usage((e as Error).message);
}
const { values, positionals } = parsed;
const file = positionals[0];
if (file === undefined) usage('no scene file given');
const count = (name: string, text: string | undefined, fallback: number): number => {
  const n = text === undefined ? fallback : Number(text);
  if (!Number.isInteger(n) || n < 0) usage(`--${name} needs a whole number, not "${text}"`);
  return n;
};
const workers = count('workers', values.workers, 0);
const duration = values.duration === undefined ? 600 : Number(values.duration);
if (!(duration > 0)) usage('--duration needs a positive number of seconds');

let doc: unknown;
try {
  doc = JSON.parse(readFileSync(file, 'utf8'));
} catch (e) {
  usage(`cannot read ${file}: ${(e as Error).message}`);
}
const env = await loadStandardEnv();
const v = validateSceneDocument(doc, env.validation);
if (!v.ok) {
  for (const d of v.diagnostics) console.error(`${d.code} at ${jsonPath(d.path)}: ${d.message}`);
  process.exit(1);
}
const base = dirname(resolve(file));
const resolveMesh: NavMeshResolver = (src, format) => {
  if (format !== 'obj') return { error: 'only OBJ files are read headless (glTF meshes need the asset pipeline)' };
  try {
    const r = readObj(readFileSync(resolve(base, src), 'utf8'));
    return r.ok ? r.mesh : { error: `line ${r.line}: ${r.message}` };
  } catch (e) {
    return { error: (e as Error).message };
  }
};
const simEnv = { ...env.simulation, navigation: { ...env.simulation.navigation, resolveMesh } };
const split = workers > 0 ? await createSplitWorld(worldSceneOf(v.scene), simEnv, { workers, spawn: spawnNodePoseWorker }) : undefined;
const sim = createSceneSimulation(v.scene, v.library, simEnv, split);
const nav = sim.world.navigation;
for (const d of nav?.diagnostics ?? []) console.error(`${d.severity} ${d.code} at ${jsonPath(d.path)}: ${d.message}`);

if (values.hash || values.frames !== undefined) {
  const frames = count('frames', values.frames, 600);
  const t0 = performance.now();
  sim.step(frames);
  const ms = performance.now() - t0;
  for (const d of sim.diagnostics()) console.error(`${d.severity} ${d.code} at ${jsonPath(d.path)}: ${d.message}`);
  const hash = sim.poseHash();
  sim.dispose();
  const mode = split ? `${split.workers} pose worker${split.workers === 1 ? '' : 's'}` : 'one thread';
  console.log(`scenario ${file}: ${frames} frames, ${v.scene.characters.length} characters, ${(ms / Math.max(frames, 1)).toFixed(3)} ms per frame, ${mode}`);
  if (values.hash) console.log(hash.toString(16).padStart(8, '0'));
} else {
  if (!nav?.layer) {
    console.error('scenario: the scene has no running navigation (no environment, or the build failed); use --frames N to just run it');
    process.exit(1);
  }
  const world = sim.world;
  const m = runNavScenario(nav.layer, { durationS: duration, rate: world.rate, boxes: v.scene.environment?.boxes ?? [], step: () => sim.step(1), now: () => performance.now() });
  sim.dispose();
  if (values.json) {
    // Exactly the fields issue 5 names, in its order (the table shows the extra ones too).
    const { agents, arrived, simSeconds, agentCollisions, obstacleCollisions, meanTimeToGoalS, meanPathRatio, energy, wallMsPerFrame } = m;
    console.log(JSON.stringify({ agents, arrived, simSeconds, agentCollisions, obstacleCollisions, meanTimeToGoalS, meanPathRatio, energy, wallMsPerFrame }));
  } else {
    const rows: [string, string][] = [
      ['agents', `${m.agents}`], ['arrived', `${m.arrived}`], ['failed', `${m.failed}`], ['simulated', `${m.simSeconds.toFixed(2)} s`],
      ['agent collisions', `${m.agentCollisions}`], ['obstacle collisions', `${m.obstacleCollisions}`],
      ['mean time to goal', `${m.meanTimeToGoalS.toFixed(2)} s`], ['mean path ratio', m.meanPathRatio.toFixed(3)],
      ['energy (per agent)', `${m.energy.toFixed(1)} J/kg`], ['largest overlap', `${(100 * m.maxOverlap).toFixed(1)} % of the radii sum`],
      ['longest path wait', `${m.maxPathWaitFrames} frames`], ['wall time', `${m.wallMsPerFrame.toFixed(3)} ms per frame`],
    ];
    console.log(`scenario ${file}`);
    for (const [k, val] of rows) console.log(`  ${k.padEnd(22)} ${val}`);
  }
  process.exitCode = m.arrived === m.agents ? 0 : 3;
}
