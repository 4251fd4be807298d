/**
 * The registry of every choreographer, filter and probe type the project ships. A fresh
 * registry per call (registries are passed in, never module singletons).
 */
import { createChoreographerRegistry, createPoseNodeRegistry, standardFilterTypes, standardProbeTypes, type PoseNodeRegistry } from '../core/coordinator/index.ts';
import { aimOffsetType } from './aim-offset/index.ts';
import { clipPlayerType } from './clip-player/index.ts';

/** A registry with clipPlayer, aimOffset and the standard filters and probes. */
export function createStandardRegistry(): PoseNodeRegistry {
  return createPoseNodeRegistry(
    createChoreographerRegistry([clipPlayerType, aimOffsetType]),
    [...standardFilterTypes],
    [...standardProbeTypes],
  );
}
