/**
 * The behavior tree document (DESIGN.md section 7): a plain-JSON `BehaviorTreeDef` with
 * typed parameters and one root node. Node arguments are JSON values; a string `"$name"`
 * refers to the tree's parameter `name` (the only way data flows: there is no blackboard).
 * The schema checks the shape only; node types, argument types, parameter references and
 * subtree calls are checked by `validateBehaviorTree` against a node registry.
 */
import { z } from '../../core/zod.ts';

/** The schema version this code reads and writes. */
export const BEHAVIOR_TREE_SCHEMA_VERSION = 1;

const Id = z.string().min(1).max(128);

/** A point in world space, metres: [x, y, z]. */
export const PointSchema = z.tuple([z.number().finite(), z.number().finite(), z.number().finite()]);

/** The types a tree parameter may have. */
export const ParamTypeSchema = z.enum(['actor', 'point', 'object', 'string', 'number']);

/** One declared parameter: its type and an optional default of that type. */
export const TreeParamSchema = z.discriminatedUnion('type', [
  z.strictObject({ type: z.literal('actor'), default: Id.optional(), description: z.string().max(512).optional() }),
  z.strictObject({ type: z.literal('object'), default: Id.optional(), description: z.string().max(512).optional() }),
  z.strictObject({ type: z.literal('point'), default: PointSchema.optional(), description: z.string().max(512).optional() }),
  z.strictObject({ type: z.literal('string'), default: z.string().max(4096).optional(), description: z.string().max(512).optional() }),
  z.strictObject({ type: z.literal('number'), default: z.number().finite().optional(), description: z.string().max(512).optional() }),
]);

/** A JSON value inside node arguments (checked against the node type's ports later). */
export type ArgJson = string | number | boolean | null | ArgJson[] | { [key: string]: ArgJson };

const ArgJsonSchema: z.ZodType<ArgJson> = z.lazy(() => z.union([
  z.string().max(4096), z.number().finite(), z.boolean(), z.null(),
  z.array(ArgJsonSchema).max(256),
  z.record(z.string().max(128), ArgJsonSchema),
]));

/** A tree node as written in a document. */
export interface TreeNodeDef {
  /** The node type: a key of the node registry (`sequence`, `wait`, `goTo`, ...). */
  type: string;
  /** Optional stable id, for the editor and for messages. */
  id?: string;
  /** Arguments by port name; `"$name"` refers to a tree parameter. */
  args?: { [port: string]: ArgJson };
  /** Children, in order (composites: any number; decorators: one; leaves: none). */
  children?: TreeNodeDef[];
}

/** A tree node: `{ type, id?, args?, children? }`; recursive. */
export const TreeNodeSchema: z.ZodType<TreeNodeDef> = z.lazy(() => z.strictObject({
  type: Id,
  id: Id.optional(),
  args: z.record(z.string().min(1).max(128), ArgJsonSchema).optional(),
  children: z.array(TreeNodeSchema).max(256).optional(),
}));

/** A behavior tree document. */
export const BehaviorTreeSchema = z.strictObject({
  kind: z.literal('behavior-tree'),
  schemaVersion: z.literal(BEHAVIOR_TREE_SCHEMA_VERSION),
  id: Id,
  description: z.string().max(2048).optional(),
  /** Declared parameters by name (no `$`). */
  params: z.record(z.string().regex(/^[A-Za-z_][A-Za-z0-9_]*$/).max(64), TreeParamSchema).default({}),
  root: TreeNodeSchema,
});

export type BehaviorTreeDef = z.infer<typeof BehaviorTreeSchema>;
export type TreeParamDef = z.infer<typeof TreeParamSchema>;
export type ParamType = z.infer<typeof ParamTypeSchema>;
export type Point = z.infer<typeof PointSchema>;
