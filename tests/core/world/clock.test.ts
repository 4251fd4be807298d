import { describe, expect, it } from 'vitest';
import { createManualClock, createPerformanceClock } from '../../../src/core/world/clock.ts';

describe('createManualClock', () => {
  it('starts at the given time and moves only when advanced or set', () => {
    const clock = createManualClock(2);
    expect(clock.now()).toBe(2);
    expect(clock.now()).toBe(2);
    clock.advance(0.5);
    expect(clock.now()).toBe(2.5);
    clock.set(1);
    expect(clock.now()).toBe(1);
    expect(createManualClock().now()).toBe(0);
  });

  it('rejects a negative or non-finite advance and a non-finite set', () => {
    const clock = createManualClock();
    expect(() => clock.advance(-0.1)).toThrow(/\[world\]/);
    expect(() => clock.advance(Number.NaN)).toThrow(/\[world\]/);
    expect(() => clock.advance(Infinity)).toThrow(/\[world\]/);
    expect(() => clock.set(Number.NaN)).toThrow(/\[world\]/);
    expect(() => createManualClock(Infinity)).toThrow(/\[world\]/);
    expect(clock.now()).toBe(0);
  });
});

describe('createPerformanceClock', () => {
  it('reads the injected performance object in seconds at every call', () => {
    let ms = 1500;
    let calls = 0;
    const clock = createPerformanceClock({ now: () => { calls++; return ms; } });
    expect(clock.now()).toBe(1.5);
    ms = 1750;
    expect(clock.now()).toBe(1.75);
    expect(calls).toBe(2);
  });

  it('calls now() on the object itself, so a real Performance keeps its this', () => {
    const perf = { base: 4000, now(this: { base: number }) { return this.base; } };
    expect(createPerformanceClock(perf).now()).toBe(4);
  });
});
