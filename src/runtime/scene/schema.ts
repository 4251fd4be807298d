/**
 * The scene document (DESIGN.md section 9): one zod schema, the single source of its types.
 * `{ kind: "adapt-scene", schemaVersion, seed, environment, characterTypes, characters,
 * smartObjects, props, trees, events, triggers, camera }`. The world section's fields come
 * from core (src/core/scene), the behavior parts from src/behavior; characters add their
 * behavior (tags, a personal tree). Unknown fields are errors (`scene/unknown-field` at their
 * JSON path), never silently dropped. Older versions are migrated first (migrations/).
 */
import { SmartObjectSchema } from '../../behavior/objects/index.ts';
import { BallThrowSchema, PropSchema } from '../../behavior/props/index.ts';
import { EventDefSchema, TriggerSchema } from '../../behavior/scheduler/index.ts';
import { BehaviorTreeSchema } from '../../behavior/tree/index.ts';
import { CharacterSchema, worldSceneFields } from '../../core/scene/index.ts';
import { z } from '../../core/zod.ts';

/** The version this code writes and reads (older ones are migrated). */
export const SCENE_SCHEMA_VERSION = 2;

const Id = z.string().min(1).max(128);
const Vec3 = z.tuple([z.number().finite(), z.number().finite(), z.number().finite()]);

/** A character's personal tree: a tree of the scene's `trees` and its arguments. */
export const PersonalTreeSchema = z.strictObject({
  tree: Id,
  args: z.record(z.string().min(1).max(64), z.unknown()).default({}),
});

/** A placed character with its behavior. */
export const SceneCharacterSchema = CharacterSchema.extend({
  /** Tags that event bindings query ("the two nearest idle actors tagged friend"). */
  tags: z.array(Id).max(32).default([]),
  /** The tree it runs when no event holds it. */
  personal: PersonalTreeSchema.optional(),
});

/** A ball thrown at a simulated time. */
export const ThrowSchema = z.strictObject({
  /** Simulated seconds; it flies from the first frame at or after it. */
  at: z.number().finite().min(0).max(1e6),
  ball: BallThrowSchema,
});

/** Where the viewer's camera starts. */
export const CameraSchema = z.strictObject({
  position: Vec3,
  target: Vec3,
  /** Vertical field of view in degrees. */
  fov: z.number().finite().min(5).max(150).default(45),
});

/** The scene document, current version. */
export const SceneDocumentSchema = z.strictObject({
  kind: z.literal('adapt-scene'),
  schemaVersion: z.literal(SCENE_SCHEMA_VERSION),
  title: z.string().max(256).optional(),
  description: z.string().max(8192).optional(),
  ...worldSceneFields,
  characters: z.array(SceneCharacterSchema).max(10000),
  /** Chairs, theatre rows, doors, phones (src/behavior/objects). */
  smartObjects: z.array(SmartObjectSchema).max(10000).default([]),
  /** Props that can be attached to joints (src/behavior/props). */
  props: z.array(PropSchema).max(10000).default([]),
  /** The behavior trees personal trees, events and subtree calls name. */
  trees: z.array(BehaviorTreeSchema).max(1000).default([]),
  /** Events that triggers, the page and the API start by id. */
  events: z.array(EventDefSchema).max(1000).default([]),
  triggers: z.array(TriggerSchema).max(1000).default([]),
  /** Balls thrown at given simulated times (a hit is a `hit` message and an impulse). */
  throws: z.array(ThrowSchema).max(1000).default([]),
  camera: CameraSchema.optional(),
});

/** A scene document, parsed (defaults filled in). */
export type SceneDocument = z.infer<typeof SceneDocumentSchema>;
/** A scene document as written. */
export type SceneDocumentInput = z.input<typeof SceneDocumentSchema>;
/** A placed character of the document. */
export type SceneCharacter = z.infer<typeof SceneCharacterSchema>;
