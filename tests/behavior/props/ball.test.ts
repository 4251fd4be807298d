/**
 * The ball's stepping in detail, over the real test world (characters standing still): a
 * fast ball (40 m/s, two thirds of a metre a step) passing close to the capsule's edge is
 * still caught (the path between steps is sampled), the thrower is never hit, a snapshot
 * taken mid-flight and restored gives the same hit again, and bad throws are refused.
 */
import { describe, expect, it } from 'vitest';
import { createBallWorld, createPropWorld } from '../../../src/behavior/props/index.ts';
import { worldCast } from '../scheduler/world-fixture.ts';

const R = 0.25, r = 0.11;

describe('the thrown ball', () => {
  it('a fast ball grazing the capsule is caught within a step of entering it', async () => {
    const c = await worldCast({}, { ann: { at: [0, 0, 0] } });
    const balls = createBallWorld(c.tw.world);
    const from = [-4.25, 1.0, 0.3], v = [40, 0, 0]; // step ends at x = -0.25 and +0.42: both outside
    expect(balls.throwBall({ id: 'fast', from: [from[0], from[1], from[2]], velocity: [v[0], v[1], v[2]] })).toEqual([]);
    c.run(30, () => balls.step());
    expect(balls.hits).toHaveLength(1);
    const hit = balls.hits[0];
    // Entry time on the continuous path (the drop over 0.1 s keeps it well inside the capsule's height).
    const half = Math.sqrt((R + r) ** 2 - from[2] ** 2);
    const tEnter = (-half - from[0]) / v[0];
    const n = Math.ceil(tEnter * 60);
    expect([n, n + 1]).toContain(hit.step);
    const axis = Math.hypot(hit.point[0], hit.point[2]);
    expect(axis).toBeLessThanOrEqual(R + r + 1e-9);
    expect(axis).toBeGreaterThan(R + r - 0.12); // caught near the surface, not deep inside
  }, 60_000);

  it('never hits its thrower; a mid-flight snapshot restored gives the same hit', async () => {
    const c = await worldCast({}, { ann: { at: [0, 0, 0] }, bob: { at: [3, 0, 0] } });
    const balls = createBallWorld(c.tw.world);
    // Thrown from inside ann's capsule toward bob: ann is the thrower and is never hit.
    expect(balls.throwBall({ id: 'b', from: [0.1, 1.3, 0], velocity: [7, 1.5, 0], thrower: 'ann' })).toEqual([]);
    c.run(10, () => balls.step());
    const snap = balls.snapshot();
    c.run(40, () => balls.step());
    expect(balls.hits.map((h) => h.actor)).toEqual(['bob']);
    const first = structuredClone(balls.hits[0]);
    balls.restore(snap);
    expect(balls.hits).toHaveLength(0);
    expect(balls.ball('b')?.steps).toBe(10);
    let steps = 0;
    while (balls.ball('b')?.state === 'flying' && steps < 100) { balls.step(); steps++; }
    expect({ ...balls.hits[0], frame: 0 }).toEqual({ ...first, frame: 0 });
  }, 60_000);

  it('refuses bad throws and bad props with diagnostics', async () => {
    const c = await worldCast({}, { ann: { at: [0, 0, 0] } });
    const balls = createBallWorld(c.tw.world);
    expect(balls.throwBall({ id: 'x', from: [0, 1, 0], velocity: [99, 0, 0] })[0].code).toBe('behavior/bad-argument');
    expect(balls.throwBall({ id: 'x', from: [0, 1, 0], velocity: [1, 0, 0], thrower: 'eve' })[0].code).toBe('behavior/unknown-actor');
    const props = createPropWorld(c.tw.world);
    expect(props.add({ id: 'p', kind: 'phone', position: [0, Number.NaN, 0] })[0].code).toBe('behavior/schema');
    expect(props.add({ id: 'p', kind: 'phone', attachedTo: { actor: 'ann', joint: 'leftHand' } })).toEqual([]);
    expect(props.add({ id: 'p', kind: 'phone' })[0].code).toBe('behavior/schema');
    // Attached at add: placed at once, near ann's left hand (about a metre up, to her side).
    const p = props.prop('p')?.position as number[];
    expect(p[1]).toBeGreaterThan(0.5);
    const snap = props.snapshot();
    props.detach('p');
    props.restore(snap);
    expect(props.prop('p')?.attachedTo?.joint).toBe('leftHand');
  }, 60_000);
});
