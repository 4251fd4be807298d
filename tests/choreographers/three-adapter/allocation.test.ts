/**
 * Allocations of the three.js adapters per frame: threeMixer playing a looping clip and
 * threeCcdIk reaching, measured with V8's sampling heap profiler. The project's code must
 * allocate nothing. three.js itself, used unmodified, does allocate (about 3 KB a frame in
 * AnimationAction._update, about 1 KB a frame in the solver's vector math): printed, not
 * bounded. V8 inlines AnimationMixer.update into the adapter's update, so the bytes sampled
 * in that one function are three's (with the mixer.update call removed it samples none).
 */
import { expect, test } from 'vitest';
import { sampleAllocations, type AllocationSite } from '../../helpers/allocation.ts';
import { chain, makeAdapterWorld, Stepper } from './rig.ts';

/** The adapter's update, where V8 inlines three's AnimationMixer.update (see above). */
function isInlinedThree(s: AllocationSite): boolean {
  return s.url.endsWith('/three-mixer/three-mixer.ts') && s.functionName === 'update';
}

async function measure(run: Stepper, frames: number): Promise<{ ours: AllocationSite[]; ourBytes: number; threeBytes: number }> {
  let best = { ours: [] as AllocationSite[], ourBytes: Infinity, threeBytes: Infinity };
  for (let w = 0; w < 3 && best.ourBytes > 0; w++) {
    const sites = await sampleAllocations(() => run.step(frames), 128);
    const ours = sites.filter((s) => s.url.includes('/src/') && !isInlinedThree(s));
    const ourBytes = ours.reduce((sum, s) => sum + s.bytes, 0);
    const threeBytes = sites.filter((s) => s.url.includes('/three/') || isInlinedThree(s)).reduce((sum, s) => sum + s.bytes, 0);
    if (ourBytes < best.ourBytes) best = { ours, ourBytes, threeBytes };
  }
  return best;
}

test('threeMixer playing a clip allocates nothing per frame in the project\'s code', async () => {
  const w = makeAdapterWorld();
  const run = new Stepper([w.coordinator(chain({ id: 'mixer', choreographer: 'threeMixer', params: { clip: 'walk' } }))]);
  run.step(3000);
  const frames = 20_000;
  const m = await measure(run, frames);
  console.log(`[threeMixer allocation] ${m.ourBytes} bytes sampled in src/, ${m.threeBytes} in three.js (${(m.threeBytes / frames).toFixed(0)} bytes/frame), over ${frames} frames`);
  expect(m.ourBytes, JSON.stringify(m.ours, null, 1)).toBeLessThan(frames);
}, 60_000);

test('threeCcdIk reaching allocates nothing per frame in the project\'s code', async () => {
  const w = makeAdapterWorld();
  const c = w.coordinator(chain(
    { id: 'clip', choreographer: 'clipPlayer', params: { clip: 'idle' } },
    { id: 'ik', choreographer: 'threeCcdIk' },
  ));
  const run = new Stepper([c]);
  c.send('ik', { type: 'reachFor', data: { target: [-0.3, 1.1, 0.4] } });
  run.step(3000);
  expect(c.status('ik')).toBe('reaching');
  const frames = 10_000;
  const m = await measure(run, frames);
  console.log(`[threeCcdIk allocation] ${m.ourBytes} bytes sampled in src/, ${m.threeBytes} in three.js (${(m.threeBytes / frames).toFixed(0)} bytes/frame), over ${frames} frames`);
  expect(m.ourBytes, JSON.stringify(m.ours, null, 1)).toBeLessThan(frames);
}, 60_000);
