/**
 * The scheduler with REAL characters (the body tests' world: Rapier, built-in clips, the
 * default character type, the simple navigator). Two actors wander (a personal tree: goTo
 * random points in a loop); a time trigger starts the Figure 7 conversation: they meet,
 * face each other, alternate gestures for the loop's count, the event succeeds and both go
 * back to wandering. Then an interruption: a higher-priority Flee event takes one of them
 * while she reaches for the other; the conversation tree halts, the reach fades out (wr
 * falls over several frames) before the tree reports halted, and both get their trees back.
 */
import { describe, expect, it } from 'vitest';
import type { TaskLogEntry } from '../../../src/behavior/body/index.ts';
import { eventHistory, nodeHistory, processHistory, tree } from './fixtures.ts';
import { worldCast } from './world-fixture.ts';

const actor = { type: 'actor' };
const gest = (who: string) => ({ type: 'weightedSelector', args: { weights: [1, 1, 1] }, children: ['wave', 'shrug', 'nod'].map((name) => ({ type: 'gesture', args: { name, actor: who } })) });
const meet = { type: 'parallel', args: { policy: 'all' }, children: [{ type: 'goTo', args: { target: '$meetA', actor: '$a' } }, { type: 'goTo', args: { target: '$meetB', actor: '$b' } }] };
const face = { type: 'parallel', args: { policy: 'all' }, children: [{ type: 'face', args: { target: '$b', actor: '$a' } }, { type: 'face', args: { target: '$a', actor: '$b' } }] };
const talkParams = { a: actor, b: actor, meetA: { type: 'point' }, meetB: { type: 'point' }, turns: { type: 'number', default: 2 } };
const LIB = {
  wander: tree('wander', { type: 'loop', children: [{ type: 'weightedSelector', children: [[1.5, 0, 1.5], [-1.5, 0, 1.5], [0, 0, -1.5]].map((target) => ({ type: 'goTo', args: { target } })) }] }),
  conversation: tree('conversation', { type: 'sequence', children: [meet, face, { type: 'loop', args: { count: '$turns' }, children: [{ type: 'sequence', children: [gest('$a'), gest('$b')] }] }] }, talkParams),
  /** A handshake variant: a reaches for b while b nods. */
  handshake: tree('handshake', { type: 'sequence', children: [meet, face, { type: 'parallel', args: { policy: 'all' }, children: [
    { type: 'reachFor', args: { target: '$b', actor: '$a' } }, { type: 'gesture', args: { name: 'nod', actor: '$b' } }] }] }, talkParams),
  flee: tree('flee', { type: 'goTo', args: { target: '$to', actor: '$a' } }, { a: actor, to: { type: 'point' } }),
};
const talk = (id: string, t: string) => ({ id, tree: t, args: { a: 'ann', b: 'bob', meetA: [-0.6, 0, 0], meetB: [0.6, 0, 0] } });
const ended = (s: string | undefined) => s === 'success' || s === 'failure';
const tick = (t: number) => Math.round(t * 30);
const gestureStarts = (who: string, log: readonly TaskLogEntry[]) => log.filter((e) => e.capability === 'Gesture' && e.status === 'running').map((e) => ({ who, t: e.time }));

describe('scheduler with real characters', () => {
  it('the Figure 7 conversation: wanderers meet, face, alternate gestures, succeed and wander again', async () => {
    const c = await worldCast(LIB, { ann: { at: [-2, 0, 0], personal: 'wander' }, bob: { at: [2, 0, 0], personal: 'wander' } });
    c.scheduler.addTrigger({ id: 't', kind: 'time', at: 2, event: talk('talk', 'conversation') });
    c.run(110);
    expect(c.scheduler.processState('ann')).toBe('running'); // wandering until the trigger at 2 s
    c.run(20);
    expect(c.scheduler.processState('ann')).toBe('inEvent');
    c.until(() => ended(c.scheduler.event('talk#1')?.status), 3000);
    const L = c.scheduler.log;
    expect(eventHistory(L, 'talk#1').map((s) => s.split('@')[0])).toEqual(['waiting', 'preempting', 'running', 'success']);
    const { ann, bob } = c.tw.chars;
    // They met at the points.
    const pa = ann.body.character.root.position, pb = bob.body.character.root.position;
    expect(Math.hypot(pa[0] + 0.6, pa[2])).toBeLessThan(0.5);
    expect(Math.hypot(pb[0] - 0.6, pb[2])).toBeLessThan(0.5);
    // Facing each other: ann's forward points toward bob.
    const h = ann.body.character.root.heading;
    expect(Math.sin(h) * (pb[0] - pa[0]) + Math.cos(h) * (pb[2] - pa[2])).toBeGreaterThan(0.9 * Math.hypot(pb[0] - pa[0], pb[2] - pa[2]));
    const gestures = [...gestureStarts('ann', ann.actor.log), ...gestureStarts('bob', bob.actor.log)].sort((x, y) => x.t - y.t);
    expect(gestures.map((g) => g.who)).toEqual(['ann', 'bob', 'ann', 'bob']);
    expect(ann.actor.log.filter((e) => e.capability === 'Gesture' && e.status !== 'running').every((e) => e.status === 'success')).toBe(true);
    // Both back to their personal trees, which restart and walk again.
    c.run(4);
    const end = tick(c.scheduler.event('talk#1') !== undefined ? (L.filter((e) => 'kind' in e && e.kind === 'event' && e.status === 'success').at(-1)?.time ?? 0) : 0);
    for (const id of ['ann', 'bob']) {
      expect(processHistory(L, id).slice(-2)).toEqual([`idle@${end}`, `running@${end + 1}`]);
      expect(nodeHistory(L, `${id}/wander`).at(-1)).toBe(`running@${end + 1}`);
      expect(c.tw.chars[id].body.isNavigating()).toBe(true);
    }
  }, 60_000);

  it('a higher-priority Flee interrupts the handshake mid-reach: the reach fades out before the tree reports', async () => {
    const c = await worldCast(LIB, { ann: { at: [-2, 0, 0], personal: 'wander' }, bob: { at: [2, 0, 0], personal: 'wander' } });
    const hs = c.scheduler.startEvent(talk('hs', 'handshake'));
    const wrc = c.tw.chars.ann.body.character.coordinator;
    c.until(() => wrc.getParam('wr') > 0.3, 3000);
    expect(c.scheduler.event(hs)?.status).toBe('running');
    const flee = c.scheduler.startEvent({ id: 'flee', tree: 'flee', priority: 5, args: { a: 'ann', to: [-3, 0, -3] } });
    const wr: { frame: number; wr: number; halted: boolean }[] = [];
    const halted = () => nodeHistory(c.scheduler.log, hs).some((s) => s.startsWith('halted'));
    c.until(() => halted(), 600, (frame) => wr.push({ frame, wr: wrc.getParam('wr'), halted: halted() }));
    const L = c.scheduler.log;
    const root = nodeHistory(L, hs);
    const t0 = Number((root.find((s) => s.startsWith('halting')) as string).split('@')[1]);
    const t1 = Number((root.find((s) => s.startsWith('halted')) as string).split('@')[1]);
    expect(t1 - t0).toBeGreaterThan(3); // several ticks of fading
    // wr falls over several frames before the termination is reported, and is down when it is.
    const before = wr.filter((w) => !w.halted);
    expect(before.length).toBeGreaterThan(6);
    let peak = 0;
    for (let i = 1; i < before.length; i++) if (before[i].wr > before[peak].wr) peak = i;
    const falling = before.slice(peak);
    expect(before[peak].wr).toBeGreaterThan(0.3);
    expect(falling.length).toBeGreaterThan(10); // wr falls over more than ten frames ...
    for (let i = 1; i < falling.length; i++) expect(falling[i].wr).toBeLessThanOrEqual(falling[i - 1].wr + 1e-9);
    expect(wr[wr.length - 1].wr).toBeLessThan(0.05);
    expect(c.tw.chars.ann.actor.log.find((e) => e.capability === 'ReachFor' && e.status === 'failure')?.reason).toBe('terminated');
    c.until(() => ended(c.scheduler.event(flee)?.status), 3000);
    c.run(4);
    expect(eventHistory(L, hs).at(-1)).toBe(`failure:preempted@${t1}`);
    expect(c.scheduler.event(flee)?.status).toBe('success');
    expect(c.scheduler.processState('ann')).toBe('running');
    expect(c.scheduler.processState('bob')).toBe('running');
    expect(processHistory(L, 'bob').slice(-2)).toEqual([`idle@${t1}`, `running@${t1 + 1}`]);
    const pa = c.tw.chars.ann.body.character.root.position;
    expect(Math.hypot(pa[0] + 3, pa[2] + 3)).toBeLessThan(1.5);
  }, 60_000);
});
