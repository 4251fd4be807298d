/**
 * The split world (coordinators in Node worker_threads) against the one-thread world: the
 * plaza scene (crowd navigation, random choices in wander trees, a conversation, a phone
 * call, a ragdoll hit) gives the committed golden pose hash after 600 frames in one thread
 * and with 1, 2 and 4 pose workers; a snapshot taken in a split world and restored replays
 * to the same hash; a pose worker that dies (its exit seen, or no answer within the timeout)
 * is restarted, restored from the last checkpoint and replayed, and the hash is still golden.
 */
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createSceneSimulation, loadStandardEnv, validateSceneDocument, worldSceneOf, type StandardEnv } from '../../../src/runtime/scene/index.ts';
import { createSplitWorld, type SplitWorld } from '../../../src/runtime/workers/index.ts';
import { spawnNodePoseWorker } from '../../../src/runtime/workers/spawn-node.ts';

const GOLDEN = JSON.parse(readFileSync('tests/runtime/workers/golden-hash.json', 'utf8')) as { scene: string; frames: number; hash: string };
let env: StandardEnv;
beforeAll(async () => { env = await loadStandardEnv(); });
const open: SplitWorld[] = [];
afterAll(() => { for (const w of open) w.dispose(); });

function load(file: string) {
  const v = validateSceneDocument(JSON.parse(readFileSync(file, 'utf8')), env.validation);
  if (!v.ok) throw new Error(`${file}: ${v.diagnostics[0].message}`);
  return v;
}
const hex = (h: number) => h.toString(16).padStart(8, '0');
async function split(scene: Parameters<typeof worldSceneOf>[0], workers: number, spawn = spawnNodePoseWorker): Promise<SplitWorld> {
  const w = await createSplitWorld(worldSceneOf(scene), env.simulation, { workers, spawn });
  open.push(w);
  return w;
}

describe('pose workers', () => {
  it(`the plaza scene gives the golden hash after ${GOLDEN.frames} frames in one thread and with 1, 2 and 4 workers`, async () => {
    const v = load(GOLDEN.scene);
    const one = createSceneSimulation(v.scene, v.library, env.simulation);
    one.step(GOLDEN.frames);
    expect(one.diagnostics()).toEqual([]);
    expect(one.balls.hits.map((h) => h.actor)).toEqual(['cat']); // the ragdoll acted
    const hashes = [hex(one.poseHash())];
    const events = one.stage.scheduler.log.filter((l) => 'kind' in l && l.kind === 'event');
    one.dispose();
    for (const k of [1, 2, 4]) {
      const world = await split(v.scene, k);
      expect(world.workers).toBe(k);
      const sim = createSceneSimulation(v.scene, v.library, env.simulation, world);
      sim.step(GOLDEN.frames);
      hashes.push(hex(sim.poseHash()));
      // the behavior saw the same world: the same event history
      expect(sim.stage.scheduler.log.filter((l) => 'kind' in l && l.kind === 'event')).toEqual(events);
      sim.dispose();
    }
    expect(hashes).toEqual([GOLDEN.hash, GOLDEN.hash, GOLDEN.hash, GOLDEN.hash]);
  }, 240_000);

  it('a split world snapshot restores to the same poses (world only: a navigation scene)', async () => {
    const v = load('public/assets/scenes/nav/crossing-streams.json');
    const world = await split(v.scene, 2);
    world.step(120);
    const snap = world.snapshot();
    world.step(120);
    const h = world.poseHash();
    world.restore(snap);
    expect(world.frame).toBe(120);
    world.step(120);
    expect(world.poseHash()).toBe(h);
    const one = createSceneSimulation(v.scene, v.library, env.simulation).world;
    one.step(240);
    expect(one.poseHash()).toBe(h);
    one.dispose();
  }, 120_000);

  for (const how of ['between frames', 'mid-frame (no answer)'] as const) {
    it(`a pose worker that dies ${how} is restarted and its characters restored: the hash is the golden one`, async () => {
      const v = load(GOLDEN.scene);
      const spawned: { terminate(): void }[] = [];
      const recovered: number[] = [];
      const world = await createSplitWorld(worldSceneOf(v.scene), env.simulation, {
        workers: 2, timeoutMs: 3000, checkpointEvery: 120, onRecover: (w) => recovered.push(w),
        spawn: () => { const h = spawnNodePoseWorker(); spawned.push(h); return h; },
      });
      open.push(world);
      const sim = createSceneSimulation(v.scene, v.library, env.simulation, world);
      sim.step(250); // a checkpoint at 120 and 240, then 10 logged frames
      spawned[1].terminate();
      if (how === 'between frames') await new Promise((r) => setTimeout(r, 300)); // the exit is seen
      sim.step(GOLDEN.frames - 250);
      expect(recovered).toEqual([1]);
      expect(world.recoveries).toBe(1);
      expect(spawned.length).toBe(4); // two workers and a spare at the start; the spare took over, and a new spare started
      expect(hex(sim.poseHash())).toBe(GOLDEN.hash);
      sim.dispose();
    }, 120_000);
  }
});
