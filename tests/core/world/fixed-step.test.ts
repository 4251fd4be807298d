import { describe, expect, it } from 'vitest';
import { createManualClock } from '../../../src/core/world/clock.ts';
import { createFixedStepLoop, FIXED_STEP_DEFAULTS, stepSeconds, type FixedStepOptions } from '../../../src/core/world/fixed-step.ts';

/** Ticks `loop` at each real time and advances it by what it asked for; returns the step counts. */
function runTicks(loop: ReturnType<typeof createFixedStepLoop>, times: readonly number[]): number[] {
  return times.map((t) => {
    const n = loop.tick(t);
    loop.advance(n);
    return n;
  });
}

describe('createFixedStepLoop', () => {
  it('runs 0, 3 and 3 steps at 60 Hz for real times 0, 0.05 and 0.1', () => {
    const loop = createFixedStepLoop();
    expect(runTicks(loop, [0, 0.05, 0.1])).toEqual([0, 3, 3]);
    expect(loop.frame).toBe(6);
    expect(loop.time).toBe(0.1);
  });

  it('uses 60 Hz and 8 steps per tick by default and takes undefined options as defaults', () => {
    const loop = createFixedStepLoop({ rate: undefined });
    expect(loop.rate).toBe(60);
    expect(loop.maxStepsPerTick).toBe(8);
    expect(loop.stepSeconds).toBe(1 / 60);
    expect(FIXED_STEP_DEFAULTS).toEqual({ rate: 60, maxStepsPerTick: 8 });
  });

  it('does not mutate the options object', () => {
    const options: Partial<FixedStepOptions> = { rate: 30 };
    createFixedStepLoop(options);
    expect(options).toEqual({ rate: 30 });
  });

  it('keeps time equal to frame / rate exactly, where summing step lengths would drift', () => {
    const loop = createFixedStepLoop();
    let summed = 0;
    let drifted = false;
    for (let i = 1; i <= 100_000; i++) {
      loop.advance(1);
      summed += 1 / 60;
      if (loop.time !== i / 60) throw new Error(`time at frame ${i} is ${loop.time}`);
      if (summed !== i / 60) drifted = true;
    }
    expect(loop.time).toBe(100_000 / 60);
    expect(drifted).toBe(true);
  });

  it('runs exactly one step per tick when ticked at k / 60 seconds, however the reading was computed', () => {
    const a = createFixedStepLoop();
    const b = createFixedStepLoop();
    const c = createFixedStepLoop();
    let accumulated = 0;
    a.tick(0); b.tick(0); c.tick(0);
    for (let k = 1; k <= 3600; k++) {
      accumulated += 1 / 60;
      a.advance(a.tick(k / 60));
      b.advance(b.tick(k * (1 / 60)));
      c.advance(c.tick(accumulated));
    }
    expect([a.frame, b.frame, c.frame]).toEqual([3600, 3600, 3600]);
    expect(a.droppedSteps + b.droppedSteps + c.droppedSteps).toBe(0);
  });

  it('does not lose fractional steps between ticks', () => {
    const loop = createFixedStepLoop();
    // 0.025 s is 1.5 steps at 60 Hz: 1 now, the half carries over to make 2 next time.
    expect(runTicks(loop, [10, 10.025, 10.05])).toEqual([0, 1, 2]);
  });

  it('reports alpha as the fraction of a step past the last due step', () => {
    const loop = createFixedStepLoop();
    loop.tick(0);
    loop.advance(loop.tick(0.025));
    expect(Math.abs(loop.alpha - 0.5)).toBeLessThan(1e-9);
    loop.advance(loop.tick(2 / 60));
    expect(loop.alpha).toBe(0);
  });

  it('clamps a long stall to maxStepsPerTick and counts the dropped steps', () => {
    const loop = createFixedStepLoop({ maxStepsPerTick: 8 });
    expect(runTicks(loop, [0, 1])).toEqual([0, 8]);
    expect(loop.droppedSteps).toBe(52);
    expect(loop.frame).toBe(8);
    // The dropped backlog is gone: the next frame of real time gives one step.
    expect(runTicks(loop, [1 + 1 / 60])).toEqual([1]);
    expect(loop.droppedSteps).toBe(52);
  });

  it('does not move frame in tick: only advance does', () => {
    const loop = createFixedStepLoop();
    loop.tick(0);
    expect(loop.tick(0.05)).toBe(3);
    expect(loop.frame).toBe(0);
    // The three steps were handed out once; asking again at the same time gives none.
    expect(loop.tick(0.05)).toBe(0);
    loop.advance(3);
    expect(loop.frame).toBe(3);
  });

  it('rejects advancing by a negative or fractional count and ticking at a non-finite time', () => {
    const loop = createFixedStepLoop();
    expect(() => loop.advance(-1)).toThrow(/\[world\]/);
    expect(() => loop.advance(1.5)).toThrow(/\[world\]/);
    expect(() => loop.tick(Number.NaN)).toThrow(/\[world\]/);
    expect(loop.frame).toBe(0);
  });

  it('re-anchors without running steps when the clock goes backward', () => {
    const loop = createFixedStepLoop();
    expect(runTicks(loop, [5, 5.05, 2, 2.05])).toEqual([0, 3, 0, 3]);
    expect(loop.frame).toBe(6);
  });

  it('forgets the paused interval after resync, without dropping steps', () => {
    const loop = createFixedStepLoop();
    runTicks(loop, [0, 0.05]);
    loop.resync();
    expect(runTicks(loop, [100, 100 + 2 / 60])).toEqual([0, 2]);
    expect(loop.frame).toBe(5);
    expect(loop.droppedSteps).toBe(0);
  });

  it('goes back to frame 0 with nothing dropped on reset', () => {
    const loop = createFixedStepLoop({ maxStepsPerTick: 2 });
    runTicks(loop, [0, 1]);
    loop.reset();
    expect([loop.frame, loop.time, loop.droppedSteps, loop.alpha]).toEqual([0, 0, 0, 0]);
    expect(runTicks(loop, [50, 50 + 1 / 60])).toEqual([0, 1]);
  });

  it('snapshots to plain data and restores frame, time and dropped steps', () => {
    const loop = createFixedStepLoop({ maxStepsPerTick: 4 });
    runTicks(loop, [0, 0.05, 0.5]);
    const snap = loop.snapshot();
    expect(JSON.parse(JSON.stringify(snap))).toEqual(snap);
    expect(snap).toEqual({ rate: 60, frame: 7, droppedSteps: 23 });
    runTicks(loop, [0.6, 0.7]);
    expect(loop.frame).not.toBe(7);
    loop.restore(snap);
    expect(loop.frame).toBe(7);
    expect(loop.time).toBe(7 / 60);
    expect(loop.droppedSteps).toBe(23);
    // The real-time anchor is not restored: the next tick re-anchors.
    expect(loop.tick(0.9)).toBe(0);
  });

  it('refuses a snapshot from a loop at another rate or with a bad frame', () => {
    const loop = createFixedStepLoop();
    const other = createFixedStepLoop({ rate: 30 });
    expect(() => loop.restore(other.snapshot())).toThrow(/\[world\]/);
    expect(() => loop.restore({ rate: 60, frame: 1.5, droppedSteps: 0 })).toThrow(/\[world\]/);
  });

  it('rejects a non-positive rate and a maxStepsPerTick below 1', () => {
    expect(() => createFixedStepLoop({ rate: 0 })).toThrow(/\[world\]/);
    expect(() => createFixedStepLoop({ rate: Infinity })).toThrow(/\[world\]/);
    expect(() => createFixedStepLoop({ maxStepsPerTick: 0 })).toThrow(/\[world\]/);
    expect(() => createFixedStepLoop({ maxStepsPerTick: 2.5 })).toThrow(/\[world\]/);
  });

  it('runs at other rates, such as behavior at 30 Hz', () => {
    const loop = createFixedStepLoop({ rate: 30 });
    expect(runTicks(loop, [0, 0.1, 0.2])).toEqual([0, 3, 3]);
    expect(loop.time).toBe(0.2);
    expect(stepSeconds(30)).toBe(1 / 30);
  });

  it('is driven by an injected manual clock', () => {
    const clock = createManualClock(3);
    const loop = createFixedStepLoop();
    const counts: number[] = [];
    for (let i = 0; i < 5; i++) {
      const n = loop.tick(clock.now());
      loop.advance(n);
      counts.push(n);
      clock.advance(1 / 30);
    }
    expect(counts).toEqual([0, 2, 2, 2, 2]);
  });
});
