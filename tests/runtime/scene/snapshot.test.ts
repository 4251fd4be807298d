/**
 * Whole-state snapshot and restore of a scene simulation (behavior rebuilt by replay of the
 * recorded inputs, world state exact): in one thread and over pose workers, the plaza with
 * an event, a message and Body and Actor calls from outside gives, after a restore to frame
 * 300 and 300 more frames, the same pose hash and the same scheduler log as the first run.
 */
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { createSceneSimulation, loadStandardEnv, validateSceneDocument, worldSceneOf, type SceneSimulation, type StandardEnv } from '../../../src/runtime/scene/index.ts';
import { createSplitWorld } from '../../../src/runtime/workers/index.ts';
import { spawnNodePoseWorker } from '../../../src/runtime/workers/spawn-node.ts';

let env: StandardEnv;
beforeAll(async () => { env = await loadStandardEnv(); });

function drive(sim: SceneSimulation, from: number, to: number): void {
  for (let f = from; f < to; f++) {
    if (f === 100) sim.startEvent('phone-call', { callee: 'dan' });
    if (f === 150) sim.message('hit', { actor: 'eve', point: [0, 1, 0], impulse: [0, 0, 0] });
    if (f === 200) sim.bodyStart('fay', 'GazeAt', { target: [0, 1.6, 0] });
    if (f === 320) sim.actorStart('gus', 'Gesture', { name: 'shrug' });
    sim.step(1);
  }
}
const events = (sim: SceneSimulation) => sim.stage.scheduler.log.map((l) => JSON.stringify(l));

describe('simulation snapshot and restore', () => {
  for (const workers of [0, 2]) {
    it(`restores to frame 300 and replays the same 300 frames (${workers === 0 ? 'one thread' : `${workers} pose workers`})`, async () => {
      const v = validateSceneDocument(JSON.parse(readFileSync('public/assets/scenes/plaza.json', 'utf8')), env.validation);
      if (!v.ok) throw new Error('invalid');
      const world = workers === 0 ? undefined : await createSplitWorld(worldSceneOf(v.scene), env.simulation, { workers, spawn: spawnNodePoseWorker });
      const sim = createSceneSimulation(v.scene, v.library, env.simulation, world);
      drive(sim, 0, 300);
      const snap = sim.snapshot();
      expect(snap).toEqual({ kind: 'simulation', frame: 300, inputs: 3 });
      drive(sim, 300, 600);
      const hash = sim.poseHash(), log = events(sim);
      expect(sim.inputs().length).toBe(4);
      sim.restore(snap);
      expect(sim.frame).toBe(300);
      expect(sim.inputs().length).toBe(3);
      drive(sim, 300, 600);
      expect(sim.poseHash()).toBe(hash);
      expect(events(sim)).toEqual(log);
      sim.dispose();
    }, 180_000);
  }
});
