/**
 * Filter and probe node types (DESIGN.md section 4) and the registry of everything a pose
 * graph can name. A filter transforms a pose without a private model; a probe reads a pose
 * and broadcasts when a condition holds. Both keep plain-data `state`.
 */
import type { SkeletonDef } from '../skeleton/index.ts';
import type { z } from '../zod.ts';
import type { ChoreographerRegistry, FrameContext } from './choreographer.ts';
import type { Pose } from '../pose/index.ts';

/** What a filter or probe is given once, when its graph is bound. */
export interface PoseNodeBindContext {
  readonly skeleton: SkeletonDef;
  readonly id: string;
}

/** A running filter: rewrites `pose` in place. Must not allocate. */
export interface PoseFilter {
  readonly state: object;
  apply(frame: FrameContext, pose: Pose): void;
}

/** A running probe: reads `pose`, may broadcast through `frame.bus`. Must not allocate. */
export interface PoseProbe {
  readonly state: object;
  check(frame: FrameContext, pose: Pose): void;
}

/** A registered filter type. Its params are validated against `paramsSchema` at bind time. */
export interface PoseFilterType<P = unknown> {
  readonly type: string;
  readonly paramsSchema: z.ZodType<P>;
  create(params: P, bind: PoseNodeBindContext): PoseFilter;
  readonly description?: string;
}

/** A registered probe type. */
export interface PoseProbeType<P = unknown> {
  readonly type: string;
  readonly paramsSchema: z.ZodType<P>;
  create(params: P, bind: PoseNodeBindContext): PoseProbe;
  readonly description?: string;
}

/** Everything a pose graph may name: choreographers, filters and probes by type name. */
export interface PoseNodeRegistry {
  readonly choreographers: ChoreographerRegistry;
  readonly filters: ReadonlyMap<string, PoseFilterType>;
  readonly probes: ReadonlyMap<string, PoseProbeType>;
}

// eslint-disable-next-line @typescript-eslint/no-explicit-any
type AnyFilterType = PoseFilterType<any>;
// eslint-disable-next-line @typescript-eslint/no-explicit-any
type AnyProbeType = PoseProbeType<any>;

/** Builds a pose node registry. Duplicate names are programmer errors. */
export function createPoseNodeRegistry(
  choreographers: ChoreographerRegistry,
  filters: readonly AnyFilterType[] = [],
  probes: readonly AnyProbeType[] = [],
): PoseNodeRegistry {
  const f = new Map<string, PoseFilterType>();
  for (const t of filters) {
    if (f.has(t.type)) throw new Error(`[coordinator] duplicate filter type "${t.type}"`);
    f.set(t.type, t as PoseFilterType);
  }
  const p = new Map<string, PoseProbeType>();
  for (const t of probes) {
    if (p.has(t.type)) throw new Error(`[coordinator] duplicate probe type "${t.type}"`);
    p.set(t.type, t as PoseProbeType);
  }
  return { choreographers, filters: f, probes: p };
}
