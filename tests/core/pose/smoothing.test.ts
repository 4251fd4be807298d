import { describe, expect, it } from 'vitest';
import { clampWeight, DEFAULT_EPSILON, DEFAULT_PARAM_RATE, smoothParams } from '../../../src/core/pose/index.ts';

const E = DEFAULT_EPSILON;

/** One parameter set: n parameters with the given current, target and rate, clamped to [e, 1 - e]. */
function makeParams(current: number[], target: number[], rate: number[] = current.map(() => DEFAULT_PARAM_RATE)) {
  const n = current.length;
  return {
    n,
    current: Float64Array.from(current),
    target: Float64Array.from(target),
    rate: Float64Array.from(rate),
    lo: new Float64Array(n).fill(E),
    hi: new Float64Array(n).fill(1 - E),
  };
}

function step(p: ReturnType<typeof makeParams>, dt: number, times = 1): void {
  for (let k = 0; k < times; k++) smoothParams(p.current, p.target, p.rate, p.lo, p.hi, p.n, { dt });
}

describe('smoothParams', () => {
  it('moves each parameter toward its target by rate * t after t seconds', () => {
    const p = makeParams([0.2, 0.9, 0.5], [0.9, 0.1, 0.999], [0.5, 1, 0.25]);
    step(p, 1 / 60, 30); // half a second
    expect(Math.abs(p.current[0] - (0.2 + 0.5 * 0.5))).toBeLessThan(1e-12);
    expect(Math.abs(p.current[1] - (0.9 - 1 * 0.5))).toBeLessThan(1e-12);
    expect(Math.abs(p.current[2] - (0.5 + 0.25 * 0.5))).toBeLessThan(1e-12);
  });

  it('with the default rate of 2 per second covers 0.5 in a quarter second at 60 Hz', () => {
    const p = makeParams([0.1], [0.9]);
    step(p, 1 / 60, 15);
    expect(Math.abs(p.current[0] - 0.6)).toBeLessThan(1e-12);
  });

  it('stops exactly at the target and stays there', () => {
    const p = makeParams([0.2, 0.9], [0.5, 0.3], [2, 2]);
    step(p, 0.1, 10);
    expect(p.current[0]).toBe(0.5);
    expect(p.current[1]).toBe(0.3);
    step(p, 0.1, 5);
    expect(p.current[0]).toBe(0.5);
    expect(p.current[1]).toBe(0.3);
  });

  it('does not overshoot when one step is longer than the distance left', () => {
    const p = makeParams([0.4], [0.5], [2]);
    step(p, 1);
    expect(p.current[0]).toBe(0.5);
  });

  it('stays inside [e, 1 - e] even when the target lies outside', () => {
    const p = makeParams([0.5, 0.5], [0, 1], [3, 3]);
    for (let k = 0; k < 60; k++) {
      step(p, 1 / 30);
      for (let i = 0; i < 2; i++) {
        expect(p.current[i]).toBeGreaterThanOrEqual(E);
        expect(p.current[i]).toBeLessThanOrEqual(1 - E);
      }
    }
    expect(p.current[0]).toBe(E);
    expect(p.current[1]).toBe(1 - E);
  });

  it('pulls a value that starts outside the range back inside at once', () => {
    const p = makeParams([-3, 4], [0.5, 0.5], [0.1, 0.1]);
    step(p, 1 / 60);
    expect(p.current[0]).toBe(E);
    expect(p.current[1]).toBe(1 - E);
  });

  it('a NaN target or current never leaves NaN behind', () => {
    const p = makeParams([0.5, NaN], [NaN, 0.5]);
    step(p, 1 / 60, 3);
    expect(Number.isNaN(p.current[0])).toBe(false);
    expect(Number.isNaN(p.current[1])).toBe(false);
    expect(p.current[0]).toBeGreaterThanOrEqual(E);
    expect(p.current[1]).toBeGreaterThanOrEqual(E);
  });

  it('touches only the first n parameters', () => {
    const p = makeParams([0.2, 0.2], [0.8, 0.8]);
    smoothParams(p.current, p.target, p.rate, p.lo, p.hi, 1, { dt: 0.1 });
    expect(Math.abs(p.current[0] - 0.4)).toBeLessThan(1e-12);
    expect(p.current[1]).toBe(0.2);
  });
});

describe('clampWeight', () => {
  it('keeps values inside [e, 1 - e] as they are', () => {
    expect(clampWeight(0.3)).toBe(0.3);
    expect(clampWeight(E)).toBe(E);
  });

  it('clamps below e and above 1 - e, infinities included', () => {
    expect(clampWeight(0)).toBe(E);
    expect(clampWeight(-5)).toBe(E);
    expect(clampWeight(1)).toBe(1 - E);
    expect(clampWeight(Infinity)).toBe(1 - E);
    expect(clampWeight(-Infinity)).toBe(E);
  });

  it('turns NaN into e', () => {
    expect(clampWeight(NaN)).toBe(E);
    expect(clampWeight(NaN, 0.01)).toBe(0.01);
  });

  it('honours a custom epsilon', () => {
    expect(clampWeight(0.005, 0.01)).toBe(0.01);
    expect(clampWeight(0.995, 0.01)).toBe(0.99);
  });
});
