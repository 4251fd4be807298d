import { expect, test } from 'vitest';
import { expectNoAllocation } from '../../helpers/allocation-check.ts';
import { sampleAllocations } from '../../helpers/allocation.ts';

test('running a compiled graph for 100,000 frames with the wasm kernel allocates nothing in the project code', async () => {
  await expectNoAllocation({ poseKernel: 'wasm', characters: 2, frames: 100_000 });
}, 120_000);

test('32 characters for 10,000 frames with the wasm kernel allocate nothing in the project code', async () => {
  await expectNoAllocation({ poseKernel: 'wasm', characters: 32, frames: 10_000 });
}, 120_000);

test('the allocation probe itself sees an allocation in project-like code', async () => {
  const keep: number[][] = [];
  const sites = await sampleAllocations(() => {
    for (let i = 0; i < 20_000; i++) {
      const pair = [i, i];
      if (i % 5000 === 0) keep.push(pair);
    }
  }, 128);
  expect(sites.some((s) => s.url.endsWith('allocation-wasm.test.ts'))).toBe(true);
  expect(keep).toHaveLength(4);
});
