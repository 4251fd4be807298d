/**
 * The chair affordance on a real character (createWorldBody over the standard registry,
 * the fixture of tests/behavior/body): the character walks to the spot in front of the
 * chair, turns to the chair's heading, sits, and its hips joint ends within 3 cm of the
 * seat point + hipsAboveSeat (sitGeometry); the seat is held while seated and freed after
 * the standUp affordance. Terminated on the way, the walk stops and the seat is free.
 */
import { describe, expect, test } from 'vitest';
import { sitGeometry } from '../../../src/assets/clips/index.ts';
import { chair, createObjectWorld } from '../../../src/behavior/objects/index.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';
import { createTestWorld, SEAT } from '../body/world-fixture.ts';

const skeleton = createReferenceHumanoid();
const geo = sitGeometry(skeleton);

describe('chair sit on a real character', () => {
  test('walks to the chair, turns, sits: the hips end within 3 cm of seat + hipsAboveSeat', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const objects = createObjectWorld([chair('c', { position: [1.5, 0, 2.5], heading: Math.PI, seatBack: SEAT.back, seatHeight: SEAT.height })]);
    expect(objects.diagnostics).toEqual([]);
    const { body, actor } = tw.chars.a;
    const sit = objects.useAffordance(actor, 'c', 'sit');
    const states: string[] = [];
    tw.until(() => {
      objects.tick({ time: tw.world.time });
      if (states[states.length - 1] !== sit.current()) states.push(sit.current());
      return sit.status() !== 'running';
    }, 2400);
    expect(sit.status()).toBe('success');
    expect(states).toEqual(['approach', 'align', 'sit', '']);
    expect(sit.trace).toEqual(['approach', 'align', 'sit', 'report']);
    tw.run(30); // let the seated pose settle
    const ch = body.character;
    const hips = skeleton.humanoid.hips!;
    const m = [ch.worldT[3 * hips], ch.worldT[3 * hips + 1], ch.worldT[3 * hips + 2]];
    const h = ch.root.heading, c = Math.cos(h), s = Math.sin(h), p = ch.root.position;
    const at = [p[0] + c * m[0] + s * m[2], p[1] + m[1], p[2] - s * m[0] + c * m[2]];
    const want = [1.5, SEAT.height + geo.hipsAboveSeat, 2.5];
    expect(Math.hypot(at[0] - want[0], at[1] - want[1], at[2] - want[2])).toBeLessThan(0.03);
    expect(Math.abs(Math.atan2(Math.sin(h - Math.PI), Math.cos(h - Math.PI)))).toBeLessThan(0.1);
    expect(objects.occupants('c')).toEqual(['a']);

    const up = objects.useAffordance(actor, 'c', 'standUp');
    tw.until(() => { objects.tick({ time: tw.world.time }); return up.status() !== 'running'; }, 900);
    expect(up.status()).toBe('success');
    objects.tick({ time: tw.world.time });
    expect(body.isSitting()).toBe(false);
    expect(objects.occupants('c')).toEqual([null]);
  });

  test('terminated while walking: the walk stops and the seat is free again', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const objects = createObjectWorld([chair('c', { position: [0, 0, 4], heading: Math.PI, seatBack: SEAT.back })]);
    const { body, actor } = tw.chars.a;
    const sit = objects.useAffordance(actor, 'c', 'sit');
    tw.until(() => { objects.tick({ time: tw.world.time }); return false; }, 60);
    expect(sit.current()).toBe('approach');
    expect(body.isNavigating()).toBe(true);
    sit.terminate();
    tw.until(() => { objects.tick({ time: tw.world.time }); return sit.status() !== 'running'; }, 300);
    expect(sit.reason()).toBe('terminated');
    expect(body.isNavigating()).toBe(false);
    expect(objects.occupants('c')).toEqual([null]);
  });
});
