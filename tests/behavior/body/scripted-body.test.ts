/**
 * The scripted Body (the behavior layer's test double) and the Actor over it: tasks finish
 * after their tick counts with their outcomes, termination waits for the stop ticks, calls
 * are recorded, sitting and navigating exclude each other, unknown capabilities are refused,
 * and a replaced task ends with its reason.
 */
import { describe, expect, test } from 'vitest';
import { createActor, createScriptedBody, sayDuration } from '../../../src/behavior/body/index.ts';

describe('createScriptedBody', () => {
  test('a capability reports after its tick count with its outcome', () => {
    const body = createScriptedBody({ capabilities: { ReachFor: { ticks: 3 }, Gesture: { ticks: 2, outcome: 'failure' } } });
    expect(body.reachFor([0, 1, 0])).toEqual([]);
    expect(body.gesture('wave')).toEqual([]);
    const states: string[] = [];
    for (let i = 0; i < 4; i++) { body.update(); states.push(`${body.state('ReachFor')}/${body.state('Gesture')}`); }
    expect(states).toEqual(['running/running', 'running/failure', 'success/failure', 'success/failure']);
    expect(body.ticks).toBe(4);
    expect(body.calls.map((c) => `${c.tick}:${c.kind}:${c.capability}`)).toEqual(['0:start:ReachFor', '0:start:Gesture']);
    expect(body.calls[0].args).toEqual({ target: [0, 1, 0] });
  });

  test('sitting and navigating exclude each other; unknown capabilities are refused', () => {
    const body = createScriptedBody({ capabilities: { GoTo: { ticks: 5 }, SitDown: { ticks: 2 }, StandUp: { ticks: 2 } } });
    expect(body.goTo([1, 0, 1])).toEqual([]);
    body.update();
    expect(body.isNavigating()).toBe(true);
    expect(body.sitDown([0, 0.45, 0]).map((d) => d.code)).toEqual(['body/conflict']);
    for (let i = 0; i < 5; i++) body.update();
    expect(body.state('GoTo')).toBe('success');
    expect(body.sitDown([0, 0.45, 0])).toEqual([]);
    expect(body.goTo([2, 0, 2]).map((d) => d.code)).toEqual(['body/conflict']);
    expect(body.standUp()).toEqual([]);
    body.update(); body.update();
    expect(body.isSitting()).toBe(false);
    expect(body.goTo([2, 0, 2])).toEqual([]);
    expect(body.reachFor([0, 1, 0]).map((d) => d.code)).toEqual(['body/unknown-capability']);
    expect(body.calls.filter((c) => c.refused.length > 0).map((c) => `${c.capability}:${c.refused.join()}`))
      .toEqual(['SitDown:body/conflict', 'GoTo:body/conflict', 'ReachFor:body/unknown-capability']);
  });

  test('say lasts its duration in updates at the script rate', () => {
    const body = createScriptedBody({ rate: 30 });
    body.say('hello', 0.5);
    for (let i = 0; i < 14; i++) body.update();
    expect(body.state('Say')).toBe('running');
    body.update();
    expect(body.state('Say')).toBe('success');
    expect(body.speech()).toEqual([{ time: 0, text: 'hello', duration: 0.5 }]);
    expect(sayDuration('hi')).toBe(1);
    expect(sayDuration('x'.repeat(500))).toBe(10);
  });
});

describe('createActor over the scripted body', () => {
  test('tasks succeed and fail as scripted; the log records each change', () => {
    const actor = createActor(createScriptedBody({ capabilities: { Gesture: { ticks: 4 }, ReachFor: { ticks: 2, outcome: 'failure' } } }));
    const wave = actor.start('Gesture', { name: 'wave' });
    const reach = actor.start('ReachFor', { target: [0, 1, 0] });
    for (let t = 1; t <= 5; t++) actor.tick({ time: t / 30 });
    expect(wave.status()).toBe('success');
    expect(wave.reason()).toBe('done');
    expect(reach.status()).toBe('failure');
    expect(reach.reason()).toBe('failed');
    expect(actor.log.map((e) => `${Math.round(e.time * 30)}:${e.capability}:${e.status}`)).toEqual([
      '0:Gesture:running', '0:ReachFor:running', '2:ReachFor:failure', '4:Gesture:success',
    ]);
    // A failed task stops its capability.
    expect((actor.body as ReturnType<typeof createScriptedBody>).calls.at(-1)).toMatchObject({ kind: 'stop', capability: 'ReachFor', tick: 2 });
  });

  test('termination waits for the stop ticks, then reports terminated', () => {
    const actor = createActor(createScriptedBody({ capabilities: { ReachFor: { ticks: 100, stopTicks: 5 } } }));
    const reach = actor.start('ReachFor', { target: [0, 1, 0] });
    actor.tick({ time: 1 / 30 });
    reach.terminate();
    const seen: string[] = [];
    for (let t = 2; t <= 8; t++) { actor.tick({ time: t / 30 }); seen.push(reach.status()); }
    expect(seen).toEqual(['running', 'running', 'running', 'running', 'failure', 'failure', 'failure']);
    expect(reach.reason()).toBe('terminated');
    expect(actor.running()).toEqual([]);
  });

  test('refusals and replacements end at once with their reasons', () => {
    const actor = createActor(createScriptedBody({ capabilities: { Gesture: { ticks: 10 } } }));
    const fly = actor.start('Fly');
    expect(fly.status()).toBe('failure');
    expect(fly.reason()).toBe('refused');
    const first = actor.start('Gesture', { name: 'wave' });
    const second = actor.start('Gesture', { name: 'nod' });
    expect(first.reason()).toBe('replaced');
    expect(second.status()).toBe('running');
    expect(actor.running()).toEqual([second]);
  });
});
