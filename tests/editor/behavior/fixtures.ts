/**
 * Fixtures for the behavior editor tests: the library's tree and event documents as the
 * files hold them (public/assets/behavior), a registry, small tree builders with defaults,
 * and `applyEdit`, which applies an accepted edit's changes (and fails the test on a refusal).
 */
import { readdirSync, readFileSync } from 'node:fs';
import { expect } from 'vitest';
import { createNodeRegistry, validateBehaviorTree, type TreeNodeDef } from '../../../src/behavior/tree/index.ts';
import { applyDocChanges } from '../../../src/editor/behavior/doc-change.ts';
import type { EventDocument, TreeDocument } from '../../../src/editor/behavior/tree-document.ts';
import type { EditResult } from '../../../src/editor/behavior/tree-edits.ts';

const dir = new URL('../../../public/assets/behavior/', import.meta.url);

function load<T>(sub: string): { file: string; doc: T }[] {
  return readdirSync(new URL(`${sub}/`, dir)).filter((f) => f.endsWith('.json')).sort()
    .map((file) => ({ file, doc: JSON.parse(readFileSync(new URL(`${sub}/${file}`, dir), 'utf8')) as T }));
}

/** Every library tree document, as written. */
export const LIBRARY_TREES = load<TreeDocument>('trees');
/** Every library event document, as written. */
export const LIBRARY_EVENTS = load<EventDocument>('events');

/** A library tree by id. */
export function libraryTree(id: string): TreeDocument {
  const t = LIBRARY_TREES.find((x) => x.doc.id === id);
  if (t === undefined) throw new Error(`no library tree ${id}`);
  return t.doc;
}

export const registry = createNodeRegistry();

/** A tree document with defaults: id 't', no params, the given root. */
export function makeTree(root: TreeNodeDef, params: TreeDocument['params'] = {}): TreeDocument {
  return { kind: 'behavior-tree', schemaVersion: 1, id: 't', params, root };
}

/** wait leaves named w0..w(n-1). */
export function waits(n: number): TreeNodeDef[] {
  return Array.from({ length: n }, (_, k) => ({ type: 'wait', id: `w${k}`, args: { duration: k + 1 } }));
}

/**
 * A tree with a sequence root over: a selector of two waits, a loop decorator around a
 * wait, an empty invert decorator, and a weighted selector of three waits with weights.
 */
export function sampleTree(): TreeDocument {
  return makeTree({
    type: 'sequence', id: 'top', children: [
      { type: 'selector', id: 'sel', children: waits(2) },
      { type: 'loop', id: 'loop', args: { count: 2 }, children: [{ type: 'wait', id: 'inLoop', args: { duration: 1 } }] },
      { type: 'invert', id: 'inv', children: [] },
      { type: 'weightedSelector', id: 'ws', args: { weights: [1, 2, 3] }, children: waits(3).map((w, k) => ({ ...w, id: `ws${k}` })) },
    ],
  });
}

/** The document after an edit's changes; fails when the edit was refused. */
export function applyEdit<T>(doc: T, r: EditResult): T {
  if (!r.ok) expect.fail(`edit refused: ${r.reason}`);
  return applyDocChanges(doc, r.changes);
}

/** The codes of validating a tree document with the standard registry. */
export function validationCodes(tree: TreeDocument): string[] {
  return validateBehaviorTree(tree, { registry }).diagnostics.map((d) => d.code);
}
