import { describe, expect, test } from 'vitest';
import { createDemoClips, createDemoScene, createStandardRegistry } from '../../../src/choreographers/index.ts';
import { validateWorldScene } from '../../../src/core/scene/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { createWorld, type World } from '../../../src/core/world/index.ts';

const env = (poseKernel: 'wasm' | 'js' = 'js') => ({ registry: createStandardRegistry(), clips: createDemoClips(), poseKernel });

/** The demo scene with two characters of one type (1.75 m): one at its own height `height`. */
function sceneWith(height: number | undefined) {
  const scene = createDemoScene(3);
  scene.characters = [
    { id: 'ada', type: 'demo-humanoid', position: [0, 0, 0], heading: 0 },
    { id: 'bea', type: 'demo-humanoid', position: [1, 0, 0], heading: 0, ...(height !== undefined ? { height } : {}) },
  ];
  return scene;
}

/** The head joint's rest height above the root, metres. */
function restHeadY(s: SkeletonDef): number {
  const n = s.parents.length;
  const t = new Float32Array(3 * n), r = new Float32Array(4 * n);
  computeWorldTransforms(s, s.restT, s.restR, t, r);
  return t[3 * (s.humanoid.head as number) + 1];
}

const byId = (w: World, id: string) => w.characters.find((c) => c.id === id)!;

describe('a character\'s own height', () => {
  test('height 1.5 makes a character stand 1.5/1.75 as tall as its type', () => {
    const w = createWorld(sceneWith(1.5), env());
    const ada = byId(w, 'ada'), bea = byId(w, 'bea');
    expect(bea.skeleton).not.toBe(ada.skeleton);
    expect(bea.skeleton.jointNames).toEqual(ada.skeleton.jointNames);
    expect(Math.abs(restHeadY(bea.skeleton) / restHeadY(ada.skeleton) - 1.5 / 1.75)).toBeLessThan(1e-6);
    // the posed head, too, at the first frame (the world transforms of the rest-time pose)
    const head = ada.skeleton.humanoid.head as number;
    expect(Math.abs(bea.worldT[3 * head + 1] / ada.worldT[3 * head + 1] - 1.5 / 1.75)).toBeLessThan(1e-6);
    w.step(30);
    expect(Number.isFinite(w.poseHash())).toBe(true);
  });

  test('the wasm kernel gives the same poses with a height override (its arena holds both skeletons)', () => {
    const js = createWorld(sceneWith(1.5), env('js'));
    const wasm = createWorld(sceneWith(1.5), env('wasm'));
    js.step(60);
    wasm.step(60);
    expect(wasm.poseHash()).toBe(js.poseHash());
    wasm.dispose();
    js.dispose();
  });

  test('characters without a height share their type\'s skeleton', () => {
    const w = createWorld(sceneWith(undefined), env());
    expect(byId(w, 'bea').skeleton).toBe(byId(w, 'ada').skeleton);
  });

  test('heights outside 0.3..3 m are schema errors', () => {
    for (const height of [0.2, 3.5, Number.NaN]) {
      const v = validateWorldScene(sceneWith(height), createStandardRegistry());
      expect(v.ok).toBe(false);
      if (!v.ok) expect(v.diagnostics[0].path).toEqual(['characters', 1, 'height']);
    }
  });
});
