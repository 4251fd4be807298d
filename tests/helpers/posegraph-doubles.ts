/**
 * Test doubles for pose graphs: the six choreographer types of the paper's Figure 3
 * (locomotion, sit, gesture generators; gaze, reach, ragdoll transformers), a 'jointLimit'
 * filter and a 'distance' probe, and a registry of all of them.
 *
 * Each choreographer double writes a recognisable pose: every joint it owns gets its rest
 * rotation followed by a turn of {@link DOUBLE_ANGLE_DEG}[type] degrees about +Z, and `has`
 * set. Doubles count their calls and keep the messages they receive; a settable `statusText`
 * and a probe's settable `fire` stand in for results (as BehaviorTree.CPP's test nodes do).
 * Pass a {@link DoubleLog} to find the instances a registry created, by node id.
 */
import type {
  BindContext, Choreographer, ChoreographerKind, ChoreographerType, FrameContext, Message,
} from '../../src/core/coordinator/choreographer.ts';
import { createChoreographerRegistry } from '../../src/core/coordinator/choreographer.ts';
import type {
  PoseFilter, PoseFilterType, PoseNodeBindContext, PoseNodeRegistry, PoseProbe, PoseProbeType,
} from '../../src/core/coordinator/pose-node-types.ts';
import { createPoseNodeRegistry } from '../../src/core/coordinator/pose-node-types.ts';
import { qFromAxisAngle, qMultiply } from '../../src/core/math/index.ts';
import type { Pose } from '../../src/core/pose/index.ts';
import { maskFromList, maskJointList, namedMask, type SkeletonDef } from '../../src/core/skeleton/index.ts';
import { z } from '../../src/core/zod.ts';
import figure3Json from '../core/posegraph/fixtures/figure3.json' with { type: 'json' };

/** The six Figure 3 choreographer type names. */
export const FIGURE3_TYPES = ['locomotion', 'sit', 'gesture', 'gaze', 'reach', 'ragdoll'] as const;
/** One of {@link FIGURE3_TYPES}. */
export type Figure3Type = (typeof FIGURE3_TYPES)[number];

/** The turn about +Z, in degrees, that each double applies to its joints. */
export const DOUBLE_ANGLE_DEG: Readonly<Record<Figure3Type, number>> = {
  locomotion: 10, sit: 20, gesture: 30, gaze: 40, reach: 50, ragdoll: 60,
};

/** Which doubles are generators and which transformers. */
export const DOUBLE_KIND: Readonly<Record<Figure3Type, ChoreographerKind>> = {
  locomotion: 'generator', sit: 'generator', gesture: 'generator',
  gaze: 'transformer', reach: 'transformer', ragdoll: 'transformer',
};

/** The joints of the gaze double: spine up to the head. */
export const GAZE_JOINTS = ['spine', 'chest', 'upperChest', 'neck', 'head'] as const;

/** Params every choreographer double accepts (both optional; anything else is rejected). */
export const DoubleParamsSchema = z.strictObject({
  speed: z.number().finite().nonnegative().optional(),
  target: z.string().max(64).optional(),
});
/** Params of a choreographer double. */
export type DoubleParams = z.infer<typeof DoubleParamsSchema>;

/** A choreographer double's instance, with what it saw. */
export interface ChoreographerDouble extends Choreographer {
  readonly type: Figure3Type;
  readonly id: string;
  readonly params: DoubleParams;
  /** Its joints (indices, ascending). */
  readonly joints: Int16Array;
  readonly state: { updates: number; received: Message[]; broadcasts: Message[] };
  /** What `status()` returns; settable. Default "running". */
  statusText: string;
}

/** A filter or probe double's instance. */
export interface PoseNodeDouble {
  readonly type: 'jointLimit' | 'distance';
  readonly id: string;
  readonly params: Record<string, unknown>;
  readonly state: { calls: number };
  /** Probe only: when true, each check broadcasts `{ type: params.message ?? "distance" }`. */
  fire: boolean;
}

/** Where registries built here record the instances they create, by node id (latest wins). */
export interface DoubleLog {
  readonly choreographers: Map<string, ChoreographerDouble>;
  readonly filters: Map<string, PoseNodeDouble & PoseFilter>;
  readonly probes: Map<string, PoseNodeDouble & PoseProbe>;
}

/** An empty {@link DoubleLog}. */
export function createDoubleLog(): DoubleLog {
  return { choreographers: new Map(), filters: new Map(), probes: new Map() };
}

/** The default joints of each double on `skeleton`. */
export function doubleDefaultJoints(type: Figure3Type, skeleton: SkeletonDef): Uint8Array {
  switch (type) {
    case 'locomotion':
    case 'sit':
      return namedMask(skeleton, 'fullBody');
    case 'gesture':
    case 'ragdoll':
      return namedMask(skeleton, 'upperBody');
    case 'gaze':
      return maskFromList(skeleton, GAZE_JOINTS).mask;
    case 'reach':
      return namedMask(skeleton, 'rightArm');
  }
}

function createDouble(type: Figure3Type, params: DoubleParams, bind: BindContext): ChoreographerDouble {
  const turn = qFromAxisAngle(new Float32Array(4), 0, 0, 0, 1, (DOUBLE_ANGLE_DEG[type] * Math.PI) / 180);
  const joints = maskJointList(bind.mask);
  const restR = bind.skeleton.restR;
  const double: ChoreographerDouble = {
    type,
    id: bind.id,
    params,
    joints,
    state: { updates: 0, received: [], broadcasts: [] },
    statusText: 'running',
    update(_frame: FrameContext, shadow: Pose): void {
      double.state.updates++;
      for (let k = 0; k < joints.length; k++) {
        const j = joints[k];
        qMultiply(shadow.r, 4 * j, restR, 4 * j, turn, 0);
        shadow.has[j] = 1;
      }
    },
    receive(message: Message): void {
      double.state.received.push(message);
    },
    onBroadcast(message: Message): void {
      double.state.broadcasts.push(message);
    },
    status: () => double.statusText,
  };
  return double;
}

/** The choreographer double type called `type`; instances are recorded in `log` when given. */
export function makeDoubleType(type: Figure3Type, log?: DoubleLog): ChoreographerType<DoubleParams> {
  return {
    type,
    kind: DOUBLE_KIND[type],
    paramsSchema: DoubleParamsSchema,
    defaultJoints: (skeleton) => doubleDefaultJoints(type, skeleton),
    create(params, bind) {
      const double = createDouble(type, params, bind);
      log?.choreographers.set(bind.id, double);
      return double;
    },
    description: `test double: turns its joints ${DOUBLE_ANGLE_DEG[type]} degrees about +Z`,
  };
}

/** Params of the 'jointLimit' filter double. */
export const JointLimitParamsSchema = z.strictObject({ maxAngleDeg: z.number().positive().optional() });
/** Params of the 'distance' probe double. */
export const DistanceParamsSchema = z.strictObject({
  joint: z.string().optional(),
  threshold: z.number().optional(),
  message: z.string().optional(),
});

/** A 'jointLimit' filter double: counts `apply` calls and leaves the pose as it is. */
export function makeJointLimitType(log?: DoubleLog): PoseFilterType<z.infer<typeof JointLimitParamsSchema>> {
  return {
    type: 'jointLimit',
    paramsSchema: JointLimitParamsSchema,
    create(params, bind: PoseNodeBindContext) {
      const filter: PoseNodeDouble & PoseFilter = {
        type: 'jointLimit', id: bind.id, params, state: { calls: 0 }, fire: false,
        apply(): void {
          filter.state.calls++;
        },
      };
      log?.filters.set(bind.id, filter);
      return filter;
    },
  };
}

/** A 'distance' probe double: counts checks and broadcasts on each one while `fire` is set. */
export function makeDistanceType(log?: DoubleLog): PoseProbeType<z.infer<typeof DistanceParamsSchema>> {
  return {
    type: 'distance',
    paramsSchema: DistanceParamsSchema,
    create(params, bind: PoseNodeBindContext) {
      const message: Message = { type: params.message ?? 'distance', data: { probe: bind.id } };
      const probe: PoseNodeDouble & PoseProbe = {
        type: 'distance', id: bind.id, params, state: { calls: 0 }, fire: false,
        check(frame: FrameContext): void {
          probe.state.calls++;
          if (probe.fire) frame.bus.broadcast(message);
        },
      };
      log?.probes.set(bind.id, probe);
      return probe;
    },
  };
}

/**
 * A registry with the six Figure 3 choreographer doubles, the 'jointLimit' filter double and
 * the 'distance' probe double. Every instance it creates is recorded in `log` when given.
 */
export function makeFigure3Registry(log?: DoubleLog): PoseNodeRegistry {
  // The registry builders take `XType<never>[]`, which a typed `XType<P>` does not satisfy
  // (zod's output type is covariant); erase P here until their signatures accept it.
  const types = FIGURE3_TYPES.map((t) => makeDoubleType(t, log) as unknown as ChoreographerType<never>);
  const choreographers = createChoreographerRegistry(types);
  return createPoseNodeRegistry(
    choreographers,
    [makeJointLimitType(log) as unknown as PoseFilterType<never>],
    [makeDistanceType(log) as unknown as PoseProbeType<never>],
  );
}

/** A pose graph document as plain, freely editable JSON (for fixtures and mutations). */
export interface EditableGraphDoc {
  [key: string]: unknown;
  params: Record<string, unknown>;
  nodes: Record<string, unknown>[];
  edges: Record<string, unknown>[];
}

/**
 * A fresh deep copy of the paper's Figure 3 graph (tests/core/posegraph/fixtures/figure3.json):
 * nodes 0-5 locomotion, sit, gesture, gaze, reach, ragdoll; 6-9 blend1..blend4; 10 output;
 * edges in the order DESIGN.md section 4 lists them, column by column.
 */
export function figure3Doc(): EditableGraphDoc {
  return structuredClone(figure3Json) as unknown as EditableGraphDoc;
}
