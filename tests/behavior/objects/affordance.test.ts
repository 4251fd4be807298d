/**
 * Affordances with scripted bodies: the chair's sit runs approach -> align -> sit -> report
 * (the Body calls in order, with the seat geometry); thirty actors fill a theatre of 3 rows
 * of 10 without taking a seat twice; a failing approach and a termination free the
 * reservation; standing up frees a held seat; the door waits until open; the phone changes
 * holder at the end of the giver's gesture.
 */
import { describe, expect, test } from 'vitest';
import { createActor, createScriptedBody, type Actor, type BodyScriptInput } from '../../../src/behavior/body/index.ts';
import { chair, createObjectWorld, door, handOver, phone, theatreRow, type ObjectWorld } from '../../../src/behavior/objects/index.ts';

const caps = (over: BodyScriptInput['capabilities'] = {}): BodyScriptInput['capabilities'] => ({
  GoTo: { ticks: 5 }, Face: { ticks: 2 }, SitDown: { ticks: 4 }, StandUp: { ticks: 3 }, Gesture: { ticks: 6 }, ...over,
});
const scripted = (id: string, over: BodyScriptInput['capabilities'] = {}): Actor => createActor(createScriptedBody({ characterId: id, capabilities: caps(over) }));

/** Ticks actors then objects, n times. */
function run(actors: readonly Actor[], objects: ObjectWorld, n: number): void {
  for (let i = 0; i < n; i++) {
    for (const a of actors) a.tick({ time: 0 });
    objects.tick({ time: 0 });
  }
}

describe('chair sit (Figure 8)', () => {
  test('approach -> align -> sit -> report, the Body calls in order with the seat geometry', () => {
    const objects = createObjectWorld([chair('c', { position: [2, 0, 3], heading: Math.PI / 2, seatBack: 0.4 })]);
    expect(objects.diagnostics).toEqual([]);
    const a = scripted('a');
    const sit = objects.useAffordance(a, 'c', 'sit');
    expect(sit.status()).toBe('running');
    expect(objects.occupants('c')).toEqual(['a']);
    run([a], objects, 30);
    expect(sit.status()).toBe('success');
    expect(sit.trace).toEqual(['approach', 'align', 'sit', 'report']);
    const body = a.body as ReturnType<typeof createScriptedBody>;
    expect(body.calls.map((c) => c.capability)).toEqual(['GoTo', 'Face', 'SitDown']);
    const [go, face, sd] = body.calls.map((c) => c.args as Record<string, number[]>);
    // heading pi/2 faces +X: the approach spot is 0.4 m in +X of the seat, on the floor
    expect(go.target[0]).toBeCloseTo(2.4, 9); expect(go.target[1]).toBeCloseTo(0, 9); expect(go.target[2]).toBeCloseTo(3, 9);
    expect(face.target[0]).toBeCloseTo(22.4, 9); expect(face.target[2]).toBeCloseTo(3, 9);
    expect(sd.seat).toEqual([2, 0.45, 3]);
    // strictly in sequence: each call comes after the previous one finished
    expect(body.calls[1].tick).toBeGreaterThanOrEqual(body.calls[0].tick + 5);
    expect(body.calls[2].tick).toBeGreaterThanOrEqual(body.calls[1].tick + 2);
    // the seat holds while seated, and is freed once the actor has stood up
    expect(objects.free('c')).toBe(0);
    const up = objects.useAffordance(a, 'c', 'standUp');
    run([a], objects, 10);
    expect(up.status()).toBe('success');
    expect(objects.occupants('c')).toEqual([null]);
  });

  test('a second actor finds the chair taken: a plain failure, no seat taken twice', () => {
    const objects = createObjectWorld([chair('c')]);
    const a = scripted('a'), b = scripted('b');
    objects.useAffordance(a, 'c', 'sit');
    const second = objects.useAffordance(b, 'c', 'sit');
    expect(second.status()).toBe('failure');
    expect(second.reason()).toBe('failed');
    expect(objects.occupants('c')).toEqual(['a']);
  });

  test('a failing approach frees its reservation', () => {
    const objects = createObjectWorld([chair('c')]);
    const a = scripted('a', { GoTo: { ticks: 3, outcome: 'failure' } });
    const sit = objects.useAffordance(a, 'c', 'sit');
    run([a], objects, 2);
    expect(objects.occupants('c')).toEqual(['a']);
    run([a], objects, 5);
    expect(sit.status()).toBe('failure');
    expect(sit.reason()).toBe('failed');
    expect(sit.trace).toEqual(['approach', 'failed']);
    expect(objects.occupants('c')).toEqual([null]);
    expect(objects.useAffordance(scripted('b'), 'c', 'sit').status()).toBe('running');
  });

  test('termination frees the seat once the running step has come to rest', () => {
    const objects = createObjectWorld([chair('c')]);
    const a = scripted('a', { GoTo: { ticks: 50, stopTicks: 3 } });
    const sit = objects.useAffordance(a, 'c', 'sit');
    run([a], objects, 4);
    sit.terminate();
    expect(sit.terminating()).toBe(true);
    run([a], objects, 1);
    expect(sit.status()).toBe('running'); // the walk is still stopping
    expect(objects.occupants('c')).toEqual(['a']);
    run([a], objects, 6);
    expect(sit.reason()).toBe('terminated');
    expect(objects.occupants('c')).toEqual([null]);
    expect(a.body.state('GoTo')).toBe('idle');
  });
});

describe('theatre: 3 rows of 10', () => {
  test('thirty actors each get a seat of their own; the thirty-first finds none', () => {
    const rows = [0, 1, 2].map((r) => theatreRow(`row${r}`, 10, 0.6, { position: [0, 0, -r * 1.2] }));
    const objects = createObjectWorld(rows);
    expect(objects.diagnostics).toEqual([]);
    const actors = Array.from({ length: 30 }, (_, i) => scripted(`p${i}`, { GoTo: { ticks: 3 + (i % 7) } }));
    // each asks for the free seat nearest to where it comes from (a spread of points in front)
    const handles = actors.map((a, i) => objects.useAffordance(a, { kind: 'theatre-row' }, 'sit', { from: [((i * 7) % 11) - 5, 0, 3] }));
    expect(handles.every((h) => h.status() === 'running')).toBe(true);
    const extra = objects.useAffordance(scripted('late'), { kind: 'theatre-row' }, 'sit');
    expect(extra.status()).toBe('failure');
    run(actors, objects, 40);
    expect(handles.every((h) => h.status() === 'success')).toBe(true);
    const taken = ['row0', 'row1', 'row2'].flatMap((r) => objects.occupants(r));
    expect(taken.filter((x) => x !== null)).toHaveLength(30);
    expect(new Set(taken).size).toBe(30);
    // every SitDown went to a different seat point
    const points = actors.map((a) => JSON.stringify((a.body as ReturnType<typeof createScriptedBody>).calls.find((c) => c.capability === 'SitDown')?.args.seat));
    expect(new Set(points).size).toBe(30);
  });
});

describe('door and phone', () => {
  test('passThrough waits at the front until the door opens, then walks to the back', () => {
    const objects = createObjectWorld([door('d', { position: [0, 0, 5] })]);
    expect(objects.diagnostics).toEqual([]);
    const a = scripted('a');
    const pass = objects.useAffordance(a, 'd', 'passThrough');
    run([a], objects, 30);
    expect(pass.current()).toBe('wait');
    expect(objects.useAffordance(a, 'd', 'open').status()).toBe('success');
    expect(objects.state('d')).toEqual({ open: true });
    run([a], objects, 10);
    expect(pass.status()).toBe('success');
    const goes = (a.body as ReturnType<typeof createScriptedBody>).calls.map((c) => (c.args as { target: number[] }).target);
    expect(goes).toEqual([[0, 0, 4.2], [0, 0, 5.8]]);
  });

  test('a hand-over changes the holder at the end of the giver gesture', () => {
    const objects = createObjectWorld([phone('ph', 'a')]);
    expect(objects.diagnostics).toEqual([]);
    const a = scripted('a', { Gesture: { ticks: 6 } }), b = scripted('b', { Gesture: { ticks: 10 } });
    const h = handOver(objects, 'ph', a, b, { giverAt: [0, 0, 0], receiverAt: [0, 0, 1] });
    expect(h.diagnostics).toEqual([]);
    let changedWhileTaking = false;
    for (let i = 0; i < 40 && h.status() === 'running'; i++) {
      run([a, b], objects, 1);
      if (objects.holder('ph') === 'b' && b.body.state('Gesture') === 'running') changedWhileTaking = true;
    }
    expect(h.status()).toBe('success');
    expect(h.trace).toEqual(['approach', 'align', 'exchange']);
    expect(objects.holder('ph')).toBe('b');
    expect(changedWhileTaking).toBe(true);
    // b holds it now: a cannot hand it over again
    expect(handOver(objects, 'ph', a, b).diagnostics.map((d) => d.code)).toEqual(['behavior/bad-argument']);
  });
});
