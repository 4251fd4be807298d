import { describe, expect, test } from 'vitest';
import { createDemoClips, createDemoScene, createStandardRegistry } from '../../../src/choreographers/index.ts';
import { WorldSceneSchema, validateWorldScene } from '../../../src/core/scene/index.ts';
import { createWorld } from '../../../src/core/world/index.ts';

const env = () => ({ registry: createStandardRegistry(), clips: createDemoClips(), poseKernel: 'js' as const });

function navScene(navigator: 'simple' | 'recast' = 'simple') {
  const scene = createDemoScene(4);
  return {
    ...scene,
    environment: { navigator, ground: { min: [-10, -10], max: [10, 10] }, boxes: [{ center: [0, 1, 0], size: [1, 2, 1] }] },
    characters: [
      { id: 'ada', type: 'demo-humanoid', position: [-5, 0, 0], heading: 0, nav: { goals: [[5, 0, 0.5]] } },
      { id: 'bob', type: 'demo-humanoid', position: [5, 0, 0], heading: 0, nav: { goals: [[-5, 0, -0.5]], orientation: 'face-motion' } },
      { id: 'cy', type: 'demo-humanoid', position: [0, 0, 6], heading: 1 },
    ],
  };
}

describe('navigation in the scene document and the world', () => {
  test('scenes without an environment parse as before and have no navigation', () => {
    const w = createWorld(createDemoScene(1), env());
    expect(w.navigation).toBeUndefined();
    w.step(10);
    expect(Array.from(w.characters[0].root.position)).toEqual([0, 0, 0]);
  });

  test('the environment and nav blocks are optional, defaulted, and checked', () => {
    const parsed = WorldSceneSchema.parse(navScene());
    expect(parsed.environment?.build.cellSize).toBe(0.1);
    expect(parsed.characters[0].nav?.radius).toBe(0.4);
    expect(parsed.characters[0].nav?.maxSpeed).toBe(1.3);
    expect(parsed.characters[2].nav).toBeUndefined();
    const bad = { ...navScene(), environment: { meshes: [{ src: 'a.obj', obj: 'v 0 0 0' }] } };
    const v = validateWorldScene(bad, createStandardRegistry());
    expect(v.ok).toBe(false);
    if (!v.ok) expect(v.diagnostics[0].code).toBe('scene/schema');
  });

  test('navigation steps before the coordinators and drives the roots of characters with a nav block', () => {
    const w = createWorld(navScene(), env());
    expect(w.navigation?.diagnostics).toEqual([]);
    w.step(60 * 12);
    const ada = w.character('ada')!.root, bob = w.character('bob')!.root, cy = w.character('cy')!.root;
    expect(Math.hypot(ada.position[0] - 5, ada.position[2] - 0.5)).toBeLessThan(0.3);
    expect(Math.hypot(bob.position[0] + 5, bob.position[2] + 0.5)).toBeLessThan(0.3);
    expect(Array.from(cy.position)).toEqual([0, 0, 6]);
    expect(cy.heading).toBe(1);
    expect(w.navigation?.layer?.status(w.navigation.agentOf('ada'))).toBe('arrived');
  });

  test('the roots carry velocity and a heading that faces the motion while walking', () => {
    const w = createWorld(navScene(), env());
    w.step(120);
    const ada = w.character('ada')!.root;
    expect(ada.velocity[0]).toBeGreaterThan(0.5);
    expect(Math.abs(ada.heading - Math.atan2(ada.velocity[0], ada.velocity[2]))).toBeLessThan(0.2);
  });

  test('the same scene gives the same pose hash, and a restored snapshot replays navigation exactly', () => {
    const a = createWorld(navScene(), env());
    const b = createWorld(navScene(), env());
    a.step(200); b.step(200);
    expect(a.poseHash()).toBe(b.poseHash());
    a.step(100);
    const snap = a.snapshot();
    a.navigation!.setGoals('ada', [[0, 0, 8]]);
    a.step(150);
    const later = a.poseHash();
    const adaLater = Array.from(a.character('ada')!.root.position);
    a.restore(snap);
    a.navigation!.setGoals('ada', [[0, 0, 8]]);
    a.step(150);
    expect(Array.from(a.character('ada')!.root.position)).toEqual(adaLater);
    expect(a.poseHash()).toBe(later);
  });

  test('a scene naming recast without a recast factory reports it and keeps the characters still', () => {
    const w = createWorld(navScene('recast'), env());
    expect(w.navigation?.diagnostics.map((d) => d.code)).toContain('nav/unknown-navigator');
    w.step(30);
    expect(Array.from(w.character('ada')!.root.position)).toEqual([-5, 0, 0]);
  });
});
