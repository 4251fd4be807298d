import { beforeAll, describe, expect, test } from 'vitest';
import { createDemoClips, createDemoScene, createStandardRegistry } from '../../src/choreographers/index.ts';
import { createWorld } from '../../src/core/world/index.ts';
import { initRecast, recastLiveObjects, recastNavigatorFactory } from '../../src/nav-recast/index.ts';

beforeAll(async () => { await initRecast(); });

const env = () => ({ registry: createStandardRegistry(), clips: createDemoClips(), poseKernel: 'js' as const, navigation: { navigators: { recast: recastNavigatorFactory } } });

function scene(mode: 'solo' | 'tilecache') {
  return {
    ...createDemoScene(2),
    environment: { ground: { min: [-10, -4], max: [10, 4] }, boxes: [{ id: 'crate', center: [0, 0.5, 0], size: [1, 1, 1] }], build: { mode } },
    characters: [
      { id: 'ada', type: 'demo-humanoid', position: [-7, 0, 0.2], nav: { goals: [[7, 0, 0.2], [-7, 0, -1]] } },
      { id: 'bob', type: 'demo-humanoid', position: [7, 0, -0.2], nav: { goals: [[-7, 0, -0.2]] } },
      { id: 'cy', type: 'demo-humanoid', position: [2, 0, 2.5], nav: { goals: [[-2, 0, 2.5]], maxSpeed: 0.8 } },
    ],
  };
}

describe('the world on the recast navigator', () => {
  test('characters walk on the ground (roots at ground height) and the same scene gives the same poses', () => {
    const a = createWorld(scene('solo'), env()), b = createWorld(scene('solo'), env());
    a.step(300); b.step(300);
    expect(a.poseHash()).toBe(b.poseHash());
    const ada = a.character('ada')!.root;
    expect(ada.position[0]).toBeGreaterThan(-4);
    expect(ada.position[1]).toBe(0);
    a.dispose(); b.dispose();
  });

  test('restore replays navigation exactly, obstacle changes included', () => {
    const w = createWorld(scene('tilecache'), env());
    w.step(120);
    const added = w.navigation!.addObstacle({ center: [3, 0.5, 1.5], size: [1, 1, 2], rotationY: 0.3 });
    expect(added.ok).toBe(true);
    w.step(60);
    const snap = w.snapshot();
    if (added.ok) w.navigation!.moveObstacle(added.id, { center: [-3, 0.5, -1.5], size: [1, 1, 2], rotationY: 0 });
    w.navigation!.setGoals('cy', [[5, 0, 3]]);
    w.step(240);
    const later = w.poseHash();
    const where = w.characters.map((c) => Array.from(c.root.position));
    w.restore(snap);
    if (added.ok) w.navigation!.moveObstacle(added.id, { center: [-3, 0.5, -1.5], size: [1, 1, 2], rotationY: 0 });
    w.navigation!.setGoals('cy', [[5, 0, 3]]);
    w.step(240);
    expect(w.characters.map((c) => Array.from(c.root.position))).toEqual(where);
    expect(w.poseHash()).toBe(later);
    w.dispose();
    expect(recastLiveObjects()).toBe(0);
  });
});
