import { expect } from 'vitest';
import { NavEnvironmentSchema, createSceneNavigation, defaultCharacterNav, type NavigatorFactory } from '../../../src/core/nav/index.ts';
import { sampleAllocations } from '../../helpers/allocation.ts';

/**
 * Three agents in a corridor with a box, two of them walking back and forth past each other
 * (40,000 frames to warm the JIT's tiers, then windows of 100,000 measured), one standing: the
 * navigation layer's frame (steering, navigator step, overlap pass, bookkeeping, roots)
 * allocates nothing per agent. What remains is per path request (the query's result object,
 * a few hundred requests here, about 3 bytes a frame) and, in some runs, one 16-byte number
 * a frame that V8 boxes at the entry of the layer's step depending on what it decided to
 * inline (seen with recast's bindings; the whole step otherwise measures clean). The bound,
 * 24 bytes a frame, lets that one through and fails on anything per agent (3 agents: 48).
 */
export async function expectNavFrameAllocatesNothing(navigator: 'simple' | 'recast', recast?: NavigatorFactory): Promise<void> {
  const env = NavEnvironmentSchema.parse({ navigator, ground: { min: [-10, -3], max: [10, 3] }, boxes: [{ center: [0, 1, 2], size: [1, 2, 1] }] });
  type V3 = [number, number, number];
  const legs = (a: V3, b: V3): V3[] => Array.from({ length: 1000 }, (_, k) => (k % 2 === 0 ? a : b));
  const roots = [[-8, 0.5], [8, -0.5], [0, -2]].map(([x, z]) => ({ position: Float64Array.of(x, 0, z), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 }));
  const nav = createSceneNavigation(env, [
    { id: 'a', nav: defaultCharacterNav({ goals: legs([8, 0, 0.5], [-8, 0, 0.5]) }), root: roots[0] },
    { id: 'b', nav: defaultCharacterNav({ goals: legs([-8, 0, -0.5], [8, 0, -0.5]) }), root: roots[1] },
    { id: 'c', nav: defaultCharacterNav({ goals: [[0, 0, -2]] }), root: roots[2] },
  ], { navigators: recast ? { recast } : {} });
  expect(nav.diagnostics).toEqual([]);
  const clock = { dt: 1 / 60, frame: 0, time: 0 };
  const run = (n: number) => { for (let k = 0; k < n; k++) { nav.step(clock); clock.frame++; clock.time = clock.frame / 60; } };
  run(40_000);
  // As in the world's allocation check: the optimizing compiler runs on a background thread
  // that a loaded machine can delay past the warm-up, and code still waiting for it boxes
  // numbers. Up to three windows are measured and the cleanest counts; a real per-frame
  // allocation shows in every window.
  let ours: Awaited<ReturnType<typeof sampleAllocations>> = [];
  let bytes = Infinity;
  for (let window = 0; window < 3 && bytes >= 800_000; window++) {
    const found = (await sampleAllocations(() => run(100_000), 128)).filter((s) => s.url.includes('/src/'));
    const total = found.reduce((sum, s) => sum + s.bytes, 0);
    if (total < bytes) { bytes = total; ours = found; }
  }
  expect(bytes, JSON.stringify(ours.slice(0, 8), null, 1)).toBeLessThan(2_400_000);
  // They kept walking all along.
  expect(nav.layer!.agents.goalIndex[0]).toBeGreaterThan(100);
  nav.dispose();
}
