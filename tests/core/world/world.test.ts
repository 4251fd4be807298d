import { describe, expect, test } from 'vitest';
import { createDemoClips, createDemoScene, createStandardRegistry } from '../../../src/choreographers/index.ts';
import { createWorld } from '../../../src/core/world/index.ts';

const env = (poseKernel: 'wasm' | 'js') => ({ registry: createStandardRegistry(), clips: createDemoClips(), poseKernel });

function twoCharacterScene(seed = 3) {
  const scene = createDemoScene(seed);
  scene.characters = [
    { id: 'zoe', type: 'demo-humanoid', position: [1, 0, 0], heading: 0.5, params: { wg: 0.2 } },
    { id: 'ada', type: 'demo-humanoid', position: [0, 0, 0], heading: 0 },
  ];
  return scene;
}

describe('the world', () => {
  test('steps at 60 Hz of simulated time, derived from the frame counter', () => {
    const w = createWorld(twoCharacterScene(), env('js'));
    w.step(90);
    expect(w.frame).toBe(90);
    expect(w.time).toBe(1.5);
    expect(w.characters.map((c) => c.id)).toEqual(['ada', 'zoe']);
  });

  test('the same scene and seed give the same pose hash, and another seed or parameter does not', () => {
    const hashAt = (scene: ReturnType<typeof twoCharacterScene>) => {
      const w = createWorld(scene, env('js'));
      w.step(120);
      return w.poseHash();
    };
    const a = hashAt(twoCharacterScene(3));
    expect(hashAt(twoCharacterScene(3))).toBe(a);
    const other = twoCharacterScene(3);
    other.characters[0].params = { wg: 0.9 };
    expect(hashAt(other)).not.toBe(a);
  });

  test('the wasm and js blend kernels give the same poses bit for bit', () => {
    const js = createWorld(twoCharacterScene(), env('js'));
    const wasm = createWorld(twoCharacterScene(), env('wasm'));
    for (let k = 0; k < 6; k++) {
      js.step(100);
      wasm.step(100);
      expect(wasm.poseHash()).toBe(js.poseHash());
    }
    wasm.dispose();
  });

  test('a snapshot restores time, parameters and every choreographer state exactly', () => {
    const w = createWorld(twoCharacterScene(), env('wasm'));
    w.step(50);
    w.characters[0].coordinator.setParam('aimYaw', -1);
    w.step(10);
    const snap = w.snapshot();
    w.step(200);
    const later = w.poseHash();
    w.restore(snap);
    expect(w.frame).toBe(60);
    w.step(200);
    expect(w.poseHash()).toBe(later);
  });

  test('restoreStart goes back to frame 0 exactly: the same poses as a fresh world, with either kernel', () => {
    for (const kernel of ['wasm', 'js'] as const) {
      const fresh = createWorld(twoCharacterScene(), env(kernel));
      fresh.step(150);
      const expected = fresh.poseHash();
      const w = createWorld(twoCharacterScene(), env(kernel));
      w.step(90);
      w.characters[1].coordinator.setParam('wg', 0.8);
      w.step(120);
      expect(w.poseHash()).not.toBe(expected);
      w.restoreStart();
      expect(w.frame).toBe(0);
      w.step(150);
      expect(w.poseHash()).toBe(expected);
      w.dispose();
      fresh.dispose();
    }
  });

  test('an invalid scene is refused with the diagnostic that names the problem', () => {
    const scene = twoCharacterScene();
    scene.characters[1].type = 'ghost';
    expect(() => createWorld(scene, env('js'))).toThrow(/scene\/unknown-type at characters\.1\.type/);
  });
});
