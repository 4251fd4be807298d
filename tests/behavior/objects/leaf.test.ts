/**
 * The tree-leaf entry point and the plain-data side: startAffordanceTask maps resolved
 * arguments onto useAffordance (and refuses bad ones), snapshot() is plain data that two
 * identical runs reproduce, terminating a sit while sitting down stands the actor up and
 * frees the seat, a door with slots bounds its users, and a failed hand-over step fails the
 * hand-over without changing the holder.
 */
import { describe, expect, test } from 'vitest';
import { createActor, createScriptedBody, type Actor, type BodyScriptInput } from '../../../src/behavior/body/index.ts';
import { chair, createObjectWorld, door, handOver, phone, startAffordanceTask, theatreRow, type ObjectWorld } from '../../../src/behavior/objects/index.ts';

const scripted = (id: string, over: BodyScriptInput['capabilities'] = {}): Actor =>
  createActor(createScriptedBody({ characterId: id, capabilities: { GoTo: { ticks: 4 }, Face: { ticks: 2 }, SitDown: { ticks: 5 }, StandUp: { ticks: 3 }, Gesture: { ticks: 4 }, ...over } }));
function run(actors: readonly Actor[], objects: ObjectWorld, n: number): void {
  for (let i = 0; i < n; i++) { for (const a of actors) a.tick({ time: 0 }); objects.tick({ time: 0 }); }
}

describe('leaf entry and snapshots', () => {
  test('startAffordanceTask: object id or kind, the rest as $args; bad arguments refused', () => {
    const objects = createObjectWorld([chair('c1'), chair('c2')]);
    const a = scripted('a'), b = scripted('b');
    const h1 = startAffordanceTask(objects, a, { object: 'c2', affordance: 'sit' });
    expect(h1.objectId).toBe('c2');
    const h2 = startAffordanceTask(objects, b, { kind: 'chair', affordance: 'sit' });
    expect(h2.objectId).toBe('c1');
    const bad = startAffordanceTask(objects, b, { object: 3, affordance: 'sit' });
    expect(bad.reason()).toBe('refused');
    expect(bad.diagnostics.map((d) => d.code)).toEqual(['behavior/bad-argument']);
    expect(startAffordanceTask(objects, b, { object: 'c1' }).diagnostics.map((d) => d.path)).toEqual([['args', 'affordance']]);
    run([a, b], objects, 20);
    expect([h1.status(), h2.status()]).toEqual(['success', 'success']);
  });

  test('snapshot is plain data, the same for two identical runs', () => {
    const once = (): unknown => {
      const objects = createObjectWorld([theatreRow('r', 5), door('d'), phone('p', 'x')]);
      const actors = Array.from({ length: 4 }, (_, i) => scripted(`p${i}`, { GoTo: { ticks: 2 + i } }));
      actors.forEach((a, i) => objects.useAffordance(a, 'r', 'sit', { from: [i - 2, 0, 2] }));
      objects.useAffordance(actors[0], 'd', 'open');
      run(actors, objects, 15);
      return objects.snapshot();
    };
    const s = once();
    expect(JSON.parse(JSON.stringify(s))).toEqual(s);
    expect(once()).toEqual(s);
    expect((s as Record<string, { seats: unknown[] }>).r.seats.filter((x) => x !== null)).toHaveLength(4);
    expect((s as Record<string, { state: unknown }>).d.state).toEqual({ open: true });
    const objects = createObjectWorld([door('d'), chair('c'), theatreRow('r', 3)]);
    expect([objects.free('d'), objects.free('c'), objects.free('r')]).toEqual([Infinity, 1, 3]);
  });

  test('terminating while sitting down stands up, then frees the seat', () => {
    const objects = createObjectWorld([chair('c')]);
    const a = scripted('a', { SitDown: { ticks: 20 } });
    const sit = objects.useAffordance(a, 'c', 'sit');
    run([a], objects, 10);
    expect(sit.current()).toBe('sit');
    sit.terminate();
    run([a], objects, 1);
    expect(sit.status()).toBe('running');
    run([a], objects, 10);
    expect(sit.reason()).toBe('terminated');
    expect(a.body.isSitting()).toBe(false);
    expect(objects.occupants('c')).toEqual([null]);
  });

  test('slots bound the users of an object with a capacity', () => {
    const gate = { id: 'g', kind: 'gate', capacity: 2, affordances: { use: { start: 'go', reserve: 'slot', states: { go: { do: 'GoTo', args: { target: '$object.position' }, onSuccess: 'ok' }, ok: { end: 'success' }, failed: { end: 'failure' } } } } };
    const objects = createObjectWorld([gate]);
    expect(objects.diagnostics).toEqual([]);
    const actors = ['a', 'b', 'c'].map((id) => scripted(id));
    const hs = actors.map((a) => objects.useAffordance(a, 'g', 'use'));
    expect(hs.map((h) => h.status())).toEqual(['running', 'running', 'failure']);
    expect(objects.free('g')).toBe(0);
    run(actors, objects, 10);
    expect(objects.free('g')).toBe(2);
    expect(objects.useAffordance(actors[2], 'g', 'use').status()).toBe('running');
  });

  test('a failed take fails the hand-over; the holder stays', () => {
    const objects = createObjectWorld([phone('p', 'a')]);
    const a = scripted('a', { Gesture: { ticks: 8 } }), b = scripted('b', { Gesture: { ticks: 2, outcome: 'failure' } });
    const h = handOver(objects, 'p', a, b);
    for (let i = 0; i < 30 && h.status() === 'running'; i++) run([a, b], objects, 1);
    expect(h.reason()).toBe('failed');
    expect(objects.holder('p')).toBe('a');
    expect(a.body.state('Gesture')).toBe('idle');
  });
});
