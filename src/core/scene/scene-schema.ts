/**
 * The world section of the scene document (DESIGN.md section 9): a seed, character types (a
 * skeleton and a pose graph), characters placed in the world and the environment: what a
 * core world is built from. The scene document itself (src/runtime/scene: kind, schemaVersion,
 * behavior, camera, migrations) is built from these schemas, so they are the one source of
 * the world's types. Unknown fields are errors, not silently dropped.
 */
import { CharacterNavSchema, NavEnvironmentSchema } from '../nav/index.ts';
import { CapabilityBindingsSchema } from '../character/index.ts';
import { PoseGraphSchema } from '../posegraph/index.ts';
import { z } from '../zod.ts';

const Id = z.string().min(1).max(128);
const Vec3 = z.tuple([z.number().finite(), z.number().finite(), z.number().finite()]);

/** Where a character type's skeleton comes from (built-in only until the asset pipeline). */
export const SkeletonSourceSchema = z.strictObject({
  builtin: z.literal('referenceHumanoid'),
  /** Standing height in metres. */
  height: z.number().finite().min(0.3).max(3).optional(),
});

/** A character type: skeleton plus pose graph; one type drives many characters. */
export const CharacterTypeSchema = z.strictObject({
  id: Id,
  skeleton: SkeletonSourceSchema,
  posegraph: PoseGraphSchema,
  /** How Body capabilities drive the pose graph (src/core/character). */
  capabilities: CapabilityBindingsSchema.optional(),
});

/** A placed character. */
export const CharacterSchema = z.strictObject({
  id: Id,
  type: Id,
  /** World position of the root in metres. */
  position: Vec3.default([0, 0, 0]),
  /** Heading in radians about +Y; 0 faces +Z. */
  heading: z.number().finite().default(0),
  /** Standing height in metres, in place of its type's skeleton height (same range). */
  height: z.number().finite().min(0.3).max(3).optional(),
  /** Initial pose graph parameter values (set at once, no smoothing). */
  params: z.record(z.string().max(128), z.number().finite()).optional(),
  /** Its navigation agent and goals (needs the scene's environment); without it navigation leaves the root alone. */
  nav: CharacterNavSchema.optional(),
});

/** The fields of the world section (the scene document adds its own to them). */
export const worldSceneFields = {
  /** The seed every random stream derives from (uint32). */
  seed: z.number().int().min(0).max(0xffffffff),
  characterTypes: z.array(CharacterTypeSchema).max(256),
  characters: z.array(CharacterSchema).max(10000),
  /** Walkable geometry, obstacles and navmesh settings (src/core/nav/nav-schema.ts). Optional. */
  environment: NavEnvironmentSchema.optional(),
};

/** The world section of a scene: what createWorld takes. */
export const WorldSceneSchema = z.strictObject(worldSceneFields);

/** A world scene, parsed. */
export type WorldSceneDef = z.infer<typeof WorldSceneSchema>;
/** A world scene as authored (defaults not yet filled in). */
export type WorldSceneInput = z.input<typeof WorldSceneSchema>;
/** A character type definition. */
export type CharacterTypeDef = z.infer<typeof CharacterTypeSchema>;
/** A placed character definition. */
export type CharacterDef = z.infer<typeof CharacterSchema>;
