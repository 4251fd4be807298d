/**
 * The locomotion choreographer type: the blend space over walk, run, strafe, backpedal,
 * turn and idle clips, phase-synchronized, with foot locking and leg IK onto the ground.
 */
import type { ChoreographerType } from '../../core/coordinator/index.ts';
import { namedMask } from '../../core/skeleton/index.ts';
import { Locomotion } from './locomotion.ts';
import { LocomotionParamsSchema, type LocomotionParams } from './params.ts';

export { LOCOMOTION_SLOTS, LocomotionParamsSchema, type LocomotionParams, type LocomotionSlot, type LocomotionState } from './params.ts';

/** The locomotion type, registered as "locomotion". Default joints: the full body. Accepts no messages. */
export const locomotionType: ChoreographerType<LocomotionParams> = {
  type: 'locomotion',
  kind: 'generator',
  paramsSchema: LocomotionParamsSchema,
  description: 'Blends walk/run/strafe/backpedal/turn clips by the root velocity, phase-synced, with foot locking and ground IK; broadcasts IsRunning.',
  defaultJoints: (skeleton) => namedMask(skeleton, 'fullBody'),
  create: (params, bind) => new Locomotion(params, bind),
  messages: {},
};
