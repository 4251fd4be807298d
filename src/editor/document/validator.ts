/**
 * The validation the document store runs after every change: the scene document validator
 * of src/runtime/scene against the registries the editor has, as a plain function of the
 * document so that tests and hosts can inject their own.
 */
import type { Diagnostic } from '../../core/diagnostics/index.ts';
import { validateSceneDocument, type SceneValidationOptions } from '../../runtime/scene/index.ts';

/** Validates a (possibly mid-edit) document; returns every diagnostic, errors included. */
export type DocumentValidator = (doc: unknown) => readonly Diagnostic[];

/** A validator for the store: `validateSceneDocument(doc, options).diagnostics`. */
export function sceneValidator(options: SceneValidationOptions): DocumentValidator {
  return (doc) => validateSceneDocument(doc, options).diagnostics;
}
