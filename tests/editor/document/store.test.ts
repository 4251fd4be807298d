/**
 * The document store: edits validated after every change (an invalid edit still applies and
 * its diagnostics say where), undo and redo across scene, graph and tree edits, the dirty
 * flag against the last save or open, selection, and replacing the document.
 */
import { describe, expect, it } from 'vitest';
import { diagnostic, jsonPath } from '../../../src/core/diagnostics/index.ts';
import { createDocumentStore, sceneValidator, type Transaction } from '../../../src/editor/document/index.ts';
import { deepFreeze, exampleDoc, makeValidation } from './fixtures.ts';

const validation = makeValidation();
const makeStore = () => createDocumentStore({ doc: deepFreeze(exampleDoc('conversation', validation)), validate: sceneValidator(validation), name: 'conversation.json' });
const moveAnn: Transaction = { label: 'Move ann', changes: [{ op: 'set', path: ['characters', 0, 'position'], value: [1, 0, 1] }] };

describe('the document store', () => {
  it('starts clean and valid, with nothing to undo', () => {
    const s = makeStore().getState();
    expect(s.diagnostics).toEqual([]);
    expect(s.dirty).toBe(false);
    expect(s.history.past).toEqual([]);
    expect(s.name).toBe('conversation.json');
  });

  it('applies an edit that makes the document invalid, and says where', () => {
    const store = makeStore();
    store.getState().apply({ label: 'Retype ann', changes: [{ op: 'set', path: ['characters', 0, 'type'], value: 'ghost' }] });
    const s = store.getState();
    expect(s.doc.characters[0].type).toBe('ghost');
    expect(s.diagnostics.map((d) => `${d.code} ${jsonPath(d.path)}`)).toContain('scene/unknown-type $.characters[0].type');
    s.undo();
    expect(store.getState().diagnostics).toEqual([]);
  });

  it('validates with the function it is given, after every change', () => {
    const seen: unknown[] = [];
    const store = createDocumentStore({
      doc: exampleDoc('conversation', validation),
      validate: (doc) => { seen.push(doc); return [diagnostic('scene/schema', ['seed'], 'test')]; },
    });
    store.getState().apply(moveAnn);
    store.getState().undo();
    store.getState().redo();
    expect(seen).toHaveLength(4);
    expect(seen[3]).toBe(store.getState().doc);
    expect(store.getState().diagnostics[0].message).toBe('test');
  });

  it('undoes a mix of scene, pose graph and tree edits back to the exact document, and redoes them', () => {
    const store = makeStore();
    const original = store.getState().doc;
    const snapshot = structuredClone(original);
    const { apply } = store.getState();
    apply(moveAnn);
    apply({ label: 'Connect', changes: [
      { op: 'insert', path: ['characterTypes', 0, 'posegraph', 'nodes', 0], value: { id: 'extra', type: 'blend' } },
      { op: 'set', path: ['characterTypes', 0, 'posegraph', 'layout'], value: { extra: { x: 1, y: 2 } } },
    ] });
    apply({ label: 'Rename tree', changes: [{ op: 'set', path: ['trees', 0, 'description'], value: 'edited' }] });
    apply({ label: 'Drop event', changes: [{ op: 'remove', path: ['events', 0] }] });
    const final = structuredClone(store.getState().doc);
    while (store.getState().undo()) { /* all the way */ }
    expect(store.getState().doc).toEqual(snapshot);
    expect(store.getState().dirty).toBe(false);
    while (store.getState().redo()) { /* all the way */ }
    expect(store.getState().doc).toEqual(final);
    expect(original).toEqual(snapshot);
  });

  it('is dirty after an edit, clean after save, and clean again when undo returns to the save', () => {
    const store = makeStore();
    store.getState().apply(moveAnn);
    expect(store.getState().dirty).toBe(true);
    store.getState().undo();
    expect(store.getState().dirty).toBe(false);
    store.getState().redo();
    store.getState().markSaved('saved.json');
    expect(store.getState()).toMatchObject({ dirty: false, name: 'saved.json' });
    store.getState().undo();
    expect(store.getState().dirty).toBe(true);
    store.getState().redo();
    expect(store.getState().dirty).toBe(false);
  });

  it('coalesces a slider drag into one undo step', () => {
    const store = makeStore();
    for (let i = 1; i <= 20; i++) {
      store.getState().apply({ label: 'Heading', mergeKey: 'heading:ann#1', changes: [{ op: 'set', path: ['characters', 0, 'heading'], value: i / 10 }] });
    }
    expect(store.getState().history.past).toHaveLength(1);
    const before = makeStore().getState().doc.characters[0].heading;
    store.getState().undo();
    expect(store.getState().doc.characters[0].heading).toBe(before);
  });

  it('selects things that exist, and drops a selection whose thing goes away', () => {
    const store = makeStore();
    store.getState().select({ kind: 'character', id: 'bob' });
    expect(store.getState().selection).toEqual({ kind: 'character', id: 'bob' });
    expect(() => store.getState().select({ kind: 'character', id: 'nobody' })).toThrow(/^\[editor\]/);
    store.getState().apply({ label: 'Delete bob', changes: [{ op: 'remove', path: ['characters', 1] }] });
    expect(store.getState().selection).toBeNull();
    const type = store.getState().doc.characterTypes[0];
    store.getState().select({ kind: 'posegraphNode', characterType: type.id, id: type.posegraph.nodes[0].id });
    expect(store.getState().selection?.kind).toBe('posegraphNode');
    store.getState().select(null);
    expect(store.getState().selection).toBeNull();
  });

  it('replaces the document with a fresh history: clean when opened, dirty when recovered', () => {
    const store = makeStore();
    store.getState().apply(moveAnn);
    const other = exampleDoc('theatre', validation);
    store.getState().replaceDocument(other, 'open', 'theatre.json');
    expect(store.getState()).toMatchObject({ doc: other, name: 'theatre.json', dirty: false, selection: null });
    expect(store.getState().history.past).toEqual([]);
    store.getState().replaceDocument(other, 'recover');
    expect(store.getState().dirty).toBe(true);
    store.getState().markSaved();
    expect(store.getState().dirty).toBe(false);
  });

  it('tells subscribers once per edit, and not for a change that changes nothing', () => {
    const store = makeStore();
    let calls = 0;
    const off = store.subscribe(() => { calls++; });
    store.getState().apply(moveAnn);
    store.getState().apply(moveAnn);
    expect(calls).toBe(1);
    off();
  });
});
