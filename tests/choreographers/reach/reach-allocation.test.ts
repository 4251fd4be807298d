/**
 * The reach's frame allocates nothing: several characters reaching for targets, near and out
 * of range, while their roots turn and move (so the CCD, the relaxation and the damping run
 * every frame), measured by V8's sampling heap profiler as in tests/helpers/allocation-check.ts.
 */
import { expect, test } from 'vitest';
import { sampleAllocations } from '../../helpers/allocation.ts';
import { armJoints, makeReachRig, restModelPosition, type ReachRig } from './reach-rig.ts';

test('a reach frame allocates nothing in the project code', async () => {
  const rigs: ReachRig[] = [];
  for (let i = 0; i < 8; i++) {
    const rig = makeReachRig({ relaxation: i % 2 === 0 ? 0.02 : 0 });
    const u = restModelPosition(rig.skeleton, armJoints(rig.skeleton)[1]);
    const far = i % 4 === 3 ? 3 : 1;
    rig.reachFor([u[0] - 0.1 * far, u[1] - 0.2 * far, u[2] + 0.4 * far]);
    rigs.push(rig);
  }
  const frames = 1000;
  const run = (n: number): void => {
    for (let f = 0; f < n; f++) {
      for (let i = 0; i < rigs.length; i++) {
        const rig = rigs[i];
        rig.root.heading = Math.sin(rig.frame * 0.02 + i) * 1.5; // the target swings round the character
        rig.root.position[2] = Math.sin(rig.frame * 0.03) * 0.3;
        rig.run(1);
      }
    }
  };
  run(600);
  const bound = rigs.length * frames;
  let bytes = Infinity;
  let ours: Awaited<ReturnType<typeof sampleAllocations>> = [];
  for (let window = 0; window < 3 && bytes >= bound; window++) {
    const found = (await sampleAllocations(() => run(frames), 128)).filter((s) => s.url.includes('/src/'));
    const total = found.reduce((sum, s) => sum + s.bytes, 0);
    if (total < bytes) { bytes = total; ours = found; }
  }
  console.log(`reach: ${bytes} bytes sampled in the project code over ${bound} character-frames`, JSON.stringify(ours.slice(0, 6)));
  expect(bytes, JSON.stringify(ours.slice(0, 8), null, 1)).toBeLessThan(bound);
  const statuses = new Set(rigs.map((r) => r.coordinator.status('reach')));
  expect(statuses.has('idle')).toBe(false);
}, 60_000);
