/**
 * Library trees on real characters (the body tests' world) through the stage: the Figure 7
 * conversation event brings two actors to their spots facing each other and plays two
 * gestures each; a third actor's personal phone-wander tree walks between its points and,
 * within a minute of simulated time, takes at least one call (the phone-to-ear gesture while
 * saying its line); the idle tree keeps a fourth actor in place. The hand-over event moves
 * the phone from its holder to the receiver after both gestures; the chase event ends near.
 * A phone call while wandering: a message from the page starts the phone-call event for a
 * wanderer, whose walk is terminated; it answers and then wanders on (its personal tree again).
 */
import { describe, expect, it } from 'vitest';
import { phone } from '../../../src/behavior/objects/index.ts';
import { createStage } from '../../../src/behavior/stage/index.ts';
import { createNodeRegistry } from '../../../src/behavior/tree/index.ts';
import { createTestWorld } from '../body/world-fixture.ts';
import { libraryJson, libraryTrees } from './library-docs.ts';


describe('library trees on real characters', () => {
  it('conversation, phone-wander and idle run as written', async () => {
    const tw = await createTestWorld({ ann: [-1, 0, -1], bob: [2, 0, 1], cat: [-5, 0, 5], dan: [5, 0, -5] }, 7);
    const stage = createStage({ registry: createNodeRegistry(), library: libraryTrees(), seed: 7 });
    const spots = { p1: [-6, 0, 4], p2: [-4, 0, 4], p3: [-4, 0, 6], p4: [-6, 0, 6] };
    const personal: Record<string, { tree: string; args?: Record<string, number[]> }> = { cat: { tree: 'phone-wander', args: spots }, dan: { tree: 'idle' } };
    for (const id of ['ann', 'bob', 'cat', 'dan']) {
      const { body, actor } = tw.chars[id];
      stage.addActor({ id, actor, position: () => Array.from(body.character.root.position), ...(personal[id] !== undefined ? { personal: personal[id] } : {}) });
    }
    const conv = stage.scheduler.startEvent(libraryJson('events/conversation.json') as Parameters<typeof stage.scheduler.startEvent>[0]);
    const catAt: number[][] = [];
    for (let f = 0; f < 3600; f++) {
      tw.world.step(1);
      stage.afterFrame(tw.world.frame, tw.world.time);
      if (f % 60 === 0) catAt.push(Array.from(tw.chars.cat.body.character.root.position));
    }
    expect(stage.diagnostics()).toEqual([]);
    const ev = stage.scheduler.event(conv);
    expect(ev?.status).toBe('success');
    expect([...(ev?.participants ?? [])].sort()).toEqual(['ann', 'bob']);
    const gestures = (id: string) => tw.chars[id].actor.log.filter((l) => l.capability === 'Gesture' && l.status === 'success').length;
    expect([gestures('ann'), gestures('bob')]).toEqual([2, 2]);
    const a = tw.chars.ann.body.character.root, b = tw.chars.bob.body.character.root;
    expect(Math.hypot(a.position[0], a.position[2])).toBeLessThan(0.5);
    expect(Math.hypot(b.position[0] - 1.2, b.position[2])).toBeLessThan(0.5);
    const facing = (h: number, from: ArrayLike<number>, to: ArrayLike<number>) => {
      const want = Math.atan2(to[0] - from[0], to[2] - from[2]);
      return Math.abs(Math.atan2(Math.sin(h - want), Math.cos(h - want)));
    };
    expect(facing(a.heading, a.position, b.position)).toBeLessThan(0.3);
    expect(facing(b.heading, b.position, a.position)).toBeLessThan(0.3);
    // the wanderer walked and took a call
    const spread = Math.max(...catAt.map((p) => Math.hypot(p[0] + 5, p[2] - 5)));
    expect(spread).toBeGreaterThan(0.7);
    expect(tw.chars.cat.body.speech().map((s) => s.text)).toContain('Hello? Yes, I\'m on my way.');
    expect(tw.chars.cat.actor.log.some((l) => l.capability === 'Gesture' && l.status === 'success')).toBe(true);
    // the idler stayed put
    const d = tw.chars.dan.body.character.root.position;
    expect(Math.hypot(d[0] - 5, d[2] + 5)).toBeLessThan(0.2);
  }, 120_000);

  it('hand-over and chase events run as written', async () => {
    const tw = await createTestWorld({ ann: [-1, 0, -1], bob: [2, 0, 2], dog: [-6, 0, -6], cat: [-2, 0, -7] }, 7);
    const stage = createStage({ registry: createNodeRegistry(), library: libraryTrees(), seed: 7, objects: [phone('phone', 'ann')] });
    for (const id of ['ann', 'bob', 'dog', 'cat']) {
      const { body, actor } = tw.chars[id];
      stage.addActor({ id, actor, tags: id === 'dog' ? ['chaser'] : [], position: () => Array.from(body.character.root.position) });
    }
    const give = stage.scheduler.startEvent({ ...(libraryJson('events/hand-over.json') as object), bindings: [{ param: 'giver', actor: 'ann' }, { param: 'receiver', actor: 'bob' }] } as Parameters<typeof stage.scheduler.startEvent>[0]);
    const chase = stage.scheduler.startEvent({ ...(libraryJson('events/chase.json') as object), bindings: [{ param: 'chaser', actor: 'dog' }, { param: 'quarry', actor: 'cat' }] } as Parameters<typeof stage.scheduler.startEvent>[0]);
    let f = 0;
    const done = (e: string) => ['success', 'failure'].includes(stage.scheduler.event(e)?.status ?? '');
    while (f < 2400 && !(done(give) && done(chase))) { tw.world.step(1); stage.afterFrame(tw.world.frame, tw.world.time); f++; }
    expect(stage.diagnostics()).toEqual([]);
    expect([stage.scheduler.event(give)?.status, stage.scheduler.event(chase)?.status]).toEqual(['success', 'success']);
    expect(stage.objects.holder('phone')).toBe('bob');
    expect(tw.chars.bob.body.speech().map((s) => s.text)).toEqual(['Thanks!']);
    const d = tw.chars.dog.body.character.root.position, c = tw.chars.cat.body.character.root.position;
    expect(Math.hypot(d[0] - c[0], d[2] - c[2])).toBeLessThanOrEqual(1.2);
  }, 120_000);

  it('a phone call while wandering: a message starts the call, then the walk goes on', async () => {
    const tw = await createTestWorld({ cat: [-5, 0, 5], dan: [5, 0, -5] }, 11);
    const stage = createStage({ registry: createNodeRegistry(), library: libraryTrees(), seed: 11 });
    const spots = { p1: [-8, 0, 4], p2: [-2, 0, 4], p3: [-2, 0, 8], p4: [-8, 0, 8] };
    for (const id of ['cat', 'dan']) {
      const { body, actor } = tw.chars[id];
      stage.addActor({ id, actor, position: () => Array.from(body.character.root.position), personal: { tree: 'wander', args: spots } });
    }
    const call = libraryJson('events/phone-call.json') as object;
    stage.scheduler.addTrigger({ id: 'ring', kind: 'message', name: 'ring', event: { ...call, bindings: [{ param: 'callee', actor: 'cat' }] } } as Parameters<typeof stage.scheduler.addTrigger>[0]);
    const run = (frames: number) => { for (let f = 0; f < frames; f++) { tw.world.step(1); stage.afterFrame(tw.world.frame, tw.world.time); } };
    run(120); // both are walking their legs
    const speed = () => Math.hypot(tw.chars.cat.body.character.root.velocity[0], tw.chars.cat.body.character.root.velocity[2]);
    expect(speed()).toBeGreaterThan(0.3);
    stage.scheduler.message('ring');
    run(60);
    expect(stage.scheduler.processState('cat')).toBe('inEvent');
    expect(stage.scheduler.processState('dan')).toBe('running');
    run(480);
    expect(stage.diagnostics()).toEqual([]);
    const ends = stage.scheduler.log.filter((l) => 'kind' in l && l.kind === 'event' && l.event.startsWith('phone-call#'));
    expect(ends.map((l) => ('status' in l ? l.status : ''))).toEqual(['waiting', 'preempting', 'running', 'success']);
    expect(tw.chars.cat.body.speech().map((s) => s.text)).toEqual(['Oh, my phone.', 'Hi! No, I can talk. I\'m just walking around.', 'Bye!']);
    expect(tw.chars.cat.actor.log.some((l) => l.capability === 'Gesture' && l.status === 'success')).toBe(true);
    // back to wandering: the personal tree runs again and the walk goes on
    expect(stage.scheduler.processState('cat')).toBe('running');
    const at = Array.from(tw.chars.cat.body.character.root.position);
    run(240);
    const now = tw.chars.cat.body.character.root.position;
    expect(Math.hypot(now[0] - at[0], now[2] - at[2])).toBeGreaterThan(0.5);
  }, 120_000);
});
