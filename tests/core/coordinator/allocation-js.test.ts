import { test } from 'vitest';
import { expectNoAllocation } from '../../helpers/allocation-check.ts';

test('running a compiled graph for 100,000 frames with the js kernel allocates nothing in the project code', async () => {
  await expectNoAllocation({ poseKernel: 'js', characters: 2, frames: 100_000 });
}, 120_000);

test('32 characters for 10,000 frames with the js kernel allocate nothing in the project code', async () => {
  await expectNoAllocation({ poseKernel: 'js', characters: 32, frames: 10_000 });
}, 120_000);
