/**
 * The event protocol with scripted bodies: a lower-priority tree is terminated (a reach fades
 * over several ticks, visible in the log) before the event runs; a higher-priority holder
 * keeps its actor (the event waits, then fails after maxWait, or fails at once); an event of
 * the same priority never preempts; a higher event preempts a running lower one, whose other
 * participant goes back to its personal tree; personal trees restart after the event; a
 * removed participant fails the event and releases the others.
 */
import { describe, expect, it } from 'vitest';
import { cast, eventHistory, nodeHistory, processHistory } from './fixtures.ts';
import { LIB } from './library.ts';

const done = (c: ReturnType<typeof cast>, id: string) => () => ['success', 'failure'].includes(c.scheduler.event(id)?.status ?? '');

describe('event protocol', () => {
  it('preempts personal trees: the reach fades out over several ticks before the event runs, then trees restart', () => {
    const c = cast(LIB, { a: { at: [0, 0, 0], personal: 'reacher' }, b: { at: [1, 0, 0], personal: 'fidget' } });
    c.run(10);
    const id = c.scheduler.startEvent({ id: 'greet', tree: 'pair', args: { a: 'a', b: 'b' } });
    c.until(done(c, id));
    c.run(3);
    const log = c.scheduler.log;
    expect(nodeHistory(log, 'a/reacher').slice(0, 3)).toEqual(['running@0', 'halting@10', 'halted@16']);
    expect(c.bodies.a.calls.filter((x) => x.capability === 'ReachFor').map((x) => `${x.kind}@${x.tick}`)).toEqual(['start@1', 'stop@11', 'start@39']);
    expect(processHistory(log, 'a')).toEqual(['idle@0', 'running@0', 'terminating@10', 'idle@16', 'inEvent@17', 'idle@37', 'running@38']);
    const snap = c.scheduler.snapshot();
    expect(JSON.parse(JSON.stringify(snap))).toEqual(snap);
    expect(snap.processes.map((p) => [p.actor, p.state, p.tree, p.personalRuns])).toEqual([['a', 'running', 'a/reacher', 2], ['b', 'running', 'b/fidget', 2]]);
    expect(snap.events).toMatchObject([{ id, status: 'success', participants: ['a', 'b'], runner: null }]);
    expect(eventHistory(log, id)).toEqual(['waiting@9', 'preempting@10', 'running@17', 'success@37']);
    // The personal trees restart (fresh runners) once the event has ended.
    expect(nodeHistory(log, 'a/reacher').at(-1)).toBe('running@38');
    expect(nodeHistory(log, 'b/fidget').at(-1)).toBe('running@38');
  });

  it('a higher-priority holder keeps its actor: the event waits maxWait, then fails; the other actor is untouched', () => {
    const c = cast(LIB, { a: { at: [0, 0, 0], personal: 'fidget' }, b: { at: [1, 0, 0], personal: 'fidget' }, x: { at: [2, 0, 0], personal: 'fidget' } });
    c.run(2);
    const high = c.scheduler.startEvent({ id: 'high', tree: 'hold', priority: 5, args: { a: 'a', d: 10 } });
    c.run(5);
    expect(c.scheduler.processState('a')).toBe('inEvent');
    const low = c.scheduler.startEvent({ id: 'low', tree: 'pair', priority: 2, maxWait: 1, args: { a: 'a', b: 'b' } });
    c.until(done(c, low));
    expect(eventHistory(c.scheduler.log, low)).toEqual(['waiting@6', 'failure:timeout@37']);
    expect(processHistory(c.scheduler.log, 'b')).toEqual(['idle@0', 'running@0']);
    expect(c.scheduler.event(high)?.status).toBe('running');
    const eager = c.scheduler.startEvent({ id: 'eager', tree: 'pair', priority: 2, onBusy: 'fail', args: { a: 'a', b: 'x' } });
    c.run(1);
    expect(eventHistory(c.scheduler.log, eager)).toEqual(['waiting@37', 'failure:busy@38']);
  });

  it('never preempts an event of the same priority: waits and runs when it ends, or fails after maxWait', () => {
    const c = cast(LIB, { a: { at: [0, 0, 0], personal: 'fidget' }, b: { at: [1, 0, 0], personal: 'fidget' } });
    c.run(1);
    const first = c.scheduler.startEvent({ id: 'first', tree: 'hold', priority: 3, args: { a: 'a', d: 1 } });
    const patient = c.scheduler.startEvent({ id: 'patient', tree: 'pair', priority: 3, maxWait: 2, args: { a: 'a', b: 'b' } });
    const hasty = c.scheduler.startEvent({ id: 'hasty', tree: 'hold', priority: 3, maxWait: 0.5, args: { a: 'a' } });
    c.until(done(c, patient));
    expect(c.scheduler.event(first)?.status).toBe('success');
    expect(c.scheduler.event(patient)?.status).toBe('success');
    const firstEnd = eventHistory(c.scheduler.log, first).at(-1) as string;
    const patientRun = eventHistory(c.scheduler.log, patient).find((s) => s.startsWith('preempting')) as string;
    expect(Number(patientRun.split('@')[1])).toBeGreaterThanOrEqual(Number(firstEnd.split('@')[1]));
    expect(eventHistory(c.scheduler.log, hasty)).toEqual(['waiting@0', 'failure:timeout@16']);
  });

  it('a higher event preempts a running lower one: its tree halts, it fails preempted, and its other actor is released', () => {
    const c = cast(LIB, { a: { at: [0, 0, 0], personal: 'fidget' }, b: { at: [1, 0, 0], personal: 'fidget' } });
    c.run(1);
    const low = c.scheduler.startEvent({ id: 'low', tree: 'reachPair', priority: 1, args: { a: 'a', b: 'b' } });
    c.run(20);
    expect(c.scheduler.event(low)?.status).toBe('running');
    const high = c.scheduler.startEvent({ id: 'high', tree: 'hold', priority: 4, args: { a: 'a', d: 0.5 } });
    c.until(done(c, high));
    c.run(2);
    const lowRoot = nodeHistory(c.scheduler.log, low);
    const halting = Number((lowRoot.find((s) => s.startsWith('halting')) as string).split('@')[1]);
    const halted = Number((lowRoot.find((s) => s.startsWith('halted')) as string).split('@')[1]);
    expect(halted - halting).toBeGreaterThanOrEqual(6); // the reach fades out
    expect(eventHistory(c.scheduler.log, low).at(-1)).toBe(`failure:preempted@${halted}`);
    const highRun = Number((eventHistory(c.scheduler.log, high).find((s) => s.startsWith('running')) as string).split('@')[1]);
    expect(highRun).toBeGreaterThan(halted);
    expect(processHistory(c.scheduler.log, 'b').slice(-2)).toEqual([`idle@${halted}`, `running@${halted + 1}`]);
    expect(c.scheduler.processState('a')).toBe('running');
  });

  it('removing a participant fails the event and releases the others to their personal trees', () => {
    const c = cast(LIB, { a: { at: [0, 0, 0], personal: 'fidget' }, b: { at: [1, 0, 0], personal: 'fidget' }, z: { at: [2, 0, 0], personal: 'reacher' } });
    c.run(1);
    const ev = c.scheduler.startEvent({ id: 'trio', tree: 'trio', args: { a: 'a', b: 'b', c: 'z' } });
    c.run(30);
    expect(c.scheduler.event(ev)?.status).toBe('running');
    c.scheduler.removeActor('z');
    c.run(3);
    expect(c.scheduler.event(ev)).toMatchObject({ status: 'failure', reason: 'removed' });
    expect(c.scheduler.processState('a')).toBe('running');
    expect(c.scheduler.processState('b')).toBe('running');
    expect(c.scheduler.processState('z')).toBeUndefined();
    expect(processHistory(c.scheduler.log, 'z').at(-1)).toBe('removed@30');
    // An event that names a removed actor fails at once.
    const late = c.scheduler.startEvent({ id: 'late', tree: 'pair', args: { a: 'a', b: 'z' } });
    expect(c.scheduler.event(late)).toMatchObject({ status: 'failure', reason: 'unbound' });
    expect(c.scheduler.diagnostics.map((d) => d.code)).toContain('behavior/unknown-actor');
  });

  it('setPersonal terminates the running personal tree (the reach fades) and starts the new one', () => {
    const c = cast(LIB, { a: { at: [0, 0, 0], personal: 'reacher' } });
    c.run(5);
    c.scheduler.setPersonal('a', { tree: 'fidget' });
    c.run(10);
    expect(nodeHistory(c.scheduler.log, 'a/reacher')).toEqual(['running@0', 'halting@5', 'halted@11']);
    expect(nodeHistory(c.scheduler.log, 'a/fidget')[0]).toBe('running@12');
    expect(processHistory(c.scheduler.log, 'a')).toEqual(['idle@0', 'running@0', 'terminating@5', 'idle@11', 'running@12']);
  });
});
