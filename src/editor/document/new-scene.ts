/**
 * The document "New" starts from: one character of the default character type
 * (public/assets/character-types/default.json) standing on a 10 m ground plane walked by the
 * simple navigator, a camera looking at it, nothing else. Parsed through the scene schema, so
 * it has the same shape as an opened file (defaults filled in).
 */
import defaultType from '../../../public/assets/character-types/default.json' with { type: 'json' };
import { SCENE_SCHEMA_VERSION, SceneDocumentSchema, type SceneDocument } from '../../runtime/scene/index.ts';

/** The template's input form (before defaults). */
function template(): unknown {
  const type = structuredClone(defaultType);
  return {
    kind: 'adapt-scene',
    schemaVersion: SCENE_SCHEMA_VERSION,
    title: 'Untitled scene',
    seed: 1,
    environment: { navigator: 'simple', ground: { min: [-5, -5], max: [5, 5] }, boxes: [] },
    characterTypes: [type],
    characters: [{ id: 'ann', type: type.id, position: [0, 0, 0], heading: 0, nav: { goals: [] } }],
    camera: { position: [0, 2, 5], target: [0, 1, 0], fov: 45 },
  };
}

/** A new document from the template (a fresh copy each call). */
export function newScene(): SceneDocument {
  const parsed = SceneDocumentSchema.safeParse(template());
  if (!parsed.success) throw new Error(`[editor] the new-scene template does not match the scene schema: ${parsed.error.message}`);
  return parsed.data;
}
