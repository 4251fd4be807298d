import { test } from 'vitest';
import { expectNoAllocationOver100kFrames } from '../../helpers/allocation-check.ts';

test('running a compiled graph for 100,000 frames with the js kernel allocates nothing in the project code', async () => {
  await expectNoAllocationOver100kFrames('js');
}, 120_000);
