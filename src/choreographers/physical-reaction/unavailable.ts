/**
 * The physical reaction without Rapier: registered under the same name, params and messages
 * when the registry is built without the physics module, it reports
 * 'choreographer/physics-unavailable' once and passes its input through.
 */
import type { ChoreographerType } from '../../core/coordinator/index.ts';
import { diagnostic } from '../../core/diagnostics/index.ts';
import { namedMask } from '../../core/skeleton/index.ts';
import { PhysicalReactionMessages, PhysicalReactionParamsSchema, type PhysicalReactionParams } from './params.ts';

/** The pass-through "physicalReaction" type (status always "idle"). */
export const physicalReactionUnavailableType: ChoreographerType<PhysicalReactionParams> = {
  type: 'physicalReaction',
  kind: 'transformer',
  paramsSchema: PhysicalReactionParamsSchema,
  messages: PhysicalReactionMessages,
  description: 'Physical reaction (Rapier not loaded): passes its input through.',
  defaultJoints: (skeleton) => namedMask(skeleton, 'fullBody'),
  create: (_params, bind) => {
    bind.report(diagnostic('choreographer/physics-unavailable', [bind.id], 'Rapier is not loaded: physicalReaction passes its input through'));
    return { state: {}, update: () => undefined, receive: () => undefined, status: () => 'idle' };
  },
};
