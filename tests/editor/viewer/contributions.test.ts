import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { bindShares, contributionRows, dominantChoreographer, refreshIdle } from '../../../src/editor/viewer/contributions.ts';
import type { SceneSimulation } from '../../../src/runtime/scene/index.ts';
import { exampleScene, runScene } from './fixtures.ts';

const EPS = 1e-3;
const sum = (r: Readonly<Record<string, number>>): number => Object.values(r).reduce((a, b) => a + b, 0);

describe('contributions of a real coordinator (the conversation scene, default character type)', () => {
  let sim: SceneSimulation;
  beforeAll(async () => {
    sim = (await runScene(exampleScene('conversation'))).sim;
    sim.step(90);
  });
  afterAll(() => sim.dispose());

  it('give one row per joint, and the shares of every owned joint sum to about 1', () => {
    const ann = sim.world.character('ann')!;
    const rows = contributionRows(ann.coordinator, ann.skeleton);
    expect(rows.map((r) => r.joint)).toEqual(ann.skeleton.jointNames);
    const ids = ann.coordinator.choreographerIds();
    let owned = 0;
    for (const r of rows) {
      for (const id of Object.keys(r.shares)) expect(ids).toContain(id);
      if (Object.keys(r.shares).length === 0) continue;
      owned++;
      expect(Math.abs(sum(r.shares) - 1), r.joint).toBeLessThan(EPS);
      expect(Math.abs(sum(r.effective) - 1), r.joint).toBeLessThan(EPS);
    }
    expect(owned).toBeGreaterThan(ann.skeleton.jointNames.length / 2);
  });

  it('see through the idle ragdoll: by weight it holds 0.999 of the hips, in effect locomotion does', () => {
    const ann = sim.world.character('ann')!;
    expect(ann.coordinator.status('ragdoll')).toBe('idle');
    const hips = contributionRows(ann.coordinator, ann.skeleton).find((r) => r.joint === ann.skeleton.jointNames[ann.skeleton.humanoid.hips!])!;
    expect(hips.shares.ragdoll).toBeGreaterThan(0.99);
    expect(hips.effective.ragdoll).toBeUndefined();
    expect(hips.effective.locomotion).toBeGreaterThan(0.99);
    const bound = bindShares(ann.coordinator);
    refreshIdle(bound, ann.coordinator);
    expect(bound.ids[dominantChoreographer(bound, ann.skeleton.humanoid.hips!)]).toBe('locomotion');
  });

  it('name the largest effective share of each joint as its dominant choreographer', () => {
    const bob = sim.world.character('bob')!;
    const rows = contributionRows(bob.coordinator, bob.skeleton);
    const bound = bindShares(bob.coordinator);
    refreshIdle(bound, bob.coordinator);
    rows.forEach((r, j) => {
      const d = dominantChoreographer(bound, j);
      const entries = Object.entries(r.effective);
      if (entries.length === 0) { expect(d).toBe(-1); return; }
      const best = Math.max(...entries.map(([, s]) => s));
      expect(r.effective[bound.ids[d]]).toBeCloseTo(best, 6);
    });
  });

  it('follow a weight: raising the gesture weight makes the gesture dominate the upper body, not the legs', () => {
    const ann = sim.world.character('ann')!;
    ann.coordinator.setParamNow('wg', 0.999);
    sim.step(1);
    const bound = bindShares(ann.coordinator);
    refreshIdle(bound, ann.coordinator);
    const h = ann.skeleton.humanoid;
    expect(bound.ids[dominantChoreographer(bound, h.rightUpperArm!)]).toBe('gesture');
    expect(bound.ids[dominantChoreographer(bound, h.leftUpperLeg!)]).toBe('locomotion');
    ann.coordinator.setParamNow('wg', 0.001);
  });
});
