/**
 * Actor tasks on real characters beyond the Body tests: terminating a SitDown waits for the
 * stand-up, a stand-first GoTo from a seat, GazeAt's success on target and its fade after a
 * termination, Jump and Impulse until their choreographers finish, and a terminated GoTo.
 */
import { describe, expect, test } from 'vitest';
import { createTestWorld, SEAT } from './world-fixture.ts';

const seatBehind = [0, SEAT.height, -SEAT.back];

describe('Actor on real characters', () => {
  test('terminating a SitDown stands the character up before the task reports', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const c = body.character.coordinator;
    const sit = actor.start('SitDown', { seat: seatBehind });
    tw.run(60); // sitting down takes two seconds
    expect(sit.status()).toBe('running');
    sit.terminate();
    let frames = 0;
    while (sit.status() === 'running' && frames < 900) { tw.run(2); frames += 2; }
    expect(sit.reason()).toBe('terminated');
    expect(frames).toBeGreaterThan(30);
    expect(body.isSitting()).toBe(false);
    expect(c.getParam('ws')).toBeLessThan(0.01);
  });

  test('GoTo from a seat: refused by default, stands up first when asked', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const sit = actor.start('SitDown', { seat: seatBehind });
    tw.until(() => sit.status() !== 'running', 600);
    expect(sit.status()).toBe('success');
    expect(actor.start('GoTo', { target: [2, 0, 3] }).diagnostics.map((d) => d.code)).toEqual(['body/conflict']);
    const walk = actor.start('GoTo', { target: [2, 0, 3] }, { whileSitting: 'stand-first' });
    expect(walk.diagnostics).toEqual([]);
    tw.run(30);
    expect(body.isSitting()).toBe(true); // still standing up
    expect(body.state('GoTo')).toBe('idle');
    tw.until(() => walk.status() !== 'running', 1500);
    expect(walk.status()).toBe('success');
    const p = body.character.root.position;
    expect(Math.hypot(p[0] - 2, p[2] - 3)).toBeLessThan(0.5);
  });

  test('GazeAt succeeds on target; terminated, the gaze returns and wz falls before it reports', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const c = body.character.coordinator;
    const gaze = actor.start('GazeAt', { target: [1, 1.6, 2] });
    tw.until(() => gaze.status() !== 'running', 300);
    expect(gaze.status()).toBe('success');
    expect(c.status('gaze')).toBe('onTarget');
    const again = actor.start('GazeAt', { target: [-1.5, 1.6, 1] });
    tw.run(4);
    expect(again.status()).toBe('running');
    again.terminate();
    const wz: number[] = [];
    while (again.status() === 'running' && wz.length < 600) tw.run(1, () => wz.push(c.getParam('wz')));
    expect(again.reason()).toBe('terminated');
    expect(c.status('gaze')).toBe('idle');
    expect(wz.length).toBeGreaterThan(10);
    expect(wz[wz.length - 1]).toBeLessThan(0.01);
  });

  test('Jump succeeds when it lands; Impulse when the reaction is over', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const jump = actor.start('Jump', { target: [0, 0, 1.5] });
    const jf = tw.until(() => jump.status() !== 'running', 600);
    expect(jump.status()).toBe('success');
    expect(jf).toBeGreaterThan(30);
    expect(body.character.root.position[2]).toBeGreaterThan(1);
    const push = actor.start('Impulse', { point: [0, 1.3, 1.6], impulse: [0, 0, -60] });
    const pf = tw.until(() => push.status() !== 'running', 900);
    expect(push.status()).toBe('success');
    expect(pf).toBeGreaterThan(20);
  });

  test('a terminated GoTo stops the walk and reports on the next tick', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const walk = actor.start('GoTo', { target: [0, 0, 6] });
    tw.run(90);
    walk.terminate();
    tw.run(2);
    expect(walk.reason()).toBe('terminated');
    expect(body.isNavigating()).toBe(false);
    tw.run(90);
    const z = body.character.root.position[2];
    tw.run(30);
    expect(body.character.root.position[2]).toBeCloseTo(z, 2);
  });

  test('GoTo on a character without a navigation agent is an unknown capability', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0], b: [2, 0, 0] }, 5, ['b']);
    expect(tw.chars.a.body.has('GoTo')).toBe(true);
    expect(tw.chars.b.body.has('GoTo')).toBe(false);
    const walk = tw.chars.b.actor.start('GoTo', { target: [2, 0, 3] });
    expect(walk.reason()).toBe('refused');
    expect(walk.diagnostics.map((d) => d.code)).toEqual(['body/unknown-capability']);
  });

  // The jump reports 'done' a frame before its 'jumpEnded' arrives: a Jump started on that
  // 'done' must not take the first jump's late broadcast as its own end (the runner ignores
  // broadcasts delivered with the start's messages).
  test('a Jump started as the previous one lands also lands', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { actor } = tw.chars.a;
    const first = actor.start('Jump', { target: [0, 0, 1.5] });
    tw.until(() => first.status() !== 'running', 600);
    expect(first.status()).toBe('success');
    const second = actor.start('Jump', { target: [0, 0, 3] });
    tw.until(() => second.status() !== 'running', 600);
    expect(second.status()).toBe('success');
  });
});
