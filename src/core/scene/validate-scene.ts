/**
 * World scene validation: the schema (an unknown field is `scene/unknown-field` at its path,
 * any other mismatch `scene/schema`), then each character type's pose graph against the
 * registry and its skeleton, then cross-references (character types that exist, unique ids).
 */
import { diagnostic, hasErrors, type Diagnostic } from '../diagnostics/index.ts';
import type { PoseNodeRegistry } from '../coordinator/index.ts';
import { validateCapabilities } from '../character/index.ts';
import { validatePoseGraph } from '../posegraph/index.ts';
import { createReferenceHumanoid, type SkeletonDef } from '../skeleton/index.ts';
import type { z } from '../zod.ts';
import { WorldSceneSchema, type CharacterTypeDef, type WorldSceneDef } from './scene-schema.ts';

/** The result of validating a scene document. */
export type SceneValidation =
  | { readonly ok: true; readonly scene: WorldSceneDef; readonly diagnostics: readonly Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/**
 * Builds the skeleton a character type names, at `height` metres when given (a character's
 * own height, in place of the type's). Bind-time: allocates.
 */
export function skeletonForType(type: CharacterTypeDef, height?: number): SkeletonDef {
  return createReferenceHumanoid({ height: height ?? type.skeleton.height });
}

/**
 * The diagnostics of a failed scene parse: one `scene/unknown-field` per unknown key (its
 * path ends with the key), one `scene/schema` per other issue.
 */
export function sceneSchemaDiagnostics(error: z.ZodError): Diagnostic[] {
  const out: Diagnostic[] = [];
  for (const i of error.issues) {
    const path = i.path.map((p) => (typeof p === 'symbol' ? String(p) : p));
    if (i.code === 'unrecognized_keys') for (const k of i.keys) out.push(diagnostic('scene/unknown-field', [...path, k], `unknown field "${k}"`));
    else out.push(diagnostic('scene/schema', path, i.message));
  }
  return out;
}

/** Validates any value as the world section of a scene; never throws. */
export function validateWorldScene(input: unknown, registry: PoseNodeRegistry): SceneValidation {
  const parsed = WorldSceneSchema.safeParse(input);
  if (!parsed.success) return { ok: false, diagnostics: sceneSchemaDiagnostics(parsed.error) };
  const scene = parsed.data;
  const diagnostics: Diagnostic[] = [];
  const typeIds = new Set<string>();
  scene.characterTypes.forEach((type, i) => {
    if (typeIds.has(type.id)) diagnostics.push(diagnostic('scene/duplicate-id', ['characterTypes', i, 'id'], `character type "${type.id}" is defined twice`));
    typeIds.add(type.id);
    const graph = validatePoseGraph(type.posegraph, registry, skeletonForType(type));
    for (const d of graph.diagnostics) diagnostics.push({ ...d, path: ['characterTypes', i, 'posegraph', ...d.path] });
    if (graph.ok && type.capabilities) {
      for (const d of validateCapabilities(type.capabilities, graph.graph, registry)) diagnostics.push({ ...d, path: ['characterTypes', i, ...d.path] });
    }
  });
  const ids = new Set<string>();
  scene.characters.forEach((c, i) => {
    if (ids.has(c.id)) diagnostics.push(diagnostic('scene/duplicate-id', ['characters', i, 'id'], `character "${c.id}" is defined twice`));
    ids.add(c.id);
    if (!typeIds.has(c.type)) diagnostics.push(diagnostic('scene/unknown-type', ['characters', i, 'type'], `character "${c.id}" names unknown type "${c.type}"`));
  });
  if (hasErrors(diagnostics)) return { ok: false, diagnostics };
  return { ok: true, scene, diagnostics };
}
