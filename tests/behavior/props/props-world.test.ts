/**
 * Props and the thrown ball with REAL characters (the body tests' world: Rapier, built-in
 * clips, the default character type). A phone attached to ann's right hand follows the hand
 * (checked against three.js matrices, within 1 mm) through a wave, then is detached and
 * stays put while the hand moves on. A ball thrown at standing ann hits her capsule at the
 * step the closed-form ballistic path predicts; the hit is an impulse (the ragdoll reacts)
 * and a 'hit' message whose trigger starts a Flinch event for ann.
 */
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { createBallWorld, createPropWorld, deliverHits } from '../../../src/behavior/props/index.ts';
import type { WorldCharacter } from '../../../src/core/world/index.ts';
import { eventHistory, tree } from '../scheduler/fixtures.ts';
import { worldCast } from '../scheduler/world-fixture.ts';

/** The world position of `offset` in joint j's frame, by three.js matrices. */
function expected(c: WorldCharacter, j: number, offset: readonly number[]): Vector3 {
  const root = new Matrix4().compose(new Vector3(...c.root.position), new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), c.root.heading), new Vector3(1, 1, 1));
  const joint = new Matrix4().compose(new Vector3(c.worldT[3 * j], c.worldT[3 * j + 1], c.worldT[3 * j + 2]),
    new Quaternion(c.worldR[4 * j], c.worldR[4 * j + 1], c.worldR[4 * j + 2], c.worldR[4 * j + 3]), new Vector3(1, 1, 1));
  return new Vector3(...offset).applyMatrix4(root.multiply(joint));
}
const dist = (a: readonly number[], b: Vector3 | readonly number[]): number =>
  b instanceof Vector3 ? Math.hypot(a[0] - b.x, a[1] - b.y, a[2] - b.z) : Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

const LIB = {
  flinch: tree('flinch', { type: 'sequence', children: [{ type: 'wait', args: { duration: 0.3 } }, { type: 'gesture', args: { name: 'shrug', actor: '$actor' } }] },
    { actor: { type: 'actor' }, point: { type: 'point' }, impulse: { type: 'point' } }),
};

describe('props and the thrown ball', () => {
  it('a phone attached to a hand follows it over a gesture, then detaches and stays put', async () => {
    const c = await worldCast(LIB, { ann: { at: [0, 0, 0] } });
    const { world } = c.tw;
    const ann = world.character('ann') as WorldCharacter;
    c.tw.chars.ann.body.character.root.heading = 0.7;
    const props = createPropWorld(world, [{ id: 'phone', kind: 'phone', position: [1, 0.8, 1] }]);
    const offset = [0.02, 0.08, 0.03];
    expect(props.attach('phone', { actor: 'ann', joint: 'rightHand', offset })).toEqual([]);
    expect(props.attach('phone', { actor: 'ann', joint: 'nope' })[0].code).toBe('behavior/bad-argument');
    expect(props.attach('phone', { actor: 'eve', joint: 'rightHand' })[0].code).toBe('behavior/unknown-actor');
    const j = ann.skeleton.jointNames.indexOf('rightHand');
    expect(j).toBeGreaterThan(0);
    expect(c.tw.chars.ann.body.gesture('wave')).toEqual([]);
    let worst = 0;
    const seen: number[][] = [];
    c.run(90, () => {
      props.update();
      const p = (props.prop('phone') as { position: number[] }).position;
      worst = Math.max(worst, dist(p, expected(ann, j, offset)));
      seen.push([...p]);
    });
    expect(worst).toBeLessThan(0.001);
    // The hand really moved during the wave (the check above is not of a still point).
    let travel = 0;
    for (const p of seen) travel = Math.max(travel, dist(p, seen[0]));
    expect(travel).toBeGreaterThan(0.05);
    expect(props.prop('phone')?.attachedTo?.joint).toBe('rightHand');
    // Detach: the phone stays where it was while the hand moves on.
    expect(props.detach('phone')).toEqual([]);
    const left = [...(props.prop('phone') as { position: number[] }).position];
    expect(c.tw.chars.ann.body.gesture('shrug')).toEqual([]);
    let handMoved = 0;
    c.run(60, () => {
      props.update();
      expect(dist((props.prop('phone') as { position: number[] }).position, left)).toBe(0);
      handMoved = Math.max(handMoved, dist(left, expected(ann, j, offset)));
    });
    expect(handMoved).toBeGreaterThan(0.02);
    expect(props.detach('ghost')[0].code).toBe('behavior/unknown-object');
  }, 60_000);

  it('a ball thrown at a standing character hits at the predicted step: the ragdoll reacts and a Flinch event starts', async () => {
    const c = await worldCast(LIB, { ann: { at: [0, 0, 0] } });
    const { world } = c.tw;
    c.scheduler.addTrigger({ id: 'onHit', kind: 'message', name: 'hit', event: { id: 'flinch', tree: 'flinch', priority: 10 } });
    const balls = createBallWorld(world);
    const problems = deliverHits(balls, { scheduler: c.scheduler, bodies: { ann: c.tw.chars.ann.body } });
    c.run(20); // settle
    const from = [-4, 1.2, 0.1], v = [8, 2, 0];
    expect(balls.throwBall({ id: 'b1', from: [from[0], from[1], from[2]], velocity: [v[0], v[1], v[2]] })).toEqual([]);
    // Ballistic math: the first step n whose point lies within R + r of ann's capsule axis.
    const root = world.character('ann')?.root.position as Float64Array;
    const R = 0.25, r = 0.11, H = 1.75;
    let predicted = -1;
    for (let n = 1; n < 200 && predicted < 0; n++) {
      const t = n / 60, x = from[0] + v[0] * t, y = from[1] + v[1] * t - 0.5 * 9.81 * t * t, z = from[2] + v[2] * t;
      const ya = Math.min(Math.max(y, root[1] + R), root[1] + H - R);
      if (Math.hypot(x - root[0], y - ya, z - root[2]) <= R + r) predicted = n;
    }
    expect(predicted).toBeGreaterThan(10);
    const frame0 = world.frame;
    const coord = c.tw.chars.ann.body.character.coordinator;
    expect(coord.status('ragdoll')).toBe('idle');
    let reactingAt = -1;
    c.run(predicted + 10, (frame) => {
      balls.step();
      if (reactingAt < 0 && coord.status('ragdoll') === 'reacting') reactingAt = frame;
    });
    expect(balls.hits).toHaveLength(1);
    const hit = balls.hits[0];
    expect(hit.actor).toBe('ann');
    expect(hit.step).toBe(predicted);
    expect(hit.frame).toBe(frame0 + predicted);
    expect(balls.ball('b1')?.state).toBe('hit');
    const t = predicted / 60;
    expect(hit.impulse[0]).toBeCloseTo(0.45 * v[0], 9);
    // Contact lies on the path within the hit step: the vertical velocity is between the step's ends.
    expect(hit.impulse[1] / 0.45).toBeGreaterThanOrEqual(v[1] - 9.81 * t - 1e-9);
    expect(hit.impulse[1] / 0.45).toBeLessThanOrEqual(v[1] - 9.81 * (t - 1 / 60) + 1e-9);
    expect(hit.point[1]).toBeGreaterThan(0.8); // chest height, not the feet
    expect(problems).toEqual([]);
    // The physical reaction: the ragdoll takes the impulse within a couple of frames.
    expect(reactingAt).toBeGreaterThanOrEqual(frame0 + predicted);
    expect(reactingAt - (frame0 + predicted)).toBeLessThanOrEqual(3);
    // The message trigger started a Flinch event with ann and the hit's point.
    c.run(40);
    expect(c.scheduler.event('flinch#1')?.participants).toEqual(['ann']);
    const hist = eventHistory(c.scheduler.log, 'flinch#1').map((s) => s.split('@')[0]);
    expect(hist.slice(0, 3)).toEqual(['waiting', 'preempting', 'running']);
    c.until(() => c.scheduler.event('flinch#1')?.status === 'success', 600);
    expect(c.scheduler.event('flinch#1')?.status).toBe('success');
    expect(c.tw.chars.ann.actor.log.some((e) => e.capability === 'Gesture' && e.status === 'success')).toBe(true);
  }, 60_000);

  it('a ball that misses lands on the floor and raises nothing', async () => {
    const c = await worldCast(LIB, { ann: { at: [0, 0, 0] } });
    const balls = createBallWorld(c.tw.world);
    let heard = 0;
    balls.onHit(() => { heard++; });
    expect(balls.throwBall({ id: 'b', from: [-4, 1.2, 3], velocity: [8, 2, 0] })).toEqual([]);
    c.run(120, () => balls.step());
    expect(heard).toBe(0);
    const b = balls.ball('b');
    expect(b?.state).toBe('landed');
    expect(b?.position[1]).toBeCloseTo(0.11, 9);
    expect(balls.throwBall({ id: 'b', from: [0, 1, 0], velocity: [1, 0, 0] })[0].code).toBe('behavior/bad-argument');
  }, 60_000);
});
