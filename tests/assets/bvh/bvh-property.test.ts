import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { importBvh, type BvhResult } from '../../../src/assets/bvh/index.ts';
import { chainBvh, humanoidBvh } from './bvh-texts.ts';

const PIROUETTE = path.resolve(process.cwd(), '../shared/fixtures/motion/pirouette.bvh');
const hasPirouette = existsSync(PIROUETTE);
if (!hasPirouette) console.warn(`[bvh property] skipping the pirouette truncations: ${PIROUETTE} is absent`);

/** Pieces that BVH-aware edits splice in: keywords, braces, numbers, garbage, newlines. */
const PIECES = [
  '{', '}', '\n', ' ', 'JOINT x', 'ROOT', 'End Site', 'OFFSET', 'CHANNELS', '3', '6', '-1e400', '1e308',
  'Xrotation', 'Zposition', 'MOTION', 'Frames:', 'Frame Time:', '0', '-0.5', 'NaN', 'abc', '\t', '\r', '9999999999',
];

/** One random edit of a text: delete a range, insert a piece, or duplicate a range. */
const edit = fc.oneof(
  fc.record({ kind: fc.constant('delete' as const), at: fc.nat(), len: fc.nat({ max: 40 }) }),
  fc.record({ kind: fc.constant('insert' as const), at: fc.nat(), piece: fc.constantFrom(...PIECES) }),
  fc.record({ kind: fc.constant('duplicate' as const), at: fc.nat(), len: fc.nat({ max: 200 }) }),
  fc.record({ kind: fc.constant('char' as const), at: fc.nat(), ch: fc.string({ maxLength: 1 }) }),
  // structure-keeping: the n-th number becomes another (huge, tiny, negative), so that the
  // successful path meets odd geometry and motion too
  fc.record({ kind: fc.constant('number' as const), at: fc.nat(), value: fc.oneof(fc.double({ noNaN: true, noDefaultInfinity: true }), fc.integer({ min: -1000, max: 1000 })) }),
);

type Edit = { kind: 'delete'; at: number; len: number } | { kind: 'insert'; at: number; piece: string }
  | { kind: 'duplicate'; at: number; len: number } | { kind: 'char'; at: number; ch: string }
  | { kind: 'number'; at: number; value: number };

function apply(text: string, e: Edit): string {
  const at = text.length === 0 ? 0 : e.at % (text.length + 1);
  switch (e.kind) {
    case 'delete': return text.slice(0, at) + text.slice(at + e.len);
    case 'insert': return text.slice(0, at) + e.piece + text.slice(at);
    case 'duplicate': return text.slice(0, at) + text.slice(at, at + e.len) + text.slice(at);
    case 'char': return text.slice(0, at) + e.ch + text.slice(at + 1);
    case 'number': {
      let i = 0;
      const nth = e.at % 200;
      return text.replace(/-?\d+(\.\d+)?(e[+-]?\d+)?/g, (m) => (i++ === nth ? String(e.value) : m));
    }
  }
}

/** A result must be well-formed whatever the input: diagnostics always, a consistent clip when ok. */
function checkResult(result: BvhResult): void {
  expect(Array.isArray(result.diagnostics)).toBe(true);
  if (!result.ok) {
    expect(result.diagnostics.some((d) => d.severity === 'error')).toBe(true);
    return;
  }
  const { skeleton, clip } = result;
  const n = skeleton.parents.length;
  for (let j = 0; j < n; j++) expect(skeleton.parents[j]).toBeLessThan(j);
  expect(clip.r.length).toBe(4 * clip.joints.length * clip.nFrames);
  if (clip.t) expect(clip.t.length).toBe(3 * clip.joints.length * clip.nFrames);
  expect(clip.nFrames).toBeGreaterThan(0);
  expect(clip.fps).toBeGreaterThan(0);
}

describe('importBvh never throws and never hangs', () => {
  it('on random edits of small BVH texts', () => {
    const bases = [chainBvh(), chainBvh({ unit: 100 }), humanoidBvh('z', 4), humanoidBvh('y', 40, 100)];
    fc.assert(fc.property(fc.constantFrom(...bases), fc.array(edit, { minLength: 1, maxLength: 8 }), (base, edits) => {
      const text = edits.reduce(apply, base);
      const t0 = performance.now();
      checkResult(importBvh(text));
      expect(performance.now() - t0).toBeLessThan(1000);
    }), { numRuns: 400, seed: 20240 });
  });

  it('on random numbers in place of a valid text\'s numbers (the successful path meets odd data)', () => {
    const bases = [chainBvh(), humanoidBvh('z', 4), humanoidBvh('y', 40, 100)];
    let okCount = 0;
    const numberEdit = fc.record({ kind: fc.constant('number' as const), at: fc.nat(), value: fc.oneof(fc.double({ noNaN: true, noDefaultInfinity: true }), fc.integer({ min: -1000, max: 1000 })) });
    fc.assert(fc.property(fc.constantFrom(...bases), fc.array(numberEdit, { minLength: 1, maxLength: 6 }), (base, edits) => {
      const result = importBvh(edits.reduce(apply, base));
      checkResult(result);
      if (result.ok) okCount++;
    }), { numRuns: 300, seed: 99 });
    expect(okCount).toBeGreaterThan(100);
  });

  it('on truncations of a BVH text at every kind of place', () => {
    const base = humanoidBvh('y', 40, 100);
    fc.assert(fc.property(fc.nat({ max: base.length }), (cut) => {
      const result = importBvh(base.slice(0, cut));
      checkResult(result);
      // a cut before the last value is an error (a cut inside the last number only shortens it)
      if (cut <= base.trimEnd().lastIndexOf(' ')) expect(result.ok).toBe(false);
    }), { numRuns: 300, seed: 7 });
  });

  it('on nesting bombs and oversized texts', () => {
    fc.assert(fc.property(fc.integer({ min: 0, max: 3000 }), fc.boolean(), (depth, closed) => {
      const text = `HIERARCHY\nROOT a {\n${'JOINT b { OFFSET 0 1 0 CHANNELS 1 Xrotation\n'.repeat(depth)}${closed ? '}'.repeat(depth + 1) : ''}\nMOTION\nFrames: 1\nFrame Time: 1\n0`;
      const result = importBvh(text);
      checkResult(result);
      if (depth >= 256) expect(result.diagnostics.map((d) => d.code)).toContain('bvh/too-deep');
    }), { numRuns: 60, seed: 3 });
    const huge = `HIERARCHY\n${' '.repeat(2_000_000)}`;
    expect(importBvh(huge, { maxBytes: 1_000_000 }).diagnostics[0].code).toBe('bvh/too-large');
    // a Frames line claiming a billion frames allocates nothing for them
    const claim = chainBvh({ declaredFrames: 1_000_000_000 });
    expect(importBvh(claim).diagnostics.map((d) => d.code)).toEqual(['bvh/frame-count']);
  });

  it.skipIf(!hasPirouette)('on truncations of the pirouette fixture', () => {
    const text = readFileSync(PIROUETTE, 'utf8');
    const lastValue = text.trimEnd().lastIndexOf(' ');
    fc.assert(fc.property(fc.nat({ max: text.length }), (cut) => {
      const result = importBvh(text.slice(0, cut));
      checkResult(result);
      if (cut <= lastValue) expect(result.ok).toBe(false);
    }), { numRuns: 25, seed: 11, examples: [[lastValue], [lastValue + 3], [text.indexOf('MOTION')]] });
  });
});
