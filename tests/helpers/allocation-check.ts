import { expect } from 'vitest';
import { createDemoClips, createDemoPoseGraph, createStandardRegistry } from '../../src/choreographers/index.ts';
import { createWorld } from '../../src/core/world/index.ts';
import { sampleAllocations } from './allocation.ts';

/** The demo graph with every standard filter and probe spliced in before the output. */
function graphWithEveryNodeKind() {
  const graph = createDemoPoseGraph();
  graph.edges = graph.edges.filter((e) => e.to !== 'output');
  graph.nodes.push(
    { id: 'limits', type: 'filter', filter: 'jointLimit', params: { limits: [{ joint: 'head', maxSwingDeg: 30 }, { joint: 'rightLowerArm', maxSwingDeg: 120, minTwistDeg: -45, maxTwistDeg: 45 }] } },
    { id: 'smooth', type: 'filter', filter: 'smooth', params: { halfLifeS: 0.05 } },
    { id: 'reachProbe', type: 'probe', probe: 'distance', params: { from: 'rightUpperArm', to: 'rightHand', greaterThan: 0.5, message: 'armExtended' } },
  );
  graph.edges.push(
    { from: 'blend2', to: 'limits' },
    { from: 'limits', to: 'smooth' },
    { from: 'smooth', to: 'reachProbe' },
    { from: 'reachProbe', to: 'output' },
  );
  return graph;
}

/**
 * Runs the allocation check for one blend kernel. Each kernel has its own test file: a
 * process that runs both kernels through the same functions deoptimizes them, and code that
 * is not optimized boxes every double it reads, which this check would see.
 */
/** What to run: the kernel, how many characters and how many frames per measured window. */
export interface AllocationRun {
  readonly poseKernel: 'wasm' | 'js';
  readonly characters: number;
  readonly frames: number;
}

/**
 * Runs a world of `characters` characters of the every-node-kind graph for `frames` frames
 * and expects no allocation in the project's code: below one byte per character-frame. Both
 * few characters for long and many for shorter are worth running: V8 inlines and optimizes
 * differently for one case and the other, and a closure in a per-frame method (which
 * allocates its context on every call) showed only with many characters.
 */
export async function expectNoAllocation(run: AllocationRun): Promise<void> {
  const { poseKernel, characters, frames } = run;
  const scene = {
    seed: 7,
    characterTypes: [{ id: 't', skeleton: { builtin: 'referenceHumanoid' }, posegraph: graphWithEveryNodeKind() }],
    characters: Array.from({ length: characters }, (_, i) => ({ id: `c${String(i).padStart(3, '0')}`, type: 't', position: [i % 8, 0, Math.floor(i / 8)] })),
  };
  const world = createWorld(scene, { registry: createStandardRegistry(), clips: createDemoClips(), poseKernel });
  expect(world.poseKernel).toBe(poseKernel);
  const a = world.characters[0].coordinator;
  const chunk = frames / 100;
  // Warm up: bind-time caches (clips bind on first use) and the JIT's tiers. Interpreted and
  // baseline code boxes every double it touches, so the measurement starts once the hot
  // paths run optimized, with the same parameter changes as below.
  a.setParam('aimYaw', -1); // parameters keep changing, so weights and shares are recomputed
  for (let i = 0; i < 40; i++) {
    a.setParam('wg', i % 2 === 0 ? 0.2 : 0.9);
    world.step(chunk);
  }
  // The profiler samples one allocation per 128 bytes on average and scales each sample up,
  // so a single 16-byte object (a boxed double) per character-frame would show as 16 bytes
  // per character-frame. What may remain are the engine's one-off costs (feedback vectors,
  // inline caches) and the 100 calls into setParam and step from this test: a few kilobytes.
  // The bound is one byte per character-frame, far below any per-frame allocation.
  // The optimizing compiler runs on a background thread, which a loaded machine (tests run
  // two files at once) can delay past the warm-up; code still waiting for it boxes numbers.
  // So up to three windows are measured and the cleanest counts: a real per-frame allocation
  // shows in every window.
  const bound = characters * frames;
  let ours: Awaited<ReturnType<typeof sampleAllocations>> = [];
  let bytes = Infinity;
  for (let window = 0; window < 3 && bytes >= bound; window++) {
    const sites = await sampleAllocations(() => {
      for (let i = 0; i < 100; i++) {
        a.setParam('wg', i % 2 === 0 ? 0.2 : 0.9);
        world.step(chunk);
      }
    }, 128);
    const found = sites.filter((s) => s.url.includes('/src/'));
    const total = found.reduce((sum, s) => sum + s.bytes, 0);
    if (total < bytes) {
      bytes = total;
      ours = found;
    }
  }
  expect(bytes, JSON.stringify(ours, null, 1)).toBeLessThan(bound);
  expect(world.frame % frames).toBe((40 * chunk) % frames);
  expect(Number.isFinite(world.poseHash())).toBe(true);
  world.dispose();
}
