import { describe, expect, it } from 'vitest';
import { CHOREOGRAPHER_PALETTE, choreographerColor, choreographerCssColor } from '../../../src/editor/viewer/choreographer-colors.ts';

describe('choreographer colours', () => {
  const standard = ['locomotion', 'jump', 'sit', 'gesture', 'gaze', 'reach', 'ragdoll'];

  it('tell the default character type\'s choreographers apart, with the paper\'s Figure 2 colours', () => {
    expect(new Set(standard.map(choreographerColor)).size).toBe(standard.length);
    expect(choreographerCssColor('locomotion')).toBe('#27ae60');
    expect(choreographerCssColor('gesture')).toBe('#2f80ed');
    expect(choreographerCssColor('reach')).toBe('#eb5757');
  });

  it('give any other id a palette colour that depends on the id alone', () => {
    const c = choreographerColor('my-wave');
    expect(CHOREOGRAPHER_PALETTE).toContain(c);
    expect(choreographerColor('my-wave')).toBe(c);
    const others = ['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h'].map(choreographerColor);
    expect(new Set(others).size).toBeGreaterThan(3);
  });
});
