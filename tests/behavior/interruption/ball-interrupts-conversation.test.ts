/**
 * Issue 6's interruption test, as written, with REAL characters (the body tests' world):
 * ann and bob, wandering, are taken by a handshake conversation (meet, face, ann reaches for
 * bob while he nods). While ann's reach is in progress (wr > 0.3) a ball thrown at her hits;
 * deliverHits turns the hit into an impulse (the ragdoll reacts) and a 'hit' message whose
 * trigger starts a higher-priority Flinch event for ann. The conversation fails 'preempted',
 * its tree halts cleanly (halting, then halted, no task left running), ann's reach weight wr
 * falls over several frames BEFORE the halted entry, the flinch succeeds, and both actors go
 * back to their personal trees.
 */
import { describe, expect, it } from 'vitest';
import { createBallWorld, deliverHits } from '../../../src/behavior/props/index.ts';
import type { TaskLogEntry } from '../../../src/behavior/body/index.ts';
import { eventHistory, nodeHistory, processHistory, tree } from '../scheduler/fixtures.ts';
import { worldCast } from '../scheduler/world-fixture.ts';

const actor = { type: 'actor' };
const meet = { type: 'parallel', args: { policy: 'all' }, children: [{ type: 'goTo', args: { target: '$meetA', actor: '$a' } }, { type: 'goTo', args: { target: '$meetB', actor: '$b' } }] };
const face = { type: 'parallel', args: { policy: 'all' }, children: [{ type: 'face', args: { target: '$b', actor: '$a' } }, { type: 'face', args: { target: '$a', actor: '$b' } }] };
const LIB = {
  wander: tree('wander', { type: 'loop', children: [{ type: 'weightedSelector', children: [[1.5, 0, 1.5], [-1.5, 0, 1.5], [0, 0, -1.5]].map((target) => ({ type: 'goTo', args: { target } })) }] }),
  /** The conversation with a handshake: meet, face, ann reaches for bob while he nods. */
  handshake: tree('handshake', { type: 'sequence', children: [meet, face, { type: 'parallel', args: { policy: 'all' }, children: [
    { type: 'reachFor', args: { target: '$b', actor: '$a' } }, { type: 'gesture', args: { name: 'nod', actor: '$b' } }] }] },
  { a: actor, b: actor, meetA: { type: 'point' }, meetB: { type: 'point' } }),
  /** The hit's event: a short pause, then a shrug (the message data become the args). */
  flinch: tree('flinch', { type: 'sequence', children: [{ type: 'wait', args: { duration: 0.3 } }, { type: 'gesture', args: { name: 'shrug', actor: '$actor' } }] },
    { actor, point: { type: 'point' }, impulse: { type: 'point' } }),
};
const ended = (s: string | undefined) => s === 'success' || s === 'failure';
/** Tasks that logged 'running' (or 'terminating') but never a terminal status. */
const openTasks = (log: readonly TaskLogEntry[]): number[] => {
  const last = new Map<number, string>();
  for (const e of log) last.set(e.task, e.status);
  return [...last].filter(([, s]) => s === 'running' || s === 'terminating').map(([t]) => t);
};

describe('interruption: a ball hits one of the talkers', () => {
  it('the hit starts a higher-priority Flinch: the conversation halts, the reach fades before the tree reports, both go back to their trees', async () => {
    const c = await worldCast(LIB, { ann: { at: [-2, 0, 0], personal: 'wander' }, bob: { at: [2, 0, 0], personal: 'wander' } });
    const { world } = c.tw;
    c.scheduler.addTrigger({ id: 'onHit', kind: 'message', name: 'hit', event: { id: 'flinch', tree: 'flinch', priority: 10 } });
    const balls = createBallWorld(world);
    const problems = deliverHits(balls, { scheduler: c.scheduler, bodies: { ann: c.tw.chars.ann.body, bob: c.tw.chars.bob.body } });
    const hs = c.scheduler.startEvent({ id: 'hs', tree: 'handshake', args: { a: 'ann', b: 'bob', meetA: [-0.6, 0, 0], meetB: [0.6, 0, 0] } });
    const coord = c.tw.chars.ann.body.character.coordinator;
    const step = (each?: (frame: number) => void) => (frame: number) => { balls.step(); each?.(frame); };
    c.until(() => coord.getParam('wr') > 0.2, 3000, step());
    expect(coord.getParam('wr')).toBeGreaterThan(0.2);
    expect(c.scheduler.event(hs)?.status).toBe('running');
    const reachTask = c.tw.chars.ann.actor.log.find((e) => e.capability === 'ReachFor' && e.status === 'running')?.task;
    expect(reachTask).toBeDefined();
    // Throw from ann's side (along z, away from bob), chest high, 0.8 m off: it hits 3 frames later,
    // as wr passes 0.3 (this world's handshake reach reports outOfRange by itself ~12 frames in).
    const pa = c.tw.chars.ann.body.character.root.position;
    expect(balls.throwBall({ id: 'b1', from: [pa[0], 1.2, pa[2] - 0.8], velocity: [0, 1, 10] })).toEqual([]);
    const wr: { frame: number; wr: number; halted: boolean }[] = [];
    const halted = () => nodeHistory(c.scheduler.log, hs).some((s) => s.startsWith('halted'));
    let reactingAt = -1, wrAtHit = -1;
    c.until(() => halted(), 900, step((frame) => {
      if (wrAtHit < 0 && balls.hits.length > 0) wrAtHit = coord.getParam('wr');
      if (reactingAt < 0 && coord.status('ragdoll') === 'reacting') reactingAt = frame;
      wr.push({ frame, wr: coord.getParam('wr'), halted: halted() });
    }));
    // The ball hit ann (not bob) while she was still reaching; the ragdoll took the impulse.
    expect(balls.hits).toHaveLength(1);
    const hit = balls.hits[0];
    expect(hit.actor).toBe('ann');
    expect(wrAtHit).toBeGreaterThan(0.3);
    expect(problems).toEqual([]);
    expect(reactingAt).toBeGreaterThanOrEqual(hit.frame);
    expect(reactingAt - hit.frame).toBeLessThanOrEqual(3);
    // The conversation's tree halted cleanly: halting, then halted, some ticks apart.
    expect(halted()).toBe(true);
    const L = c.scheduler.log;
    const root = nodeHistory(L, hs);
    const t0 = Number((root.find((s) => s.startsWith('halting')) as string).split('@')[1]);
    const t1 = Number((root.find((s) => s.startsWith('halted')) as string).split('@')[1]);
    expect(root.findIndex((s) => s.startsWith('halting'))).toBeLessThan(root.findIndex((s) => s.startsWith('halted')));
    expect(t1 - t0).toBeGreaterThan(3);
    // wr falls over several frames (from > 0.3 to < 0.05) before halted is logged.
    const before = wr.filter((w) => !w.halted);
    let peak = 0;
    for (let i = 1; i < before.length; i++) if (before[i].wr > before[peak].wr) peak = i;
    expect(before[peak].wr).toBeGreaterThan(0.3);
    const falling = before.slice(peak);
    for (let i = 1; i < falling.length; i++) expect(falling[i].wr).toBeLessThanOrEqual(falling[i - 1].wr + 1e-9);
    const lastHigh = falling.filter((w) => w.wr > 0.3).at(-1) as { frame: number };
    const firstLow = falling.find((w) => w.wr < 0.05) as { frame: number } | undefined;
    expect(firstLow).toBeDefined();
    const fallFrames = (firstLow as { frame: number }).frame - lastHigh.frame;
    expect(fallFrames).toBeGreaterThan(5);
    // Halted is logged at or after the frame wr got below 0.05 (ticks are every second frame).
    const haltedFrame = wr.find((w) => w.halted)?.frame as number;
    expect((firstLow as { frame: number }).frame).toBeLessThanOrEqual(haltedFrame);
    expect((firstLow as { frame: number }).frame).toBeLessThan(2 * t1); // halted's log time, in 60 Hz frames
    expect(lastHigh.frame).toBeGreaterThan(hit.frame);
    expect(c.tw.chars.ann.actor.log.find((e) => e.task === reachTask && e.status === 'failure')?.reason).toBe('terminated');
    // The conversation failed 'preempted' when its tree halted; no task is left running.
    expect(eventHistory(L, hs).at(-1)).toBe(`failure:preempted@${t1}`);
    expect(openTasks(c.tw.chars.ann.actor.log)).toEqual([]);
    expect(openTasks(c.tw.chars.bob.actor.log)).toEqual([]);
    expect(c.tw.chars.bob.actor.log.filter((e) => e.capability === 'Gesture').at(-1)?.reason).toBe('terminated');
    // The flinch (started by the message trigger, for ann) succeeds; both return to wandering.
    const flinch = (c.scheduler.log.find((e) => 'kind' in e && e.kind === 'event' && (e as { event: string }).event.startsWith('flinch#')) as { event: string } | undefined)?.event as string;
    expect(flinch).toBeDefined();
    expect(eventHistory(L, flinch)[0]).toBe(`waiting@${t0}`); // the hit's message, seen on the next tick, started it
    expect(c.scheduler.event(flinch)?.participants).toEqual(['ann']);
    c.until(() => ended(c.scheduler.event(flinch)?.status), 1200, step());
    expect(c.scheduler.event(flinch)?.status).toBe('success');
    expect(eventHistory(L, flinch).map((s) => s.split('@')[0])).toEqual(['waiting', 'preempting', 'running', 'success']);
    c.run(4, step());
    expect(c.scheduler.processState('ann')).toBe('running');
    expect(c.scheduler.processState('bob')).toBe('running');
    expect(processHistory(L, 'bob').slice(-2)).toEqual([`idle@${t1}`, `running@${t1 + 1}`]);
    expect(nodeHistory(L, 'ann/wander').at(-1)?.startsWith('running')).toBe(true);
    expect(nodeHistory(L, 'bob/wander').at(-1)?.startsWith('running')).toBe(true);
  }, 60_000);
});
