import { describe, expect, it } from 'vitest';
import { createPoseHasher, hashPoses, type PoseHashInput } from '../../../src/core/world/pose-hash.ts';
import { createRng } from '../../../src/core/world/rng.ts';

/**
 * The documented byte stream, built the plain way: DataView little-endian, TextEncoder for
 * ids, then FNV-1a byte by byte. Written apart from the code under test.
 */
function referenceHash(chars: readonly PoseHashInput[]): number {
  const sorted = chars.slice().sort((a, b) => (a.id < b.id ? -1 : a.id > b.id ? 1 : 0));
  const bytes: number[] = [];
  const word = new DataView(new ArrayBuffer(4));
  const pushFloat32 = (x: number): void => {
    word.setFloat32(0, x, true);
    for (let i = 0; i < 4; i++) bytes.push(word.getUint8(i));
  };
  for (const c of sorted) {
    const utf8 = new TextEncoder().encode(c.id);
    word.setUint32(0, utf8.length, true);
    for (let i = 0; i < 4; i++) bytes.push(word.getUint8(i));
    bytes.push(...utf8);
    for (const x of c.t) pushFloat32(x);
    for (const x of c.r) pushFloat32(x);
    for (let i = 0; i < c.rootPosition.length; i++) pushFloat32(c.rootPosition[i]);
    pushFloat32(c.rootHeading);
  }
  let h = 0x811c9dc5;
  for (const b of bytes) h = Math.imul(h ^ b, 0x01000193);
  return h >>> 0;
}

/** A character with `nJoints` joints filled from a seeded rng. */
function makeCharacter(id: string, nJoints = 3, seed = 1): PoseHashInput {
  const rng = createRng(seed);
  const t = new Float32Array(3 * nJoints);
  const r = new Float32Array(4 * nJoints);
  for (let i = 0; i < t.length; i++) t[i] = rng.range(-1, 1);
  for (let i = 0; i < r.length; i++) r[i] = rng.range(-1, 1);
  return { id, t, r, rootPosition: [rng.range(-10, 10), 0, rng.range(-10, 10)], rootHeading: rng.range(-Math.PI, Math.PI) };
}

/** A deep copy of a character, with fresh typed arrays. */
function cloneCharacter(c: PoseHashInput): PoseHashInput {
  return { id: c.id, t: c.t.slice(), r: c.r.slice(), rootPosition: Array.from(c.rootPosition), rootHeading: c.rootHeading };
}

const FIXED: readonly PoseHashInput[] = [
  { id: 'b', t: Float32Array.of(0, 1, 0), r: Float32Array.of(0, 0, 0, 1), rootPosition: [1, 0, -2], rootHeading: 0.5 },
  { id: 'a', t: Float32Array.of(0.25, -0, 3), r: Float32Array.of(0, 0.7071067811865476, 0, 0.7071067811865476), rootPosition: [0, 0, 0], rootHeading: -1 },
];

describe('hashPoses', () => {
  it('matches an independent reference over the documented byte stream, and its recorded value', () => {
    expect(hashPoses(FIXED)).toBe(referenceHash(FIXED));
    expect(hashPoses(FIXED)).toBe(GOLDEN_FIXED);
  });

  it('matches the reference on random characters with non-ASCII ids', () => {
    const chars = ['npc-07', 'Zoë', 'npc-10', '司机', 'a😀'].map((id, k) => makeCharacter(id, 5 + k, 100 + k));
    expect(hashPoses(chars)).toBe(referenceHash(chars));
  });

  it('gives identical inputs in separate arrays the same hash', () => {
    const a = [makeCharacter('x'), makeCharacter('y', 4, 2)];
    expect(hashPoses(a.map(cloneCharacter))).toBe(hashPoses(a));
  });

  it('changes when one bit of one float changes', () => {
    const base = [makeCharacter('x'), makeCharacter('y', 4, 2)];
    const h0 = hashPoses(base);
    for (const which of ['t', 'r'] as const) {
      const changed = base.map(cloneCharacter);
      new Uint32Array(changed[1][which].buffer)[2] ^= 1;
      expect(hashPoses(changed)).not.toBe(h0);
    }
    const moved = base.map(cloneCharacter);
    moved[0].rootHeading = Math.fround(moved[0].rootHeading) + 2 ** -20;
    expect(hashPoses(moved)).not.toBe(h0);
  });

  it('does not depend on the order of the characters in the list, and leaves the list alone', () => {
    const chars = ['c', 'a', 'b', 'aa'].map((id, k) => makeCharacter(id, 3, k));
    const ids = chars.map((c) => c.id);
    const h = hashPoses(chars);
    expect(hashPoses(chars.slice().reverse())).toBe(h);
    expect(hashPoses([chars[2], chars[0], chars[3], chars[1]])).toBe(h);
    expect(chars.map((c) => c.id)).toEqual(ids);
  });

  it('tells characters apart by id: swapping two poses between ids changes the hash', () => {
    const a = makeCharacter('a', 3, 1), b = makeCharacter('b', 3, 2);
    const swapped = [{ ...a, t: b.t, r: b.r }, { ...b, t: a.t, r: a.r }];
    expect(hashPoses(swapped)).not.toBe(hashPoses([a, b]));
  });

  it('hashes only the bytes of a subarray view, whatever its offset in the buffer', () => {
    const arena = new Float32Array(64);
    const rng = createRng(5);
    for (let i = 0; i < arena.length; i++) arena[i] = rng.range(-1, 1);
    const views: PoseHashInput[] = [
      { id: 'p', t: arena.subarray(1, 10), r: arena.subarray(13, 25), rootPosition: [0, 0, 0], rootHeading: 0 },
      { id: 'q', t: arena.subarray(30, 39), r: arena.subarray(39, 51), rootPosition: [1, 2, 3], rootHeading: 1 },
    ];
    const copies = views.map(cloneCharacter);
    expect(copies[0].t.byteOffset).toBe(0);
    expect(hashPoses(views)).toBe(hashPoses(copies));
    expect(hashPoses(views)).toBe(referenceHash(copies));
  });

  it('keeps NaN payloads and the sign of zero, reading raw bits', () => {
    const nanA = new Float32Array(new Uint32Array([0x7fc00000]).buffer);
    const nanB = new Float32Array(new Uint32Array([0x7fc00001]).buffer);
    const h = createPoseHasher();
    h.addFloat32Array(nanA);
    const ha = h.value();
    h.reset();
    h.addFloat32Array(nanB);
    expect(h.value()).not.toBe(ha);
    h.reset();
    h.addFloat32Array(Float32Array.of(0));
    const hz = h.value();
    h.reset();
    h.addFloat32Array(Float32Array.of(-0));
    expect(h.value()).not.toBe(hz);
  });

  it('throws on duplicate ids and hashes an empty list to the FNV offset basis', () => {
    expect(() => hashPoses([makeCharacter('x'), makeCharacter('x', 3, 2)])).toThrow(/\[world\].*duplicate/);
    expect(hashPoses([])).toBe(0x811c9dc5);
  });
});

describe('createPoseHasher', () => {
  it('rounds addFloat to float32 and hashes it like the same value in a Float32Array', () => {
    const a = createPoseHasher(), b = createPoseHasher(), c = createPoseHasher();
    a.addFloat(0.1);
    b.addFloat32Array(Float32Array.of(0.1));
    c.addFloat(Math.fround(0.1));
    expect(a.value()).toBe(b.value());
    expect(c.value()).toBe(b.value());
  });

  it('length-prefixes strings, so where one string ends is part of the hash', () => {
    const a = createPoseHasher(), b = createPoseHasher();
    a.addString('ab'); a.addString('c');
    b.addString('a'); b.addString('bc');
    expect(a.value()).not.toBe(b.value());
  });

  it('hashes a uint32 as its four little-endian bytes', () => {
    const h = createPoseHasher();
    h.addUint32(0x04030201);
    let ref = 0x811c9dc5;
    for (const byte of [1, 2, 3, 4]) ref = Math.imul(ref ^ byte, 0x01000193);
    expect(h.value()).toBe(ref >>> 0);
  });

  it('starts over on reset and always returns a uint32', () => {
    const h = createPoseHasher();
    const empty = h.value();
    for (let i = 0; i < 50; i++) {
      h.addFloat(i * 1.37);
      const v = h.value();
      expect(Number.isInteger(v) && v >= 0 && v < 2 ** 32).toBe(true);
    }
    h.reset();
    expect(h.value()).toBe(empty);
  });

  it('stays correct when views of different buffers alternate, and when a buffer is reused', () => {
    const x = Float32Array.of(1, 2, 3, 4), y = Float32Array.of(5, 6, 7, 8);
    const h = createPoseHasher(), ref = createPoseHasher();
    h.addFloat32Array(x.subarray(1)); h.addFloat32Array(y); h.addFloat32Array(x.subarray(0, 2)); h.addFloat32Array(x);
    for (const v of [2, 3, 4, 5, 6, 7, 8, 1, 2, 1, 2, 3, 4]) ref.addFloat(v);
    expect(h.value()).toBe(ref.value());
  });

  it('hashes views over a SharedArrayBuffer like ordinary ones', () => {
    const shared = new Float32Array(new SharedArrayBuffer(32));
    shared.set([0.5, -2, 3.25, 9]);
    const h = createPoseHasher(), ref = createPoseHasher();
    h.addFloat32Array(shared.subarray(1, 3));
    ref.addFloat32Array(Float32Array.of(-2, 3.25));
    expect(h.value()).toBe(ref.value());
  });
});

/** Recorded once: the hash of FIXED. A change means the pose-hash format changed. */
const GOLDEN_FIXED = 0x58f5bf99;
