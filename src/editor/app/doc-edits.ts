/**
 * Edits the app makes on the whole scene document, as transactions of change objects
 * (src/editor/document): the graph editors' relative changes put under their document's path
 * (`['characterTypes', i, 'posegraph']`, `['trees', i]`, `['events', i]`), a character's
 * fields from the inspector, a new event for a tree, a parameter default from a slider (one
 * merge key per drag, so a drag is one undo step).
 */
import type { PoseGraphDef } from '../../core/posegraph/index.ts';
import type { SceneDocument } from '../../runtime/scene/index.ts';
import type { Change, DocPath, Transaction } from '../document/index.ts';
import { paramDefaultTransaction } from '../posegraph/index.ts';

/** A relative change as the graph editors make it. */
export interface RelativeChange {
  readonly op: Change['op'];
  readonly path: DocPath;
  readonly value?: unknown;
  readonly previous?: unknown;
}

/** The changes with `prefix` in front of each path. */
export function prefixChanges(prefix: DocPath, changes: readonly RelativeChange[]): Change[] {
  return changes.map((c) => ({ ...c, path: [...prefix, ...c.path] }));
}

/** The index of the entry with `id` in one of the document's lists (-1: none). */
export function indexById(list: readonly { readonly id: string }[], id: string): number {
  return list.findIndex((e) => e.id === id);
}

/** A transaction of a pose graph edit of character type `typeIndex`. */
export function posegraphTransaction(typeIndex: number, changes: readonly RelativeChange[], label: string, mergeKey?: string): Transaction {
  return { label, changes: prefixChanges(['characterTypes', typeIndex, 'posegraph'], changes), ...(mergeKey !== undefined ? { mergeKey } : {}) };
}

/**
 * The slider's edit: parameter `name` of type `typeIndex`'s graph gets default `value`, under
 * merge key `param:<type>:<name>#<gesture>`; null when nothing changes.
 */
export function paramSliderTransaction(doc: SceneDocument, typeIndex: number, name: string, value: number, gesture: number): Transaction | null {
  const type = doc.characterTypes[typeIndex];
  const graph = type?.posegraph as PoseGraphDef | undefined;
  if (graph === undefined) return null;
  const result = paramDefaultTransaction(graph, name, value);
  if (!result.ok) return null;
  return posegraphTransaction(typeIndex, result.transaction.changes, `Set ${name} to ${value.toFixed(3)}`, `param:${type.id}:${name}#${gesture}`);
}

/** The character fields the inspector edits. */
export type CharacterField = 'position' | 'heading' | 'type' | 'personal';

/** Sets one field of character `id` (undefined removes it); null when there is no such character. */
export function characterFieldTransaction(doc: SceneDocument, id: string, field: CharacterField, value: unknown): Transaction | null {
  const i = indexById(doc.characters, id);
  if (i < 0) return null;
  return { label: `Set the ${field} of ${id}`, changes: [{ op: 'set', path: ['characters', i, field], value }] };
}

/** An id not used by any of `taken`: `base`, else `base2`, `base3`, ... */
export function freshId(base: string, taken: readonly { readonly id: string }[]): string {
  const used = new Set(taken.map((t) => t.id));
  if (!used.has(base)) return base;
  for (let n = 2; ; n++) if (!used.has(`${base}${n}`)) return `${base}${n}`;
}

/** A new event that runs tree `treeId` (priority 10, waiting when busy), appended to the events. */
export function newEventTransaction(doc: SceneDocument, treeId: string): { readonly tx: Transaction; readonly id: string } {
  const id = freshId(treeId, doc.events);
  const event = { id, tree: treeId, priority: 10, onBusy: 'wait', maxWait: 5, whileSitting: 'stand-first', args: {}, bindings: [] };
  return { id, tx: { label: `Add event ${id}`, changes: [{ op: 'insert', path: ['events', doc.events.length], value: event }] } };
}
