// node --import tsx scripts/behavior-log.ts --seed 7 [--frames 1200]
// Runs the Figure 7 conversation headless (issue 6, determinism across processes): two real
// characters (Rapier, built-in clips, the default character type, the simple navigator)
// wander on a personal tree; a time trigger at 2 s starts the conversation (meet, face,
// alternate gestures). At 14 s (frame 840) a ball is thrown at ann from 4 m to her -x side;
// a hit is an impulse on her Body and a 'hit' message whose trigger starts a Flinch event.
// After the given number of 60 Hz frames (default 1200) it prints one JSON object:
//   {"seed":7,"frames":1200,"poseHash":123,"roots":[...],"balls":{...},"log":[...the scheduler log...],
//    "actors":{"ann":[...task log...]},"diagnostics":[]}
// Simulated time only; every random draw comes from the seed. Exit codes: 0 ran, 2 bad usage.
import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { createBuiltinClips } from '../src/assets/clips/index.ts';
import { createActor, createWorldBody, type WorldBody } from '../src/behavior/body/index.ts';
import { createBallWorld, deliverHits } from '../src/behavior/props/index.ts';
import { createScheduler } from '../src/behavior/scheduler/index.ts';
import { createNodeRegistry, validateBehaviorTree, type BehaviorTreeDef, type TreeNodeDef } from '../src/behavior/tree/index.ts';
import { createStandardRegistry, loadRapier } from '../src/choreographers/index.ts';
import { CapabilityBindingsSchema } from '../src/core/character/index.ts';
import { createClipLibrary } from '../src/core/clip/index.ts';
import { createReferenceHumanoid } from '../src/core/skeleton/index.ts';
import { createWorld } from '../src/core/world/index.ts';

const { values } = parseArgs({ options: { seed: { type: 'string' }, frames: { type: 'string', default: '1200' } } });
const seed = Number(values.seed), frames = Number(values.frames);
if (!Number.isInteger(seed) || seed < 0 || !Number.isInteger(frames) || frames < 1 || frames > 100_000) {
  console.error('usage: node --import tsx scripts/behavior-log.ts --seed N [--frames 1200]');
  process.exit(2);
}

const registry = createNodeRegistry();
function tree(id: string, root: TreeNodeDef, params: Record<string, unknown> = {}): BehaviorTreeDef {
  const v = validateBehaviorTree({ kind: 'behavior-tree', schemaVersion: 1, id, params, root }, { registry });
  if (!v.ok) throw new Error(`${id}: ${v.diagnostics.map((d) => d.message).join('; ')}`);
  return v.tree;
}
const actor = { type: 'actor' };
const gest = (who: string): TreeNodeDef => ({ type: 'weightedSelector', args: { weights: [1, 1, 1] }, children: ['wave', 'shrug', 'nod'].map((name) => ({ type: 'gesture', args: { name, actor: who } })) });
const pair = (type: string, a: string, b: string): TreeNodeDef => ({ type: 'parallel', args: { policy: 'all' }, children: [{ type, args: { target: a, actor: '$a' } }, { type, args: { target: b, actor: '$b' } }] });
const library = {
  wander: tree('wander', { type: 'loop', children: [{ type: 'weightedSelector', children: [[1.5, 0, 1.5], [-1.5, 0, 1.5], [0, 0, -1.5], [1.5, 0, -1.5]].map((target) => ({ type: 'goTo', args: { target } })) }] }),
  conversation: tree('conversation', { type: 'sequence', children: [pair('goTo', '$meetA', '$meetB'), pair('face', '$b', '$a'),
    { type: 'loop', args: { count: '$turns' }, children: [{ type: 'sequence', children: [gest('$a'), gest('$b')] }] }] },
  { a: actor, b: actor, meetA: { type: 'point' }, meetB: { type: 'point' }, turns: { type: 'number', default: 2 } }),
  flinch: tree('flinch', { type: 'sequence', children: [{ type: 'wait', args: { duration: 0.3 } }, { type: 'gesture', args: { name: 'shrug', actor: '$actor' } }] },
    { actor, point: { type: 'point' }, impulse: { type: 'point' } }),
};

const defaultType = JSON.parse(readFileSync(new URL('../public/assets/character-types/default.json', import.meta.url), 'utf8')) as { id: string; capabilities: unknown };
const bindings = CapabilityBindingsSchema.parse(defaultType.capabilities);
const places: Record<string, [number, number, number]> = { ann: [-2, 0, 0], bob: [2, 0, 0] };
const scene = {
  seed,
  environment: { navigator: 'simple', ground: { min: [-10, -10], max: [10, 10] } },
  characterTypes: [defaultType],
  characters: Object.entries(places).map(([id, position]) => ({ id, type: defaultType.id, position, heading: 0, nav: { goals: [] } })),
};
const rapier = await loadRapier();
const world = createWorld(scene, { registry: createStandardRegistry({ rapier }), clips: createClipLibrary(createBuiltinClips(createReferenceHumanoid())), poseKernel: 'js' });
const scheduler = createScheduler({ registry, library, seed });
const actors: Record<string, ReturnType<typeof createActor>> = {};
const bodies: Record<string, WorldBody> = {};
for (const id of Object.keys(places)) {
  const body = createWorldBody(world, id, bindings);
  bodies[id] = body;
  actors[id] = createActor(body);
  scheduler.addActor({ id, actor: actors[id], position: () => Array.from(body.character.root.position), personal: { tree: 'wander' } });
}
scheduler.addTrigger({ id: 'talk', kind: 'time', at: 2, event: { id: 'talk', tree: 'conversation', args: { a: 'ann', b: 'bob', meetA: [-0.6, 0, 0], meetB: [0.6, 0, 0] } } });
scheduler.addTrigger({ id: 'onHit', kind: 'message', name: 'hit', repeat: true, event: { id: 'flinch', tree: 'flinch', priority: 10 } });
const balls = createBallWorld(world);
const hitProblems = deliverHits(balls, { scheduler, bodies });
const THROW_FRAME = 840;
for (let f = 0; f < frames; f++) {
  world.step(1);
  if (world.frame === THROW_FRAME) {
    const p = bodies.ann.character.root.position;
    balls.throwBall({ id: 'ball', from: [p[0] - 4, 1.2, p[2]], velocity: [8, 2, 0] });
  }
  balls.step();
  scheduler.afterFrame(world.frame, world.time);
}
const out = {
  seed, frames, poseHash: world.poseHash(),
  roots: world.characters.map((c) => ({ id: c.id, position: Array.from(c.root.position), heading: c.root.heading })),
  balls: balls.snapshot(),
  log: scheduler.log,
  actors: Object.fromEntries(Object.entries(actors).map(([id, a]) => [id, a.log])),
  diagnostics: [...scheduler.diagnostics, ...hitProblems],
};
process.stdout.write(`${JSON.stringify(out)}\n`);
world.dispose();
