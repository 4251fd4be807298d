/**
 * The second character type (public/assets/character-types/three-adapter.json): an unmodified
 * three.js AnimationMixer and CCDIKSolver as choreographers in an ordinary pose graph with
 * the project's own gesture and gaze, driven through capability bindings.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { createBuiltinClips } from '../../src/assets/clips/index.ts';
import { createStandardRegistry } from '../../src/choreographers/index.ts';
import { threeCcdIkType } from '../../src/choreographers/three-ccdik/index.ts';
import { threeMixerType } from '../../src/choreographers/three-mixer/index.ts';
import { CapabilityBindingsSchema, CapabilityRunner } from '../../src/core/character/index.ts';
import { createClipLibrary } from '../../src/core/clip/index.ts';
import { createReferenceHumanoid } from '../../src/core/skeleton/index.ts';
import { createWorld } from '../../src/core/world/index.ts';

const type = JSON.parse(readFileSync(new URL('../../public/assets/character-types/three-adapter.json', import.meta.url), 'utf8')) as { id: string; capabilities: unknown };

describe('the three.js adapter character type', () => {
  test('plays clips through the mixer, gestures over them and reaches with CCDIKSolver', () => {
    const registry = createStandardRegistry({ extra: [threeMixerType, threeCcdIkType] });
    const world = createWorld({
      seed: 2, characterTypes: [type], characters: [{ id: 'a', type: type.id }],
    }, { registry, clips: createClipLibrary(createBuiltinClips(createReferenceHumanoid())) });
    const c = world.characters[0];
    const body = new CapabilityRunner(c.coordinator, CapabilityBindingsSchema.parse(type.capabilities));
    const step = (n: number) => { for (let i = 0; i < n; i++) { world.step(1); body.update(); } };
    const hand = c.skeleton.jointNames.indexOf('rightHand');
    const target = [-0.35, 1.2, 0.35];
    const handToTarget = () => Math.hypot(c.worldT[3 * hand] - target[0], c.worldT[3 * hand + 1] - target[1], c.worldT[3 * hand + 2] - target[2]);
    step(30);
    expect(c.coordinator.status('mixer')).toBe('playing');
    const before = handToTarget();
    expect(body.start('ReachFor', { target })).toEqual([]);
    step(90);
    expect(before).toBeGreaterThan(0.2);
    expect(handToTarget()).toBeLessThan(0.03);
    expect(body.start('PlayClip', { name: 'walk' })).toEqual([]);
    expect(body.start('Gesture', { name: 'wave' })).toEqual([]);
    step(60);
    expect(body.outcome('PlayClip')).toBe('success');
    expect(c.coordinator.getParam('wg')).toBeGreaterThan(0.9);
    for (let k = 0; k < c.pose.r.length; k++) expect(Number.isFinite(c.pose.r[k])).toBe(true);
    world.dispose();
  });
});
