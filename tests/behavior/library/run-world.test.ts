/**
 * Library trees on real characters (the body tests' world) through the stage: the Figure 7
 * conversation event brings two actors to their spots facing each other and plays two
 * gestures each; a third actor's personal phone-wander tree walks between its points and,
 * within a minute of simulated time, takes at least one call (the phone-to-ear gesture while
 * saying its line); the idle tree keeps a fourth actor in place. The hand-over event moves
 * the phone from its holder to the receiver after both gestures; the chase event ends near.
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
});
