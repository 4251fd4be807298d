/**
 * The gaze's frame allocates nothing: several characters tracking moving targets (the root
 * turning, targets behind and in front, running on and off) measured by V8's sampling heap
 * profiler, as in tests/helpers/allocation-check.ts.
 */
import { expect, test } from 'vitest';
import { sampleAllocations } from '../../helpers/allocation.ts';
import { makeGazeRig, type GazeRig } from './gaze-rig.ts';

test('a gaze frame allocates nothing in the project code', async () => {
  const rigs: GazeRig[] = [];
  for (let i = 0; i < 8; i++) {
    const rig = makeGazeRig({ reactionTime: 0.2 + 0.05 * i });
    rig.coordinator.send('gaze', { type: 'gazeAt', data: { target: [i - 4, 1.5, i % 2 === 0 ? 3 : -3] } });
    if (i % 3 === 0) rig.coordinator.broadcast({ type: 'IsRunning', data: { value: true } });
    rigs.push(rig);
  }
  const frames = 4000;
  const run = (n: number): void => {
    for (let f = 0; f < n; f++) {
      for (let i = 0; i < rigs.length; i++) {
        const rig = rigs[i];
        rig.root.heading = Math.sin(rig.frame * 0.01 + i) * 3.1; // sweeps the targets round the back
        rig.run(1);
      }
    }
  };
  run(2000);
  const bound = rigs.length * frames;
  let bytes = Infinity;
  let ours: Awaited<ReturnType<typeof sampleAllocations>> = [];
  for (let window = 0; window < 3 && bytes >= bound; window++) {
    const found = (await sampleAllocations(() => run(frames), 128)).filter((s) => s.url.includes('/src/'));
    const total = found.reduce((sum, s) => sum + s.bytes, 0);
    if (total < bytes) { bytes = total; ours = found; }
  }
  console.log(`gaze: ${bytes} bytes sampled in the project code over ${bound} character-frames`);
  expect(bytes, JSON.stringify(ours.slice(0, 8), null, 1)).toBeLessThan(bound);
  for (const rig of rigs) for (const x of rig.coordinator.finalPose.r) expect(Number.isFinite(x)).toBe(true);
}, 60_000);
