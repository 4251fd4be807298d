/** The behavior library's JSON documents (public/assets/behavior), read for tests. */
import { readdirSync, readFileSync } from 'node:fs';
import { createNodeRegistry, validateTreeLibrary, type BehaviorTreeDef } from '../../../src/behavior/tree/index.ts';

/** The library folder. */
export const LIBRARY_DIR = new URL('../../../public/assets/behavior/', import.meta.url);

/** One library document, parsed (path relative to the folder, e.g. "events/chase.json"). */
export function libraryJson(path: string): unknown {
  return JSON.parse(readFileSync(new URL(path, LIBRARY_DIR), 'utf8'));
}

/** Every tree in trees/, validated together; throws with the diagnostics when one is wrong. */
export function libraryTrees(): Record<string, BehaviorTreeDef> {
  const docs = readdirSync(new URL('trees/', LIBRARY_DIR)).filter((f) => f.endsWith('.json')).sort().map((f) => libraryJson(`trees/${f}`));
  const v = validateTreeLibrary(docs, { registry: createNodeRegistry() });
  if (!v.ok) throw new Error(v.diagnostics.map((d) => d.message).join('; '));
  return v.library;
}
