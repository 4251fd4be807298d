/**
 * Change objects: set, insert and remove on plain JSON, never mutating, sharing every subtree
 * off the change's path; completing and inverting them; refusing paths that do not fit.
 */
import { describe, expect, it } from 'vitest';
import { applyChange, completeChange, invertChange, valueAt, type Change } from '../../../src/editor/document/index.ts';
import { deepFreeze, exampleDoc } from './fixtures.ts';

const small = () => deepFreeze({ a: { b: [1, 2, 3], c: { d: 'x' } }, e: [{ id: 'p' }, { id: 'q' }] });

describe('applyChange', () => {
  it('sets an object key and an array element, copying only the path', () => {
    const doc = small();
    const out = applyChange(doc, { op: 'set', path: ['a', 'b', 1], value: 20 }) as ReturnType<typeof small>;
    expect(out.a.b).toEqual([1, 20, 3]);
    expect(out).not.toBe(doc);
    expect(out.a).not.toBe(doc.a);
    expect(out.a.c).toBe(doc.a.c);
    expect(out.e).toBe(doc.e);
    expect(doc.a.b).toEqual([1, 2, 3]);
  });

  it('inserts and removes array elements', () => {
    const doc = small();
    const ins = applyChange(doc, { op: 'insert', path: ['e', 1], value: { id: 'n' } }) as ReturnType<typeof small>;
    expect(ins.e.map((x) => x.id)).toEqual(['p', 'n', 'q']);
    expect(ins.e[0]).toBe(doc.e[0]);
    const end = applyChange(doc, { op: 'insert', path: ['e', 2], value: { id: 'z' } }) as ReturnType<typeof small>;
    expect(end.e.map((x) => x.id)).toEqual(['p', 'q', 'z']);
    const rem = applyChange(doc, { op: 'remove', path: ['a', 'b', 0] }) as ReturnType<typeof small>;
    expect(rem.a.b).toEqual([2, 3]);
  });

  it('adds a new key at the end, keeps an existing key in place, and deletes a key set to undefined', () => {
    const doc = deepFreeze({ x: 1, y: 2 });
    expect(Object.keys(applyChange(doc, { op: 'set', path: ['w'], value: 0 }) as object)).toEqual(['x', 'y', 'w']);
    expect(Object.keys(applyChange(doc, { op: 'set', path: ['x'], value: 5 }) as object)).toEqual(['x', 'y']);
    expect(applyChange(doc, { op: 'set', path: ['x'] })).toEqual({ y: 2 });
  });

  it('returns the document itself when a change writes what is already there', () => {
    const doc = small();
    expect(applyChange(doc, { op: 'set', path: ['a', 'c', 'd'], value: 'x' })).toBe(doc);
    expect(applyChange(doc, { op: 'set', path: ['nothing'] })).toBe(doc);
  });

  it('replaces the whole document with an empty-path set', () => {
    expect(applyChange(small(), { op: 'set', path: [], value: { fresh: true } })).toEqual({ fresh: true });
  });

  it('keeps "__proto__" as a plain key and never touches Object.prototype', () => {
    const out = applyChange({}, { op: 'set', path: ['__proto__'], value: { polluted: true } }) as Record<string, unknown>;
    expect(Object.hasOwn(out, '__proto__')).toBe(true);
    expect(Object.getPrototypeOf(out)).toBe(Object.prototype);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('refuses paths that do not fit the document', () => {
    const doc = small();
    const bad: Change[] = [
      { op: 'set', path: ['a', 'missing', 'x'], value: 1 },
      { op: 'set', path: ['a', 'b', 3], value: 1 },
      { op: 'set', path: ['a', 'b', '1'], value: 1 },
      { op: 'set', path: ['e', 0, 'id', 'deeper'], value: 1 },
      { op: 'insert', path: ['a', 'b', 4], value: 1 },
      { op: 'insert', path: ['a', 'new'], value: 1 },
      { op: 'remove', path: ['a', 'b', 3] },
      { op: 'remove', path: [] },
      { op: 'set', path: ['a', 'b', 0], value: undefined },
    ];
    for (const c of bad) expect(() => applyChange(doc, c), JSON.stringify(c)).toThrow(/^\[editor\]/);
  });

  it('edits a real scene: trees, characters and pose graphs stay shared where untouched', () => {
    const doc = deepFreeze(exampleDoc('conversation'));
    const out = applyChange(doc, { op: 'set', path: ['characterTypes', 0, 'posegraph', 'layout'], value: { output: { x: 10, y: 20 } } }) as typeof doc;
    expect(out.characterTypes[0].posegraph.layout).toEqual({ output: { x: 10, y: 20 } });
    expect(out.characterTypes[0].posegraph.nodes).toBe(doc.characterTypes[0].posegraph.nodes);
    expect(out.trees).toBe(doc.trees);
    expect(out.characters).toBe(doc.characters);
    expect(doc.characterTypes[0].posegraph.layout).toBeUndefined();
  });
});

describe('completeChange and invertChange', () => {
  it('records what a change overwrote, and its inverse undoes it', () => {
    const doc = small();
    const cases: Change[] = [
      { op: 'set', path: ['a', 'c', 'd'], value: 'y' },
      { op: 'set', path: ['a', 'new'], value: [1] },
      { op: 'set', path: ['a', 'c'] },
      { op: 'insert', path: ['e', 0], value: { id: 'n' } },
      { op: 'remove', path: ['e', 1] },
    ];
    for (const c of cases) {
      const done = completeChange(doc, c);
      const out = applyChange(doc, done);
      expect(applyChange(out, invertChange(done)), JSON.stringify(c)).toEqual(doc);
    }
    expect(completeChange(doc, { op: 'remove', path: ['e', 1] }).previous).toEqual({ id: 'q' });
    expect(completeChange(doc, { op: 'set', path: ['a', 'new'], value: 1 }).previous).toBeUndefined();
  });

  it('refuses to invert a remove that does not say what it removed', () => {
    expect(() => invertChange({ op: 'remove', path: ['e', 0] })).toThrow(/^\[editor\]/);
  });

  it('reads values along a path, undefined where it leads nowhere', () => {
    const doc = small();
    expect(valueAt(doc, ['e', 1, 'id'])).toBe('q');
    expect(valueAt(doc, ['e', 'id'])).toBeUndefined();
    expect(valueAt(doc, ['a', 'b', 0, 'x'])).toBeUndefined();
    expect(valueAt(doc, [])).toBe(doc);
  });
});
