/**
 * Locomotion allocates nothing per frame: a coordinator running it (blend space, phase,
 * events, IsRunning, foot locks, ground IK on a height field) is measured with V8's sampling
 * heap profiler, as tests/helpers/allocation-check.ts does for the standard nodes.
 */
import { expect, test } from 'vitest';
import type { RootState } from '../../../src/core/coordinator/index.ts';
import { heightFieldFromTriangles } from '../../../src/core/ground/index.ts';
import { sampleAllocations } from '../../helpers/allocation.ts';
import { driveRoot, makeLocomotionCoordinator } from './graph.ts';

const DT = 1 / 60;

test('running locomotion for 30,000 frames over a height field allocates nothing in the project code', async () => {
  const ground = heightFieldFromTriangles([-50, 0, -50, 50, 2, -50, 50, 0, 50, -50, -2, 50], [0, 1, 2, 0, 2, 3], 0.5);
  const coordinators = [makeLocomotionCoordinator({}, ground), makeLocomotionCoordinator({ footLock: false }, ground)];
  const roots: RootState[] = coordinators.map(() => ({ position: new Float64Array(3), velocity: new Float64Array(3), heading: 0, angularVelocity: 0 }));
  const rng = { next: () => 0.5 };
  const clock = { dt: DT, time: 0, frame: 0 };
  const io = new Float64Array(6);
  let k = 0;
  const run = (n: number) => {
    for (let i = 0; i < n; i++, k++) {
      clock.time = k * DT; clock.frame = k;
      for (let c = 0; c < coordinators.length; c++) {
        const root = roots[c];
        driveRoot(root, k, DT);
        io[0] = root.position[0]; io[2] = root.position[2];
        ground.sample(io, 0);
        root.position[1] = io[1];
        coordinators[c].update(clock, root, rng);
      }
    }
  };
  run(3000); // warm up: bind-time caches and the JIT's tiers
  const frames = 30_000;
  let bytes = Infinity, ours: unknown[] = [];
  for (let window = 0; window < 3 && bytes >= frames * coordinators.length; window++) {
    const sites = await sampleAllocations(() => run(frames), 128);
    const found = sites.filter((s) => s.url.includes('/src/'));
    const total = found.reduce((sum, s) => sum + s.bytes, 0);
    if (total < bytes) { bytes = total; ours = found; }
  }
  expect(bytes, JSON.stringify(ours, null, 1)).toBeLessThan(frames * coordinators.length);
  for (const c of coordinators) for (let i = 0; i < c.finalPose.r.length; i++) expect(Number.isFinite(c.finalPose.r[i])).toBe(true);
}, 120_000);
