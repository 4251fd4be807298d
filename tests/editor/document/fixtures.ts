/**
 * Fixtures for the document model's tests: the validation options the editor uses (standard
 * registries, built-in gestures), the example scenes as opened documents, and deepFreeze, so
 * that any mutation of a document throws.
 */
import { readFileSync } from 'node:fs';
import { BUILTIN_GESTURE_NAMES } from '../../../src/assets/clips/index.ts';
import { createNodeRegistry } from '../../../src/behavior/tree/index.ts';
import { createStandardRegistry } from '../../../src/choreographers/index.ts';
import { validateSceneDocument, type SceneDocument, type SceneValidationOptions } from '../../../src/runtime/scene/index.ts';

/** The validation options of the editor (no Rapier: validation does not need it). */
export function makeValidation(): SceneValidationOptions {
  return {
    registry: createStandardRegistry(),
    nodes: createNodeRegistry(),
    hasClip: (_actor, clip) => (BUILTIN_GESTURE_NAMES as readonly string[]).includes(clip),
  };
}

/** The text of public/assets/scenes/<name>.json. */
export function exampleText(name: 'plaza' | 'conversation' | 'theatre'): string {
  return readFileSync(`public/assets/scenes/${name}.json`, 'utf8');
}

/** An example scene as the editor holds it (validated, defaults filled in). */
export function exampleDoc(name: 'plaza' | 'conversation' | 'theatre', validation = makeValidation()): SceneDocument {
  const v = validateSceneDocument(JSON.parse(exampleText(name)), validation);
  if (!v.ok) throw new Error(`${name} does not validate`);
  return v.scene;
}

/** Freezes a value and everything in it; returns it. */
export function deepFreeze<T>(value: T): T {
  if (typeof value === 'object' && value !== null && !Object.isFrozen(value)) {
    Object.freeze(value);
    for (const v of Object.values(value)) deepFreeze(v);
  }
  return value;
}
