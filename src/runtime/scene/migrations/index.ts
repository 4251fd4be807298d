/**
 * Scene document migrations: one function per version step, applied in order to documents
 * older than SCENE_SCHEMA_VERSION before the schema sees them. Each version has a golden file
 * here (`golden/v<N>.json`): the test migrates every golden to the current version and
 * checks it against the current one's golden, so a step that changes meaning shows.
 * A document newer than this code, or whose version is not an integer, is refused
 * (`scene/version`), never guessed at.
 */
import { diagnostic, type Diagnostic } from '../../../core/diagnostics/index.ts';
import { SCENE_SCHEMA_VERSION } from '../schema.ts';
import { migrateV1ToV2 } from './v1-to-v2.ts';

/** A JSON object. */
export type JsonObject = { readonly [key: string]: unknown };

/** migrations[v] takes a version v document to version v + 1. */
const MIGRATIONS: Readonly<Record<number, (doc: JsonObject) => JsonObject>> = {
  1: migrateV1ToV2,
};

/** The outcome: the document at the current version, or why not. */
export type MigrationResult =
  | { readonly ok: true; readonly doc: JsonObject; readonly from: number }
  | { readonly ok: false; readonly diagnostics: readonly Diagnostic[] };

/**
 * Brings a scene document to the current version. Values that are not objects, or have no
 * numeric schemaVersion, are passed through unchanged for the schema to report.
 */
export function migrateScene(input: unknown): MigrationResult | { readonly ok: true; readonly doc: unknown; readonly from: null } {
  if (typeof input !== 'object' || input === null || Array.isArray(input)) return { ok: true, doc: input, from: null };
  const doc = input as JsonObject;
  const v = doc.schemaVersion;
  if (typeof v !== 'number') return { ok: true, doc, from: null };
  if (!Number.isInteger(v) || v < 1 || v > SCENE_SCHEMA_VERSION) {
    const why = v > SCENE_SCHEMA_VERSION ? `made by a newer adapt-web (version ${v}; this one reads 1 to ${SCENE_SCHEMA_VERSION})` : `${v} is not a scene version (1 to ${SCENE_SCHEMA_VERSION})`;
    return { ok: false, diagnostics: [diagnostic('scene/version', ['schemaVersion'], why)] };
  }
  let out = doc;
  for (let k = v; k < SCENE_SCHEMA_VERSION; k++) out = MIGRATIONS[k](out);
  return { ok: true, doc: out, from: v };
}
