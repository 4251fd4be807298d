/**
 * Change objects applied to JSON documents: set on keys and indices, insert and remove in
 * arrays, in order; the input is never mutated and untouched subtrees keep their identity;
 * a path that does not exist is a programmer error.
 */
import { describe, expect, it } from 'vitest';
import { applyDocChanges, valueAt } from '../../../src/editor/behavior/doc-change.ts';

describe('applyDocChanges', () => {
  const doc = { a: { b: [1, 2, 3] }, c: { d: 1 } };

  it('sets keys and indices, inserts and removes in arrays, each change on the result of the one before', () => {
    const out = applyDocChanges(doc, [
      { op: 'set', path: ['a', 'b', 0], value: 10 },
      { op: 'insert', path: ['a', 'b', 3], value: 4 },
      { op: 'remove', path: ['a', 'b', 1] },
      { op: 'set', path: ['a', 'e'], value: 'new' },
    ]);
    expect(out).toEqual({ a: { b: [10, 3, 4], e: 'new' }, c: { d: 1 } });
  });

  it('leaves the input alone and shares what it did not touch', () => {
    const out = applyDocChanges(doc, [{ op: 'set', path: ['a', 'b', 1], value: 0 }]);
    expect(doc.a.b).toEqual([1, 2, 3]);
    expect(out.c).toBe(doc.c);
    expect(out.a).not.toBe(doc.a);
  });

  it('replaces the whole document with an empty path', () => {
    expect(applyDocChanges(doc, [{ op: 'set', path: [], value: { z: 1 } }])).toEqual({ z: 1 });
  });

  it('throws on a missing path, an insert past the end and a remove on an object', () => {
    expect(() => applyDocChanges(doc, [{ op: 'set', path: ['x', 'y'], value: 1 }])).toThrow(/\[editor\/behavior\] no such key/);
    expect(() => applyDocChanges(doc, [{ op: 'insert', path: ['a', 'b', 9], value: 1 }])).toThrow(/past the end/);
    expect(() => applyDocChanges(doc, [{ op: 'remove', path: ['c', 'd'] }])).toThrow(/arrays only/);
  });

  it('reads a value at a path', () => {
    expect(valueAt(doc, ['a', 'b', 2])).toBe(3);
    expect(valueAt(doc, ['a', 'zz', 2])).toBeUndefined();
  });
});
