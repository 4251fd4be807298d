import { expect, test } from 'vitest';
import { initRecast, recastLiveObjects, recastNavigatorFactory } from '../../src/nav-recast/index.ts';
import { expectNavFrameAllocatesNothing } from '../core/nav/nav-allocation-check.ts';

test('a navigation frame on the recast navigator allocates nothing beyond its path queries', async () => {
  await initRecast();
  await expectNavFrameAllocatesNothing('recast', recastNavigatorFactory);
  expect(recastLiveObjects()).toBe(0);
}, 120_000);
