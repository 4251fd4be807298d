import { test } from 'vitest';
import { expectNavFrameAllocatesNothing } from './nav-allocation-check.ts';

test('a navigation frame on the simple navigator allocates nothing beyond its path queries', async () => {
  await expectNavFrameAllocatesNothing('simple');
}, 120_000);
