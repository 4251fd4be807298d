/**
 * The Body and the Actor on real characters in a world (default character type, standard
 * choreographers, simple navigator): walking to a point, sitting and the sit / walk
 * conflict, standing up, reaching, a reach terminated while it fades, gestures, Say, Face,
 * unknown capabilities, and determinism of the pose hash.
 */
import { describe, expect, test } from 'vitest';
import { createTestWorld, SEAT } from './world-fixture.ts';

describe('GoTo', () => {
  test('reaches the point and the root walks there with locomotion running', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const root = body.character.root;
    const task = actor.start('GoTo', { target: [3, 0, 2] });
    expect(task.diagnostics).toEqual([]);
    let topSpeed = 0;
    let walkingFrames = 0;
    let frames = 0;
    while (task.status() === 'running' && frames < 900) {
      tw.run(2, () => {
        topSpeed = Math.max(topSpeed, Math.hypot(root.velocity[0], root.velocity[2]));
        if (body.character.coordinator.status('locomotion') === 'walking') walkingFrames++;
      });
      frames += 2;
      if (frames === 20) expect(body.isNavigating()).toBe(true);
    }
    expect(task.status()).toBe('success');
    expect(task.reason()).toBe('done');
    expect(Math.hypot(root.position[0] - 3, root.position[2] - 2)).toBeLessThan(0.5);
    expect(topSpeed).toBeGreaterThan(0.5);
    expect(walkingFrames).toBeGreaterThan(30);
    expect(frames).toBeGreaterThan(60); // 3.6 m at about 1.3 m/s: not at once
    expect(body.isNavigating()).toBe(false);
  });

  test('goTo(null) stops the walk', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body } = tw.chars.a;
    expect(body.goTo([0, 0, 6])).toEqual([]);
    tw.run(60);
    expect(body.state('GoTo')).toBe('running');
    expect(body.goTo(null)).toEqual([]);
    expect(body.state('GoTo')).toBe('idle');
    tw.run(120);
    const z = body.character.root.position[2];
    tw.run(60);
    expect(Math.abs(body.character.root.position[2] - z)).toBeLessThan(0.02);
    expect(z).toBeLessThan(5);
  });
});

describe('SitDown, the conflict and StandUp', () => {
  test('sits on a seat behind, refuses to walk while seated, stands up, then walks', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const c = body.character.coordinator;
    const sit = actor.start('SitDown', { seat: [0, SEAT.height, -SEAT.back] }); // heading 0: behind is -Z
    expect(sit.diagnostics).toEqual([]);
    expect(body.isSitting()).toBe(true);
    tw.until(() => sit.status() !== 'running', 600);
    expect(sit.status()).toBe('success');
    expect(c.status('sit')).toMatch(/^(sitting|done)$/);

    const walk = actor.start('GoTo', { target: [2, 0, 2] });
    expect(walk.status()).toBe('failure');
    expect(walk.reason()).toBe('refused');
    expect(walk.diagnostics.map((d) => d.code)).toEqual(['body/conflict']);
    expect(body.goTo([2, 0, 2]).map((d) => d.code)).toEqual(['body/conflict']);
    const x = body.character.root.position[0];
    tw.run(60);
    expect(body.character.root.position[0]).toBeCloseTo(x, 3);

    const stand = actor.start('StandUp');
    tw.until(() => stand.status() !== 'running', 600);
    expect(stand.status()).toBe('success');
    expect(body.isSitting()).toBe(false);
    expect(c.status('sit')).toMatch(/^(standing|done)$/);
    expect(actor.start('GoTo', { target: [2, 0, 2] }).diagnostics).toEqual([]);
  });

  test('sitDown while walking is refused with body/conflict', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    actor.start('GoTo', { target: [0, 0, 5] });
    tw.run(30);
    const sit = actor.start('SitDown', { seat: [0, SEAT.height, 0] });
    expect(sit.reason()).toBe('refused');
    expect(sit.diagnostics.map((d) => d.code)).toEqual(['body/conflict']);
    expect(body.isSitting()).toBe(false);
  });
});

describe('ReachFor', () => {
  /** 0.45 m ahead, 0.3 m to the right, chest height: reachable from the origin facing +Z. */
  const target = [-0.3, 1.15, 0.45];
  /** Above the right shoulder: reachable, but slower. */
  const overhead = [-0.2, 1.9, 0.2];

  test('a reachable point succeeds', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const reach = actor.start('ReachFor', { target });
    const frames = tw.until(() => reach.status() !== 'running', 600);
    expect(reach.status()).toBe('success');
    expect(body.character.coordinator.status('reach')).toBe('reached');
    expect(frames).toBeGreaterThan(2);
  });

  test('terminating a reach: it releases, wr falls over several frames, then the task reports', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const c = body.character.coordinator;
    const reach = actor.start('ReachFor', { target: overhead });
    tw.run(12); // the arm is on its way (an overhead reach takes about 18 frames) and wr is rising
    expect(reach.status()).toBe('running');
    expect(c.getParam('wr')).toBeGreaterThan(0.5);
    reach.terminate();
    expect(reach.terminating()).toBe(true);
    const wr: number[] = [];
    const statuses: string[] = [];
    let frames = 0;
    while (reach.status() === 'running' && frames < 300) {
      tw.run(1, () => { wr.push(c.getParam('wr')); statuses.push(c.status('reach') ?? ''); });
      frames++;
    }
    expect(reach.status()).toBe('failure');
    expect(reach.reason()).toBe('terminated');
    expect(frames).toBeGreaterThan(10);
    // wr fell frame by frame, not at once, and was down when the task reported.
    let falling = 0;
    for (let i = 1; i < wr.length; i++) if (wr[i] < wr[i - 1]) falling++;
    expect(falling).toBeGreaterThan(8);
    expect(wr[0]).toBeGreaterThan(0.5);
    expect(wr[wr.length - 1]).toBeLessThan(0.01);
    expect(statuses).toContain('releasing');
    expect(statuses.indexOf('releasing')).toBeLessThan(statuses.lastIndexOf('idle'));
    expect(statuses[statuses.length - 1]).toBe('idle');
    // The log shows the request and the later report.
    const mine = actor.log.filter((e) => e.task === reach.id).map((e) => e.status);
    expect(mine).toEqual(['running', 'terminating', 'failure']);
  });
});

describe('Gesture, Say, Face, unknown capabilities', () => {
  test('wave succeeds when the clip ends; wg comes down', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const c = body.character.coordinator;
    const wave = actor.start('Gesture', { name: 'wave' });
    let sawPlaying = false;
    const frames = tw.until(() => { sawPlaying ||= c.status('gesture') === 'playing'; return wave.status() !== 'running'; }, 1200);
    expect(wave.status()).toBe('success');
    expect(sawPlaying).toBe(true);
    expect(c.status('gesture')).toBe('done');
    expect(frames).toBeGreaterThan(30);
    expect(c.getParamTarget('wg')).toBeLessThan(0.01);
  });

  test('an unknown gesture clip fails and lowers wg', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const g = actor.start('Gesture', { name: 'no-such-clip' });
    expect(g.diagnostics).toEqual([]); // accepted by the body; the choreographer fails it
    tw.until(() => g.status() !== 'running', 120);
    expect(g.status()).toBe('failure');
    expect(g.reason()).toBe('failed');
    expect(body.character.coordinator.getParamTarget('wg')).toBeLessThan(0.01);
  });

  test('say lasts its duration, with no speech binding', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    expect(body.has('Say')).toBe(true);
    const t0 = tw.world.time;
    const say = actor.start('Say', { text: 'hello there', duration: 1.5 });
    tw.run(88); // 1.467 s
    expect(say.status()).toBe('running');
    tw.run(4);
    expect(say.status()).toBe('success');
    expect(body.speech()).toEqual([{ time: t0, text: 'hello there', duration: 1.5 }]);
    const short = actor.start('Say', { text: 'hi' }); // default by length: 1 s
    tw.run(58);
    expect(short.status()).toBe('running');
    tw.run(4);
    expect(short.status()).toBe('success');
  });

  test('face turns the root toward a point behind', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const face = actor.start('Face', { target: [3, 0, 0] }); // +X: heading pi/2
    tw.run(10);
    const h = body.character.root.heading;
    expect(h).toBeGreaterThan(0.1);
    expect(h).toBeLessThan(1.2);
    tw.until(() => face.status() !== 'running', 300);
    expect(face.status()).toBe('success');
    expect(body.character.root.heading).toBeCloseTo(Math.PI / 2, 1);
    tw.run(60);
    expect(body.character.root.heading).toBeCloseTo(Math.PI / 2, 1); // navigation keeps it
  });

  test('an unknown capability is refused with body/unknown-capability', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0] });
    const { body, actor } = tw.chars.a;
    const t = actor.start('Fly', { target: [0, 1, 0] });
    expect(t.status()).toBe('failure');
    expect(t.reason()).toBe('refused');
    expect(t.diagnostics.map((d) => d.code)).toEqual(['body/unknown-capability']);
    expect(body.stop('Fly').map((d) => d.code)).toEqual(['body/unknown-capability']);
    // A mistyped argument is refused by the runner and starts nothing.
    expect(body.start('ReachFor', { target: 'up' }).map((d) => d.code)).toEqual(['capability/bad-argument']);
    expect(body.state('ReachFor')).toBe('idle');
    expect(body.start('GoTo', { target: [1, 0] }).map((d) => d.code)).toEqual(['behavior/bad-argument']);
  });
});

describe('determinism', () => {
  /** A script over two characters; `variant` changes one target. Returns pose hashes every 30 frames. */
  async function play(variant: number): Promise<number[]> {
    const tw = await createTestWorld({ a: [0, 0, 0], b: [2, 0, 0] });
    const a = tw.chars.a.actor, b = tw.chars.b.actor;
    a.start('GoTo', { target: [1, 0, 3 + variant] });
    b.start('ReachFor', { target: [1.7, 1.15, 0.45] });
    b.start('GazeAt', { target: [0, 1.6, 2] });
    const hashes: number[] = [];
    tw.run(300, (f) => {
      if (f === 120) b.start('Gesture', { name: 'wave' });
      if (f === 150) b.running().find((t) => t.capability === 'ReachFor')?.terminate();
      if (f % 30 === 0) hashes.push(tw.world.poseHash());
    });
    return hashes;
  }

  test('the same script twice gives the same pose hashes; another gives others', async () => {
    const first = await play(0);
    const second = await play(0);
    expect(second).toEqual(first);
    const other = await play(1);
    expect(other[other.length - 1]).not.toBe(first[first.length - 1]);
  });
});
