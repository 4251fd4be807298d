/**
 * Triggers and bindings with scripted bodies: a time trigger, a region (x/z box) entry that
 * binds the entering actor, a proximity trigger that binds both, a message trigger whose
 * data become args, query bindings (the N nearest idle actors with a tag), and determinism:
 * the same seed gives the same log, another seed a different one (a weighted random node).
 */
import { describe, expect, it } from 'vitest';
import { cast, eventHistory } from './fixtures.ts';
import { LIB } from './library.ts';

const hold = { id: 'hold', tree: 'hold' };

describe('triggers', () => {
  it('a time trigger starts its event at that time, once', () => {
    const c = cast(LIB, { a: { at: [0, 0, 0], personal: 'fidget' } });
    c.scheduler.addTrigger({ id: 't', kind: 'time', at: 1, event: { ...hold, args: { a: 'a', d: 0.2 } } });
    c.run(29);
    expect(c.scheduler.event('hold#1')).toBeUndefined();
    c.run(60);
    expect(eventHistory(c.scheduler.log, 'hold#1')[0]).toBe('waiting@30');
    expect(c.scheduler.event('hold#1')?.status).toBe('success');
    expect(c.scheduler.event('hold#2')).toBeUndefined();
  });

  it('a region trigger fires when a tagged actor enters the box and binds it', () => {
    const c = cast(LIB, { a: { at: [0, 0, 0], tags: ['guest'] }, b: { at: [5, 0, 0] } });
    c.scheduler.addTrigger({ id: 'door', kind: 'region', min: [3, -1], max: [6, 1], tag: 'guest', bindEntering: 'a', repeat: true, event: { ...hold, args: { d: 0.1 } } });
    c.run(5);
    expect(c.scheduler.event('hold#1')).toBeUndefined(); // b is inside but untagged
    c.pos.a[0] = 4;
    c.run(1);
    expect(c.scheduler.event('hold#1')?.participants).toEqual(['a']);
    c.run(10);
    expect(c.scheduler.event('hold#2')).toBeUndefined(); // still inside: no new entry
    c.pos.a[0] = 0; c.run(1); c.pos.a[0] = 4; c.run(1);
    expect(c.scheduler.event('hold#2')?.participants).toEqual(['a']);
  });

  it('a proximity trigger fires when two actors come within the distance and binds both', () => {
    const c = cast(LIB, { a: { at: [0, 0, 0] }, b: { at: [5, 0, 0] } });
    c.scheduler.addTrigger({ id: 'meet', kind: 'proximity', a: 'a', b: 'b', distance: 1.5, bindA: 'a', bindB: 'b', event: { id: 'greet', tree: 'pair' } });
    for (let x = 5; x > 1.6; x -= 0.5) { c.pos.b[0] = x; c.run(1); }
    expect(c.scheduler.event('greet#1')).toBeUndefined();
    c.pos.b[0] = 1.4;
    c.run(1);
    expect(c.scheduler.event('greet#1')?.participants).toEqual(['a', 'b']);
  });

  it('a message trigger fires on scheduler.message with the data as args', () => {
    const c = cast(LIB, { a: { at: [0, 0, 0] }, b: { at: [1, 0, 0] } });
    c.scheduler.addTrigger({ id: 'm', kind: 'message', name: 'wave', event: { id: 'greet', tree: 'pair' } });
    c.run(3);
    c.scheduler.message('other', { a: 'a', b: 'b' });
    c.run(1);
    expect(c.scheduler.event('greet#1')).toBeUndefined();
    c.scheduler.message('wave', { a: 'b', b: 'a' });
    c.run(1);
    expect(c.scheduler.event('greet#1')?.participants).toEqual(['b', 'a']);
    c.until(() => c.scheduler.event('greet#1')?.status === 'success', 100);
    expect(c.bodies.b.calls.find((x) => x.capability === 'Gesture')?.args).toEqual({ name: 'wave' });
  });
});

describe('bindings', () => {
  it('a query binds the N nearest idle actors with the tag, nearest first', () => {
    const c = cast(LIB, {
      g1: { at: [5, 0, 0], tags: ['guard'] }, g2: { at: [1, 0, 0], tags: ['guard'] }, g3: { at: [2, 0, 0], tags: ['guard'] },
      g4: { at: [3, 0, 0], tags: ['guard'] }, v: { at: [0.5, 0, 0], tags: ['visitor'] },
    });
    c.scheduler.startEvent({ id: 'busy', tree: 'hold', args: { a: 'g2', d: 5 } });
    c.run(2);
    const id = c.scheduler.startEvent({ id: 'patrol', tree: 'pair', bindings: [{ params: ['a', 'b'], tag: 'guard', near: [0, 0, 0] }] });
    expect(c.scheduler.event(id)?.participants).toEqual(['g3', 'g4']);
    const near = c.scheduler.startEvent({ id: 'escort', tree: 'pair', bindings: [{ param: 'a', actor: 'v' }, { params: ['b'], tag: 'guard', near: 'v', idleOnly: false }] });
    expect(c.scheduler.event(near)?.participants).toEqual(['v', 'g2']);
    c.run(2); // patrol now holds g3 and g4, busy g2: only g1 is idle
    const none = c.scheduler.startEvent({ id: 'army', tree: 'trio', bindings: [{ params: ['a', 'b', 'c'], tag: 'guard', near: [0, 0, 0] }] });
    expect(c.scheduler.event(none)).toMatchObject({ status: 'failure', reason: 'unbound' });
  });
});

describe('determinism', () => {
  const run = (seed: number) => {
    const c = cast(LIB, { a: { at: [0, 0, 0], personal: 'moody' }, b: { at: [1, 0, 0], personal: 'moody' } }, { seed });
    c.scheduler.addTrigger({ id: 't', kind: 'time', at: 2, event: { id: 'greet', tree: 'pair', args: { a: 'a', b: 'b' } } });
    c.run(200);
    return { log: JSON.stringify(c.scheduler.log), gestures: c.bodies.a.calls.filter((x) => x.kind === 'start').map((x) => x.args.name).join() };
  };
  it('the same seed gives an identical log; another seed a different one', () => {
    const one = run(11);
    expect(run(11)).toEqual(one);
    const other = run(12);
    expect(other.gestures).not.toBe(one.gestures);
    expect(other.log).not.toBe(one.log);
    expect(one.log).toContain('"event":"greet#1","status":"success"');
  });
});
