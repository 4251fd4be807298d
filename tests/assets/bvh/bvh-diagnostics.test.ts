import { describe, expect, it } from 'vitest';
import { importBvh, MAX_BVH_DEPTH, MAX_BVH_NODES } from '../../../src/assets/bvh/index.ts';
import type { DiagnosticCode } from '../../../src/core/diagnostics/index.ts';
import { DIAGNOSTIC_CATALOGUE } from '../../../src/core/diagnostics/index.ts';
import { chainBvh, humanoidBvh } from './bvh-texts.ts';

const good = chainBvh();
const motionAt = good.indexOf('MOTION');
const hierarchyOnly = good.slice(0, motionAt);

/** A chain of `depth` nested joints (the ROOT counts as 1) with one frame of zero data. */
function nested(depth: number): string {
  const lines = ['HIERARCHY', 'ROOT j0', '{', 'OFFSET 0 1 0', 'CHANNELS 3 Zrotation Xrotation Yrotation'];
  for (let i = 1; i < depth; i++) lines.push(`JOINT j${i}`, '{', 'OFFSET 0 1 0', 'CHANNELS 3 Zrotation Xrotation Yrotation');
  for (let i = 0; i < depth; i++) lines.push('}');
  lines.push('MOTION', 'Frames: 1', 'Frame Time: 0.1', new Array(3 * depth).fill('0').join(' '));
  return lines.join('\n');
}

/** A ROOT with `n` childless, channel-less JOINTs. */
function wide(n: number): string {
  const lines = ['HIERARCHY', 'ROOT r', '{', 'OFFSET 0 0 0', 'CHANNELS 1 Yrotation'];
  for (let i = 0; i < n; i++) lines.push(`JOINT j${i} { OFFSET 0 1 0 CHANNELS 0 }`);
  lines.push('}', 'MOTION', 'Frames: 1', 'Frame Time: 0.1', '0');
  return lines.join('\n');
}

/** Each bad input, and the one code it must give. */
const BAD: readonly [string, string, DiagnosticCode][] = [
  ['a text over the size cap', good, 'bvh/too-large'],
  ['a text that is not BVH', 'hello world\n', 'bvh/missing-hierarchy'],
  ['an unexpected token in a joint', good.replace('CHANNELS 3', 'ROTATE 3'), 'bvh/syntax'],
  ['a hierarchy cut short', good.slice(0, good.indexOf('End Site')), 'bvh/truncated'],
  [`joints nested deeper than ${MAX_BVH_DEPTH}`, nested(MAX_BVH_DEPTH + 1), 'bvh/too-deep'],
  [`more than ${MAX_BVH_NODES} joints`, wide(MAX_BVH_NODES), 'bvh/too-many-joints'],
  ['an unknown channel', good.replace('Xrotation Yrotation Zrotation', 'Xrotation Yrotation Wrotation'), 'bvh/unknown-channel'],
  ['a non-numeric OFFSET', good.replace('OFFSET 0 0.5 0', 'OFFSET 0 half 0'), 'bvh/not-a-number'],
  ['a hierarchy without MOTION', hierarchyOnly, 'bvh/missing-motion'],
  ['MOTION without a Frames line', good.replace(/Frames: \d+\n/, ''), 'bvh/bad-frame-header'],
  ['a frame time of zero', good.replace('Frame Time: 0.04', 'Frame Time: 0'), 'bvh/bad-frame-time'],
  ['zero frames', `${hierarchyOnly}MOTION\nFrames: 0\nFrame Time: 0.04\n`, 'bvh/no-frames'],
  ['a frame with a value too few', good.replace('10 20 30\n', '10 20\n'), 'bvh/channel-count'],
  ['fewer frames than declared', chainBvh({ declaredFrames: 3 }), 'bvh/frame-count'],
];

describe('importBvh on bad input', () => {
  it.each(BAD)('refuses %s with its own code', (_what, text, code) => {
    const result = importBvh(text, code === 'bvh/too-large' ? { maxBytes: 100 } : {});
    expect(result.ok).toBe(false);
    expect(result.diagnostics.map((d) => d.code)).toEqual([code]);
    expect(result.diagnostics[0].severity).toBe('error');
    expect(result.diagnostics[0].message.length).toBeGreaterThan(10);
    expect(result).not.toHaveProperty('skeleton');
  });

  it('gives every bad input a different code, each from the catalogue', () => {
    const codes = BAD.map((b) => b[2]);
    expect(new Set(codes).size).toBe(codes.length);
    for (const code of codes) expect(DIAGNOSTIC_CATALOGUE[code].severity).toBe('error');
  });

  it('names the frame, line and counts of a channel-count mismatch', () => {
    const result = importBvh(good.replace('10 20 30\n', '10 20\n'));
    expect(result.diagnostics[0].path).toEqual(['frames', 0]);
    expect(result.diagnostics[0].message).toMatch(/Frame 0 \(line 19\) has 8 values; the hierarchy has 9 channels/);
  });

  it('refuses non-numeric frame values and says which', () => {
    const result = importBvh(good.replace('10 20 30\n', '10 1.#IND 30\n'));
    expect(result.diagnostics.map((d) => d.code)).toEqual(['bvh/not-a-number']);
    expect(result.diagnostics[0].path).toEqual(['frames', 0, 7]);
  });

  it('says the size of the cap it refused', () => {
    expect(importBvh(good, { maxBytes: 100 }).diagnostics[0].message).toMatch(/size cap of 100 bytes/);
    expect(importBvh(good, { maxBytes: good.length }).ok).toBe(true);
  });

  it('accepts the deepest nesting allowed', () => {
    expect(importBvh(nested(MAX_BVH_DEPTH)).ok).toBe(true);
  });

  it('reports more than one frame problem at once, up to a limit', () => {
    const many = chainBvh({ frames: new Array(20).fill([1, 2]) });
    const result = importBvh(many);
    expect(result.diagnostics.length).toBe(5);
    expect(result.diagnostics.every((d) => d.code === 'bvh/channel-count')).toBe(true);
  });

  it('warns about a skeleton that points neither up Y nor along Z, and about unmapped bones', () => {
    const sideways = humanoidBvh('y').replace(/OFFSET 0 (\d+) 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n(JOINT (chest|neck|head))/g, 'OFFSET $1 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n$2');
    const codes = (text: string) => { const r = importBvh(text); return r.diagnostics.map((d) => d.code); };
    expect(codes(sideways)).toContain('bvh/unusual-up-axis');
    expect(codes(chainBvh())).toContain('bvh/humanoid-unmapped');
  });

  it('triggers every bvh/ code of the catalogue somewhere in these inputs', () => {
    const seen = new Set<string>();
    const collect = (text: string, options = {}) => { for (const d of importBvh(text, options).diagnostics) seen.add(d.code); };
    for (const [, text, code] of BAD) collect(text, code === 'bvh/too-large' ? { maxBytes: 100 } : {});
    collect(chainBvh().replace('JOINT Child', 'JOINT Root')); // duplicate-name, units, end-sites, humanoid-unmapped
    collect(humanoidBvh('z')); // up-axis
    collect(humanoidBvh('y').replace(/OFFSET 0 (\d+) 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n(JOINT (chest|neck|head))/g, 'OFFSET $1 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n$2'));
    collect(humanoidBvh('y', 30, 100)); // floor
    const catalogue = Object.keys(DIAGNOSTIC_CATALOGUE).filter((c) => c.startsWith('bvh/')).sort();
    expect([...seen].filter((c) => c.startsWith('bvh/')).sort()).toEqual(catalogue);
  });
});
