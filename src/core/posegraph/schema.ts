/**
 * The pose dataflow graph document (DESIGN.md section 4): one zod schema, the single source
 * of its types.
 *
 * Nodes: `choreographer` (a generator with no input or a transformer with one input),
 * `blend` (n ordered inputs, each edge with a weight expression, optionally additive),
 * `filter` (one input: joint-limit clamp, temporal smoothing), `probe` (one input, passes the
 * pose through and broadcasts a message when a condition on it holds) and one `output`.
 * Editor layout lives in `layout` and is never read by the runtime.
 */
import { z } from '../zod.ts';

/** Current schema version of the pose graph document. */
export const POSEGRAPH_SCHEMA_VERSION = 1;

const Id = z.string().min(1).max(128);

/** A blend-weight parameter: default value, smoothing rate (units/s), clamping. */
export const ParamDefSchema = z.strictObject({
  default: z.number().finite(),
  /** Units per second at which the current value follows the target. Default 2. */
  rate: z.number().finite().positive().optional(),
  /** Clamp to [epsilon, 1 - epsilon] (the default) rather than [min, max]. */
  min: z.number().finite().optional(),
  max: z.number().finite().optional(),
});

const JsonRecord = z.record(z.string(), z.unknown());

export const ChoreographerNodeSchema = z.strictObject({
  id: Id,
  type: z.literal('choreographer'),
  /** The registered choreographer type name, e.g. "clipPlayer". */
  choreographer: z.string().min(1).max(128),
  /** Parameters for that type, validated against its own schema. */
  params: JsonRecord.optional(),
  /** Overrides the type's default joints: joint names, bone names or "@mask" names. */
  joints: z.array(z.string().max(128)).max(1024).optional(),
});

export const BlendNodeSchema = z.strictObject({
  id: Id,
  type: z.literal('blend'),
  /** Gauss-Newton steps of the geodesic mean after the linear average; 0 or absent = off. */
  accurateSteps: z.number().int().min(0).max(8).optional(),
});

export const FilterNodeSchema = z.strictObject({
  id: Id,
  type: z.literal('filter'),
  /** The filter kind: "jointLimit" or "smooth" (registered filters). */
  filter: z.string().min(1).max(128),
  params: JsonRecord.optional(),
});

export const ProbeNodeSchema = z.strictObject({
  id: Id,
  type: z.literal('probe'),
  /** The probe kind, e.g. "distance" (registered probes). */
  probe: z.string().min(1).max(128),
  params: JsonRecord.optional(),
});

export const OutputNodeSchema = z.strictObject({
  id: Id,
  type: z.literal('output'),
});

export const PoseGraphNodeSchema = z.discriminatedUnion('type', [
  ChoreographerNodeSchema, BlendNodeSchema, FilterNodeSchema, ProbeNodeSchema, OutputNodeSchema,
]);

export const PoseGraphEdgeSchema = z.strictObject({
  from: Id,
  to: Id,
  /** A weight expression (product of numbers, params p and complements (1-p)) or a number. */
  weight: z.union([z.string().max(1024), z.number().finite()]).optional(),
  /** The input's position in a blend's ordered inputs; edges without one follow in list order. */
  input: z.number().int().min(0).max(255).optional(),
  /** Marks a blend input additive: its difference from the rest pose is added on top. */
  additive: z.boolean().optional(),
});

export const PoseGraphSchema = z.strictObject({
  kind: z.literal('posegraph'),
  schemaVersion: z.literal(POSEGRAPH_SCHEMA_VERSION),
  params: z.record(z.string().regex(/^[A-Za-z_][A-Za-z0-9_]*$/), ParamDefSchema).default({}),
  nodes: z.array(PoseGraphNodeSchema).max(1024),
  edges: z.array(PoseGraphEdgeSchema).max(4096),
  /** Bypass threshold for simulation level of detail; default 0.01 (DESIGN.md section 4). */
  lodThreshold: z.number().min(0).max(1).optional(),
  /** Epsilon that keeps clamped parameters inside [e, 1 - e]; default 0.001. */
  epsilon: z.number().min(0).max(0.1).optional(),
  /** Editor-only node positions; the runtime never reads them. */
  layout: z.record(z.string(), z.strictObject({
    x: z.number(), y: z.number(),
    /** Editor flags, applied by the editor (effectiveGraph) before the graph runs. */
    mute: z.boolean().optional(), solo: z.boolean().optional(),
  })).optional(),
});

/** A pose graph document. */
export type PoseGraphDef = z.infer<typeof PoseGraphSchema>;
/** One node of a pose graph. */
export type PoseGraphNode = z.infer<typeof PoseGraphNodeSchema>;
/** One edge of a pose graph. */
export type PoseGraphEdge = z.infer<typeof PoseGraphEdgeSchema>;
/** A parameter definition. */
export type ParamDef = z.infer<typeof ParamDefSchema>;
