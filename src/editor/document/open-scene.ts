/**
 * Opening a scene file: JSON parse, then migration and validation (src/runtime/scene). A file
 * that is not JSON (`editor/not-json`), not a scene (`editor/not-a-scene`) or a scene with
 * errors opens nothing: the result carries the diagnostics, and `openInto` leaves the
 * store's current document as it was. A scene with only warnings opens, with them.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { validateSceneDocument, type SceneDocument, type SceneValidationOptions } from '../../runtime/scene/index.ts';
import type { DocumentStore } from './store.ts';

/** The outcome of opening a file. */
export type OpenResult =
  | {
    readonly ok: true;
    /** Migrated to the current version, defaults filled in. */
    readonly doc: SceneDocument;
    readonly name: string;
    /** Warnings and notes (no errors). */
    readonly diagnostics: readonly Diagnostic[];
    /** The version the file was written in, when older than the current one. */
    readonly migratedFrom?: number;
  }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

const refuse = (d: Diagnostic): OpenResult => ({ ok: false, diagnostics: [d] });

/** Opens an already parsed JSON value as the scene file `name`. */
export function openValue(value: unknown, name: string, validation: SceneValidationOptions): OpenResult {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    return refuse(diagnostic('editor/not-a-scene', [], `"${name}" holds ${Array.isArray(value) ? 'an array' : `a ${value === null ? 'null' : typeof value}`}, not a scene document`));
  }
  const kind = (value as { kind?: unknown }).kind;
  if (kind !== 'adapt-scene') {
    const what = typeof kind === 'string' ? `a "${kind}" document` : 'a JSON object without kind "adapt-scene"';
    return refuse(diagnostic('editor/not-a-scene', ['kind'], `"${name}" is ${what}, not a scene`));
  }
  const v = validateSceneDocument(value, validation);
  if (!v.ok) return { ok: false, diagnostics: v.diagnostics };
  return { ok: true, doc: v.scene, name, diagnostics: v.diagnostics, ...(v.migratedFrom !== undefined ? { migratedFrom: v.migratedFrom } : {}) };
}

/** Opens scene JSON text (a leading byte order mark is allowed) as the file `name`. */
export function openText(text: string, name: string, validation: SceneValidationOptions): OpenResult {
  let value: unknown;
  try {
    value = JSON.parse(text.startsWith('\uFEFF') ? text.slice(1) : text);
  } catch (e) {
    return refuse(diagnostic('editor/not-json', [], `"${name}" is not JSON: ${e instanceof Error ? e.message : String(e)}`));
  }
  return openValue(value, name, validation);
}

/**
 * Opens text into a store: on success the store's document is replaced (reason "open", a
 * fresh history); on failure the store is left alone. Returns the result either way, for
 * the UI to show its diagnostics.
 */
export function openInto(store: DocumentStore, text: string, name: string, validation: SceneValidationOptions): OpenResult {
  const result = openText(text, name, validation);
  if (result.ok) store.getState().replaceDocument(result.doc, 'open', result.name);
  return result;
}
