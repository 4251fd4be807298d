/** A choreographer test double: a generator that writes a fixed pose, the input of a transformer under test. */
import type { ChoreographerType } from '../../src/core/coordinator/index.ts';
import { namedMask } from '../../src/core/skeleton/index.ts';
import { z } from '../../src/core/zod.ts';

/** A generator that writes `input` (local t and r of every joint) each frame. */
export function fixedPoseType(input: { t: Float32Array; r: Float32Array }): ChoreographerType<object> {
  return {
    type: 'fixedPose', kind: 'generator', paramsSchema: z.strictObject({}),
    defaultJoints: (skeleton) => namedMask(skeleton, 'fullBody'),
    create: () => ({
      state: {},
      update(_frame, shadow) { shadow.t.set(input.t); shadow.r.set(input.r); },
      receive() { /* none */ },
    }),
  };
}
