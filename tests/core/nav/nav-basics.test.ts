import { describe, expect, test } from 'vitest';
import {
  BOX_STRIDE, boxFootprintDistance, checkTriangles, compileBoxes, createPathQueue, decodeBase64, encodeBase64,
  headingOf, pushOutOfBox, readObj, segmentHitsBox, wrapAngle, atan2Portable,
} from '../../../src/core/nav/index.ts';
import { mulberry32, uniform } from '../../helpers/rng.ts';

describe('navigation math', () => {
  test('atan2Portable stays within 1e-5 rad of Math.atan2 all around the circle', () => {
    const rng = mulberry32(5);
    let worst = 0;
    for (let k = 0; k < 20000; k++) {
      const y = uniform(rng, -10, 10), x = uniform(rng, -10, 10);
      worst = Math.max(worst, Math.abs(atan2Portable(y, x) - Math.atan2(y, x)));
    }
    for (const [y, x] of [[0, 1], [1, 0], [0, -1], [-1, 0], [1, 1], [-1, -1], [1e-9, -1]]) worst = Math.max(worst, Math.abs(atan2Portable(y, x) - Math.atan2(y, x)));
    expect(worst).toBeLessThan(1e-5);
    expect(atan2Portable(0, 0)).toBe(0);
  });

  test('headings face +Z at 0 and +X at a quarter turn; wrapAngle folds into [-pi, pi)', () => {
    expect(headingOf(0, 1)).toBeCloseTo(0, 9);
    expect(Math.abs(headingOf(1, 0) - Math.PI / 2)).toBeLessThan(1e-5);
    expect(Math.abs(wrapAngle(3 * Math.PI + 0.25) - (-Math.PI + 0.25))).toBeLessThan(1e-12);
    expect(Math.abs(wrapAngle(-0.5) + 0.5)).toBeLessThan(1e-15);
  });
});

describe('box obstacles', () => {
  const boxes = compileBoxes([{ center: [2, 1, 3], size: [2, 2, 4], rotationY: Math.PI / 2 }]);

  test('the footprint distance is negative inside, the distance outside, after rotation', () => {
    // Rotated a quarter turn, the 2 x 4 box spans 4 m in x and 2 m in z.
    expect(boxFootprintDistance(boxes, 0, 2, 3)).toBeCloseTo(-1, 9);
    expect(boxFootprintDistance(boxes, 0, 5, 3)).toBeCloseTo(1, 9);
    expect(boxFootprintDistance(boxes, 0, 2, 5)).toBeCloseTo(1, 9);
  });

  test('pushOutOfBox leaves a point at least the radius from the footprint', () => {
    const p = Float64Array.of(2.5, 0, 3.2);
    expect(pushOutOfBox(boxes, 0, Float64Array.of(0.4), 0, p, 0)).toBe(true);
    expect(boxFootprintDistance(boxes, 0, p[0], p[2])).toBeGreaterThanOrEqual(0.4 - 1e-9);
    const q = Float64Array.of(10, 0, 10);
    expect(pushOutOfBox(boxes, 0, Float64Array.of(0.4), 0, q, 0)).toBe(false);
  });

  test('a segment crossing the footprint hits it, one passing beside it does not', () => {
    const hits = (grow: number, a: number[], b: number[]) => segmentHitsBox(boxes, 0, Float64Array.of(grow), 0, Float64Array.from(a), 0, Float64Array.from(b), 0);
    expect(hits(0, [-5, 0, 3], [10, 0, 3])).toBe(true);
    expect(hits(0, [-5, 0, 4.5], [10, 0, 4.5])).toBe(false);
    expect(hits(0.6, [-5, 0, 4.5], [10, 0, 4.5])).toBe(true);
    expect(BOX_STRIDE).toBe(8);
  });
});

describe('OBJ and walkable triangles', () => {
  test('quads are fan-triangulated and negative and slashed indices resolve', () => {
    const r = readObj('# a quad\nv 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nvt 0 0\nvn 0 1 0\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf -4 -2 -1\n');
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.nVertices).toBe(4);
    expect(Array.from(r.mesh.indices)).toEqual([0, 1, 2, 0, 2, 3, 0, 2, 3]);
  });

  test('bad OBJ text comes back as an error with its line', () => {
    const r = readObj('v 0 0 0\nv 1 0 0\nf 1 2 9\n');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.line).toBe(3);
    expect(readObj('v 0 zero 0\n').ok).toBe(false);
  });

  test('checkTriangles reports empty, non-finite, out-of-range and zero-area soups', () => {
    const t = (p: number[], i: number[]) => checkTriangles({ positions: Float32Array.from(p), indices: Uint32Array.from(i) });
    expect(t([], [])[0].code).toBe('nav/empty-level');
    expect(t([0, 0, 0, 1, 0, 0, NaN, 0, 1], [0, 1, 2])[0].code).toBe('nav/degenerate-level');
    expect(t([0, 0, 0, 1, 0, 0, 0, 0, 1], [0, 1, 7])[0].code).toBe('nav/degenerate-level');
    expect(t([0, 0, 0, 1, 0, 0, 2, 0, 0], [0, 1, 2])[0].code).toBe('nav/degenerate-level');
    expect(t([0, 0, 0, 1, 0, 0, 0, 0, 1], [0, 1, 2])).toEqual([]);
  });
});

describe('base64', () => {
  test('round-trips bytes of every length and rejects bad text', () => {
    const rng = mulberry32(9);
    for (let n = 0; n < 40; n++) {
      const bytes = Uint8Array.from({ length: n }, () => Math.floor(rng() * 256));
      const text = encodeBase64(bytes);
      expect(text.length % 4).toBe(0);
      expect(Array.from(decodeBase64(text) ?? [])).toEqual(Array.from(bytes));
    }
    expect(encodeBase64(Uint8Array.of(77, 97, 110))).toBe('TWFu');
    expect(decodeBase64('TWF')).toBeUndefined();
    expect(decodeBase64('TW!u')).toBeUndefined();
  });
});

describe('the path request queue', () => {
  test('a burst is spread evenly and every request is served within the latency bound', () => {
    const latency = 15;
    const q = createPathQueue(400, { latencyFrames: latency, minPerFrame: 4 });
    const servedAt = new Int32Array(400).fill(-1);
    for (let i = 0; i < 300; i++) q.request(i, 0);
    const perFrame: number[] = [];
    for (let f = 0; f < 40; f++) perFrame.push(q.drain(f, (i) => { servedAt[i] = f; }));
    expect(Math.max(...servedAt)).toBeLessThanOrEqual(latency);
    expect(Math.min(...servedAt.subarray(0, 300))).toBe(0);
    expect(q.maxWaitFrames).toBeLessThanOrEqual(latency);
    // Even: no frame serves more than the rate that meets the deadline, ceil(300 / 16).
    expect(Math.max(...perFrame)).toBeLessThanOrEqual(Math.ceil(300 / (latency + 1)));
    expect(perFrame.reduce((s, v) => s + v, 0)).toBe(300);
  });

  test('asking again keeps the place in line, and a cancelled request is not served', () => {
    const q = createPathQueue(8, { latencyFrames: 4, minPerFrame: 1 });
    const order: number[] = [];
    q.request(3, 0); q.request(5, 0); q.request(3, 0); q.request(6, 0);
    q.cancel(5);
    expect(q.isWaiting(5)).toBe(false);
    for (let f = 0; f < 6; f++) q.drain(f, (i) => order.push(i));
    expect(order).toEqual([3, 6]);
    q.cancel(6); q.request(6, 7);
    q.drain(7, (i) => order.push(i));
    expect(order).toEqual([3, 6, 6]);
  });
});
