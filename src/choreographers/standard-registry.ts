/**
 * The registry of every choreographer, filter and probe type the project ships. A fresh
 * registry per call (registries are passed in, never module singletons).
 *
 * The physical reaction needs the Rapier module, which loads asynchronously (`loadRapier`):
 * pass it in, or the registry holds a stand-in that passes its input through and says so
 * with a diagnostic. Types that bring a library of their own (the three.js adapters in
 * `three-mixer` and `three-ccdik`) are added through `extra`, so that a pose worker which
 * does not use them never loads three.js.
 */
import {
  createChoreographerRegistry, createPoseNodeRegistry, standardFilterTypes, standardProbeTypes,
  type AnyChoreographerType, type PoseNodeRegistry,
} from '../core/coordinator/index.ts';
import { aimOffsetType } from './aim-offset/index.ts';
import { clipPlayerType } from './clip-player/index.ts';
import { faceType } from './face/index.ts';
import { gazeType } from './gaze/index.ts';
import { gestureType } from './gesture/index.ts';
import { jumpType } from './jump/index.ts';
import { locomotionType } from './locomotion/index.ts';
import { createPhysicalReactionType, physicalReactionUnavailableType, type RapierModule } from './physical-reaction/index.ts';
import { reachType } from './reach/index.ts';
import { sitType } from './sit/index.ts';

/** Options for {@link createStandardRegistry}. */
export interface StandardRegistryOptions {
  /** The initialized Rapier module (from `loadRapier()`), for the physical reaction. */
  readonly rapier?: RapierModule;
  /** More choreographer types (e.g. `threeMixerType`, `threeCcdIkType`). */
  readonly extra?: readonly AnyChoreographerType[];
}

/** The choreographer types that need nothing but the core. */
export const CORE_CHOREOGRAPHER_TYPES: readonly AnyChoreographerType[] = [
  clipPlayerType, aimOffsetType, locomotionType, gestureType, sitType, jumpType, faceType, gazeType, reachType,
];

/** A registry with every shipped choreographer and the standard filters and probes. */
export function createStandardRegistry(options: StandardRegistryOptions = {}): PoseNodeRegistry {
  const physical = options.rapier ? createPhysicalReactionType(options.rapier) : physicalReactionUnavailableType;
  return createPoseNodeRegistry(
    createChoreographerRegistry([...CORE_CHOREOGRAPHER_TYPES, physical, ...(options.extra ?? [])]),
    [...standardFilterTypes],
    [...standardProbeTypes],
  );
}
