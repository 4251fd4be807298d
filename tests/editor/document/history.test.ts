/**
 * Undo and redo: steps, labels, the cap, coalescing by merge key, revisions, and a property
 * test over random change sequences on a real scene (pose graphs, trees, characters): undo
 * all gives the original back exactly, redo all the final document.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  canRedo, canUndo, commitTransaction, createHistory, historyLabels, redo, redoLabel, revision, undo, undoLabel, valueAt,
  type Change, type DocPath, type HistoryState, type Transaction,
} from '../../../src/editor/document/index.ts';
import { deepFreeze, exampleDoc } from './fixtures.ts';

const start = (doc: unknown, cap?: number): HistoryState => ({ doc, history: createHistory(cap !== undefined ? { cap } : {}) });
const setX = (x: number, mergeKey?: string): Transaction => ({ label: `x=${x}`, changes: [{ op: 'set', path: ['x'], value: x }], ...(mergeKey ? { mergeKey } : {}) });
const undoAll = (s: HistoryState): HistoryState => { while (canUndo(s.history)) s = undo(s); return s; };
const redoAll = (s: HistoryState): HistoryState => { while (canRedo(s.history)) s = redo(s); return s; };

describe('history', () => {
  it('undoes and redoes steps in order, with their labels', () => {
    let s = start({ x: 0 });
    s = commitTransaction(s, setX(1));
    s = commitTransaction(s, setX(2));
    expect(undoLabel(s.history)).toBe('x=2');
    s = undo(s);
    expect(s.doc).toEqual({ x: 1 });
    expect(redoLabel(s.history)).toBe('x=2');
    expect(historyLabels(s.history)).toEqual({ undo: ['x=1'], redo: ['x=2'] });
    s = redo(s);
    expect(s.doc).toEqual({ x: 2 });
    expect(canRedo(s.history)).toBe(false);
  });

  it('forgets the redo steps when a new edit is made', () => {
    let s = commitTransaction(commitTransaction(start({ x: 0 }), setX(1)), setX(2));
    s = commitTransaction(undo(s), setX(5));
    expect(canRedo(s.history)).toBe(false);
    expect(undoAll(s).doc).toEqual({ x: 0 });
  });

  it('records nothing for a transaction that changes nothing', () => {
    const s = start({ x: 1 });
    expect(commitTransaction(s, setX(1))).toBe(s);
    expect(commitTransaction(s, { label: 'empty', changes: [] })).toBe(s);
  });

  it('keeps at most cap steps, dropping the oldest', () => {
    let s = start({ x: 0 }, 3);
    for (let i = 1; i <= 5; i++) s = commitTransaction(s, setX(i));
    expect(s.history.past).toHaveLength(3);
    expect(undoAll(s).doc).toEqual({ x: 2 });
  });

  it('coalesces consecutive transactions with one merge key into one step', () => {
    let s = commitTransaction(start({ x: 0, y: 0 }), { label: 'y', changes: [{ op: 'set', path: ['y'], value: 1 }] });
    for (let i = 1; i <= 10; i++) s = commitTransaction(s, setX(i / 10, 'drag-x'));
    expect(s.history.past).toHaveLength(2);
    expect(undoLabel(s.history)).toBe('x=0.1');
    // sets of one path fold into one change: from the first previous to the last value
    expect(s.history.past[1].changes).toEqual([{ op: 'set', path: ['x'], value: 1, previous: 0 }]);
    s = undo(s);
    expect(s.doc).toEqual({ x: 0, y: 1 });
    expect(redo(s).doc).toEqual({ x: 1, y: 1 });
  });

  it('does not merge across another edit, a different key, an undo or a redo', () => {
    let s = start({ x: 0, y: 0 });
    s = commitTransaction(s, setX(1, 'a'));
    s = commitTransaction(s, setX(2, 'b'));
    s = commitTransaction(s, setX(3, 'a'));
    s = commitTransaction(s, { label: 'y', changes: [{ op: 'set', path: ['y'], value: 1 }] });
    s = commitTransaction(s, setX(4, 'a'));
    expect(s.history.past).toHaveLength(5);
    s = undo(s);
    s = commitTransaction(s, setX(5, 'a'));
    expect(s.history.past).toHaveLength(5);
    s = redo(undo(s));
    s = commitTransaction(s, setX(6, 'a'));
    expect(s.history.past).toHaveLength(6);
    expect(undo(s).doc).toEqual({ x: 5, y: 1 });
  });

  it('gives each state a revision, the same again after undo and redo', () => {
    let s = start({ x: 0 });
    const r0 = revision(s.history);
    s = commitTransaction(s, setX(1));
    const r1 = revision(s.history);
    s = commitTransaction(s, setX(2, 'm'));
    const r2 = revision(s.history);
    s = commitTransaction(s, setX(3, 'm'));
    expect(new Set([r0, r1, r2, revision(s.history)]).size).toBe(4);
    expect(revision(undo(s).history)).toBe(r1);
    expect(revision(undo(undo(s)).history)).toBe(r0);
    expect(revision(redo(undo(s)).history)).toBe(revision(s.history));
  });

  it('refuses a transaction that does not fit, leaving the state as it was', () => {
    const s = start(deepFreeze({ x: 0 }));
    expect(() => commitTransaction(s, { label: 'bad', changes: [{ op: 'set', path: ['x'], value: 1 }, { op: 'remove', path: ['x', 0] }] })).toThrow(/^\[editor\]/);
    expect(s.doc).toEqual({ x: 0 });
  });
});

/** Every path in a value: [path, value] for it and everything in it. */
function walk(value: unknown, path: DocPath, out: [DocPath, unknown][]): [DocPath, unknown][] {
  out.push([path, value]);
  if (Array.isArray(value)) value.forEach((v, i) => walk(v, [...path, i], out));
  else if (typeof value === 'object' && value !== null) for (const [k, v] of Object.entries(value)) walk(v, [...path, k], out);
  return out;
}

type Step = { readonly kind: 'drag' | 'set' | 'add' | 'delete' | 'insert' | 'remove'; readonly pick: number; readonly index: number; readonly value: fc.JsonValue };

/** The change a random step makes on the current document, or none when nothing fits it. */
function changeFor(doc: unknown, step: Step): Change | undefined {
  const all = walk(doc, [], []);
  const parentIs = (p: DocPath, test: (v: unknown) => boolean) => p.length > 0 && test(valueAt(doc, p.slice(0, -1)));
  const isObject = (v: unknown) => typeof v === 'object' && v !== null && !Array.isArray(v);
  const choose = <T>(xs: T[]): T | undefined => (xs.length === 0 ? undefined : xs[step.pick % xs.length]);
  switch (step.kind) {
    // what a slider does: one top-level key over and over (the root is always an object)
    case 'drag': return { op: 'set', path: [step.index % 2 === 0 ? 'seed' : 'title'], value: step.pick };
    case 'set': { const p = choose(all.filter(([q]) => q.length > 0)); return p && { op: 'set', path: p[0], value: step.value }; }
    case 'add': { const p = choose(all.filter(([, v]) => isObject(v))); return p && { op: 'set', path: [...p[0], `k${step.index % 3}`], value: step.value }; }
    case 'delete': { const p = choose(all.filter(([q]) => typeof q[q.length - 1] === 'string' && parentIs(q, isObject))); return p && { op: 'set', path: p[0] }; }
    case 'insert': { const p = choose(all.filter(([, v]) => Array.isArray(v))); return p && { op: 'insert', path: [...p[0], step.index % ((p[1] as unknown[]).length + 1)], value: step.value }; }
    case 'remove': { const p = choose(all.filter(([q]) => typeof q[q.length - 1] === 'number')); return p && { op: 'remove', path: p[0] }; }
  }
}

const stepArb: fc.Arbitrary<Step> = fc.record({
  kind: fc.constantFrom('drag', 'drag', 'set', 'add', 'delete', 'insert', 'remove'),
  pick: fc.nat(), index: fc.nat(), value: fc.jsonValue({ maxDepth: 2 }),
});
const txArb = fc.record({
  steps: fc.array(stepArb, { minLength: 1, maxLength: 3 }),
  mergeKey: fc.option(fc.constantFrom('drag-a', 'drag-b'), { nil: undefined }),
  undoAfter: fc.boolean(),
});

describe('history over random edits of a scene', () => {
  const original = deepFreeze(exampleDoc('conversation'));
  const snapshot = JSON.parse(JSON.stringify(original)) as unknown;

  it('undo all restores the original exactly, and redo all the final document', () => {
    fc.assert(fc.property(fc.array(txArb, { maxLength: 12 }), (txs) => {
      let s = start(original);
      txs.forEach((t, n) => {
        // each change is made for the document the one before it leaves
        let doc = s.doc;
        const changes: Change[] = [];
        for (const step of t.steps) {
          const c = changeFor(doc, step);
          if (c === undefined) continue;
          changes.push(c);
          doc = commitTransaction({ doc, history: createHistory() }, { label: '', changes: [c] }).doc;
        }
        s = commitTransaction(s, { label: `t${n}`, changes, ...(t.mergeKey ? { mergeKey: t.mergeKey } : {}) });
        if (t.undoAfter) s = undo(s);
      });
      // the furthest state: what the edits left, before any trailing undo
      const final = JSON.parse(JSON.stringify(redoAll(s).doc)) as unknown;
      const undone = undoAll(s);
      expect(undone.doc).toEqual(original);
      expect(redoAll(undone).doc).toEqual(final);
      expect(original).toEqual(snapshot);
    }), { numRuns: 60 });
  });
});
