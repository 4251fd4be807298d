/**
 * Scene validation: the schema, then each character type's pose graph against the
 * registry and its skeleton, then cross-references (character types that exist, unique ids).
 */
import { diagnostic, hasErrors, type Diagnostic } from '../diagnostics/index.ts';
import type { PoseNodeRegistry } from '../coordinator/index.ts';
import { validateCapabilities } from '../character/index.ts';
import { validatePoseGraph } from '../posegraph/index.ts';
import { createReferenceHumanoid, type SkeletonDef } from '../skeleton/index.ts';
import { SceneSchema, type CharacterTypeDef, type SceneDef } from './scene-schema.ts';

/** The result of validating a scene document. */
export type SceneValidation =
  | { readonly ok: true; readonly scene: SceneDef; readonly diagnostics: readonly Diagnostic[] }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/**
 * Builds the skeleton a character type names, at `height` metres when given (a character's
 * own height, in place of the type's). Bind-time: allocates.
 */
export function skeletonForType(type: CharacterTypeDef, height?: number): SkeletonDef {
  return createReferenceHumanoid({ height: height ?? type.skeleton.height });
}

/** Validates any value as a scene document; never throws. */
export function validateScene(input: unknown, registry: PoseNodeRegistry): SceneValidation {
  const parsed = SceneSchema.safeParse(input);
  if (!parsed.success) {
    return {
      ok: false,
      diagnostics: parsed.error.issues.map((i) => diagnostic('scene/schema', i.path.map((p) => (typeof p === 'symbol' ? String(p) : p)), i.message)),
    };
  }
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
