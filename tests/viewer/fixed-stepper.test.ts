import { describe, expect, it } from 'vitest';
import { createFixedStepper } from '../../src/viewer/index.ts';

describe('createFixedStepper', () => {
  it('returns no steps on the first reading', () => {
    expect(createFixedStepper().advance(12.5)).toBe(0);
  });

  it('runs one step per 1/60 s on a 60 Hz display, never 0 then 2', () => {
    const stepper = createFixedStepper({ dt: 1 / 60 });
    stepper.advance(0);
    const counts: number[] = [];
    for (let i = 1; i <= 120; i++) counts.push(stepper.advance(i / 60));
    expect(counts.every((n) => n === 1)).toBe(true);
  });

  it('runs every other frame on a 120 Hz display and keeps the remainder', () => {
    const stepper = createFixedStepper({ dt: 1 / 60 });
    stepper.advance(0);
    let total = 0;
    for (let i = 1; i <= 240; i++) total += stepper.advance(i / 120);
    expect(total).toBe(120);
  });

  it('caps a long stall at maxSteps and drops the rest', () => {
    const stepper = createFixedStepper({ dt: 0.1, maxSteps: 3 });
    stepper.advance(0);
    expect(stepper.advance(10)).toBe(3);
    expect(stepper.advance(10.1)).toBe(1);
  });

  it('ignores a clock that goes backward', () => {
    const stepper = createFixedStepper({ dt: 0.1 });
    stepper.advance(5);
    expect(stepper.advance(4)).toBe(0);
    expect(stepper.advance(4.1)).toBe(1);
  });

  it('starts over after reset', () => {
    const stepper = createFixedStepper({ dt: 0.1 });
    stepper.advance(0);
    stepper.reset();
    expect(stepper.advance(100)).toBe(0);
  });

  it('throws on a step that is not positive', () => {
    expect(() => createFixedStepper({ dt: 0 })).toThrow('[viewer]');
  });
});
