import { describe, expect, it } from 'vitest';
import { clampSpeed, framesDue, MAX_FRAMES_PER_TICK } from '../../../src/editor/app/play-clock.ts';

describe('play clock', () => {
  it('owes whole frames of real time times the speed, carrying the rest', () => {
    const a = framesDue(0, 0.025, 1, 60);
    expect(a.frames).toBe(1);
    expect(a.carry).toBeCloseTo(0.025 - 1 / 60, 9);
    const b = framesDue(a.carry, 0.025, 1, 60);
    expect(b.frames).toBe(2);
  });

  it('steps four times as many frames at 4x and a quarter at 0.25x', () => {
    expect(framesDue(0, 0.05, 4, 60).frames).toBe(MAX_FRAMES_PER_TICK);
    expect(framesDue(0, 1 / 30, 4, 60).frames).toBe(8);
    expect(framesDue(0, 1 / 15, 0.25, 60).frames).toBe(1);
    expect(framesDue(0, 1 / 30, 0.25, 60).frames).toBe(0);
  });

  it('drops what a long pause owes instead of catching up', () => {
    expect(framesDue(0, 10, 1, 60)).toEqual({ frames: MAX_FRAMES_PER_TICK, carry: 0 });
  });

  it('offers speeds from 0.25x to 4x', () => {
    expect(clampSpeed(0.1)).toBe(0.25);
    expect(clampSpeed(9)).toBe(4);
    expect(clampSpeed(1.9)).toBe(2);
  });
});
