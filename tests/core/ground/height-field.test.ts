import { describe, expect, test } from 'vitest';
import { FlatGround, HeightField, heightFieldFromTriangles } from '../../../src/core/ground/index.ts';

const io = new Float64Array(6);
function sample(g: { sample(io: Float64Array, o: number): void }, x: number, z: number): { h: number; n: number[] } {
  io[0] = x; io[2] = z;
  g.sample(io, 0);
  return { h: io[1], n: [io[3], io[4], io[5]] };
}

describe('ground height fields', () => {
  test('a flat ground gives its height and +Y everywhere', () => {
    expect(sample(new FlatGround(0.25), 13, -4)).toEqual({ h: 0.25, n: [0, 1, 0] });
  });

  test('a grid interpolates bilinearly, clamps outside, and its normal leans against the slope', () => {
    // h = 0.5 * x on a 3 x 3 grid of 1 m cells from (0, 0).
    const heights = Float32Array.from([0, 0.5, 1, 0, 0.5, 1, 0, 0.5, 1]);
    const g = new HeightField({ originX: 0, originZ: 0, cellSize: 1, nx: 3, nz: 3, heights });
    const a = sample(g, 1.3, 0.7);
    expect(a.h).toBeCloseTo(0.65, 6);
    const n = 1 / Math.sqrt(1 + 0.25);
    expect(a.n[0]).toBeCloseTo(-0.5 * n, 6);
    expect(a.n[1]).toBeCloseTo(n, 6);
    expect(a.n[2]).toBeCloseTo(0, 6);
    expect(sample(g, 10, 10).h).toBeCloseTo(1, 6);
    expect(sample(g, -10, 1).h).toBeCloseTo(0, 6);
    expect(sample(g, NaN, NaN).h).toBe(0);
  });

  test('rasterized triangles give the surface height, the highest under a cap, and the fallback elsewhere', () => {
    // A 4 x 4 m floor at y = 0 and a 2 x 2 m platform at y = 0.3 over x, z in [0, 2]; a roof at 2.5 m.
    const positions = [
      -2, 0, -2, 2, 0, -2, 2, 0, 2, -2, 0, 2,
      0, 0.3, 0, 2, 0.3, 0, 2, 0.3, 2, 0, 0.3, 2,
      -2, 2.5, -2, 2, 2.5, -2, 2, 2.5, 2, -2, 2.5, 2,
    ];
    const quad = (b: number) => [b, b + 2, b + 1, b, b + 3, b + 2];
    const indices = [...quad(0), ...quad(4), ...quad(8)];
    const g = heightFieldFromTriangles(positions, indices, 0.1, { maxHeight: 1.5, fallback: -1 });
    expect(sample(g, -1, -1).h).toBeCloseTo(0, 5);
    expect(sample(g, 1, 1).h).toBeCloseTo(0.3, 5);
    const open = heightFieldFromTriangles([0, 0, 0, 1, 0, 0, 0, 0, 1], [0, 1, 2], 0.25, { fallback: -1 });
    expect(sample(open, 0.1, 0.1).h).toBeCloseTo(0, 5);
    expect(sample(open, 1, 1).h).toBe(-1); // the corner no triangle covers
    expect(() => heightFieldFromTriangles([0, 0, 0, 1e6, 0, 1e6, 0, 0, 1], [0, 1, 2], 0.01)).toThrow(/cap/);
  });
});
