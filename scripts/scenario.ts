/**
 * `npm run scenario -- <scene.json> [--duration S] [--json]`: runs a scene headless in Node,
 * without rendering, at the world's fixed rate, for S simulated seconds (default 600) or until
 * every character with goals has reached its last goal (or failed), and prints SteerBench-style
 * metrics (src/core/nav/nav-metrics.ts). With --json it prints one JSON object:
 *   {"agents":N,"arrived":K,"simSeconds":...,"agentCollisions":C,"obstacleCollisions":O,
 *    "meanTimeToGoalS":...,"meanPathRatio":...,"energy":...,"wallMsPerFrame":...}
 * (the table also shows failures, the largest overlap and the longest path wait). Exit
 * status 0 when every agent arrived, 3 when some did not. The whole world steps (coordinators
 * too), so wallMsPerFrame is the cost of a frame of the scene. Mesh files the environment
 * names are read relative to the scene file (OBJ; glTF needs the asset pipeline).
 */
import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { createDemoClips, createStandardRegistry } from '../src/choreographers/index.ts';
import { readObj, runNavScenario, type NavMeshResolver } from '../src/core/nav/index.ts';
import { validateScene } from '../src/core/scene/index.ts';
import { createWorld } from '../src/core/world/index.ts';
import { initRecast, recastNavigatorFactory } from '../src/nav-recast/index.ts';

function usage(message: string): never {
  console.error(`scenario: ${message}\nusage: npm run scenario -- <scene.json> [--duration S] [--json]`);
  process.exit(2);
}

const args = process.argv.slice(2);
const json = args.includes('--json');
const di = args.indexOf('--duration');
const duration = di >= 0 ? Number(args[di + 1]) : 600;
if (!(duration > 0)) usage('--duration needs a positive number of seconds');
const file = args.find((a, i) => !a.startsWith('--') && (di < 0 || i !== di + 1));
if (!file) usage('no scene file given');

let doc: unknown;
try {
  doc = JSON.parse(readFileSync(file, 'utf8'));
} catch (e) {
  usage(`cannot read ${file}: ${(e as Error).message}`);
}
const registry = createStandardRegistry();
const v = validateScene(doc, registry);
if (!v.ok) {
  for (const d of v.diagnostics) console.error(`${d.code} at ${d.path.join('.')}: ${d.message}`);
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

await initRecast();
const world = createWorld(v.scene, { registry, clips: createDemoClips(), navigation: { navigators: { recast: recastNavigatorFactory }, resolveMesh } });
const nav = world.navigation;
for (const d of nav?.diagnostics ?? []) console.error(`${d.severity} ${d.code} at ${d.path.join('.')}: ${d.message}`);
if (!nav?.layer) {
  console.error('scenario: the scene has no running navigation (no environment, or the build failed)');
  process.exit(1);
}
const m = runNavScenario(nav.layer, { durationS: duration, rate: world.rate, boxes: v.scene.environment?.boxes ?? [], step: () => world.step(1), now: () => performance.now() });
world.dispose();
if (json) {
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
