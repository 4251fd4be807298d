/**
 * The stage's wiring with scripted bodies: a tree leaf `useAffordance` names an object by id
 * or by kind and seats the actor (nearest free seat to the actor's position); an unknown
 * object fails the tree with `behavior/unknown-object`; the `take` affordance hands the
 * phone from its holder to the acting actor; the library's chase ends once the `near`
 * condition holds; each tick runs actors, then trees, then the object world.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { createActor, createScriptedBody, type Actor } from '../../../src/behavior/body/index.ts';
import { chair, phone, theatreRow } from '../../../src/behavior/objects/index.ts';
import { createStage, type Stage } from '../../../src/behavior/stage/index.ts';
import { behaviorTickTime, createNodeRegistry, validateTreeLibrary, type BehaviorTreeDef } from '../../../src/behavior/tree/index.ts';

const dir = new URL('../../../public/assets/behavior/trees/', import.meta.url);
function library(extra: unknown[] = []): Record<string, BehaviorTreeDef> {
  const docs = readdirSync(dir).filter((f) => f.endsWith('.json')).sort().map((f) => JSON.parse(readFileSync(new URL(f, dir), 'utf8')) as unknown);
  const v = validateTreeLibrary([...docs, ...extra], { registry: createNodeRegistry() });
  if (!v.ok) throw new Error(v.diagnostics.map((d) => d.message).join('; '));
  return v.library;
}
const sitOn = (id: string, object: string): unknown => ({
  kind: 'behavior-tree', schemaVersion: 1, id, params: { who: { type: 'actor' } }, root: { type: 'useAffordance', args: { object, affordance: 'sit', actor: '$who' } },
});

interface Cast { stage: Stage; actors: Record<string, Actor>; at: Record<string, number[]>; run(n: number): void }
function cast(objects: unknown[], who: Record<string, { at: number[] }>, extraTrees: unknown[] = []): Cast {
  const stage = createStage({ registry: createNodeRegistry(), library: library(extraTrees), seed: 3, objects });
  const actors: Record<string, Actor> = {};
  const at: Record<string, number[]> = {};
  for (const [id, w] of Object.entries(who)) {
    actors[id] = createActor(createScriptedBody({ characterId: id, capabilities: { GoTo: { ticks: 4 }, Face: { ticks: 2 }, SitDown: { ticks: 5 }, StandUp: { ticks: 3 }, Gesture: { ticks: 6 }, Say: { ticks: 3 } } }));
    at[id] = [...w.at];
    stage.addActor({ id, actor: actors[id], position: () => at[id] });
  }
  let t = 0;
  return { stage, actors, at, run(n) { for (let i = 0; i < n; i++) stage.tick({ time: behaviorTickTime(t++) }); } };
}

describe('the stage wires UseAffordance to the smart objects', () => {
  it('a leaf naming an object id seats the actor; one naming a kind takes the first row with room, nearest seat', () => {
    const c = cast([chair('c1'), theatreRow('row1', 2, 0.6, { position: [0, 0, 0] }), theatreRow('row2', 4, 0.6, { position: [0, 0, -2] })], {
      a: { at: [0, 0, 3] }, b: { at: [0.4, 0, 3] }, d: { at: [-0.4, 0, 3] }, e: { at: [1, 0, 3] },
    }, [sitOn('onChair', 'c1'), sitOn('onRow', 'theatre-row')]);
    const evs = [['onChair', 'a'], ['onRow', 'b'], ['onRow', 'd'], ['onRow', 'e']].map(([tree, who]) => c.stage.scheduler.startEvent({ id: tree, tree, args: { who } }));
    c.run(40);
    expect(evs.map((e) => c.stage.scheduler.event(e)?.status)).toEqual(Array(4).fill('success'));
    expect(c.stage.diagnostics()).toEqual([]);
    expect(c.stage.objects.occupants('c1')).toEqual(['a']);
    expect(c.stage.objects.occupants('row1')).toEqual(['d', 'b']);
    expect(c.stage.objects.occupants('row2')).toEqual([null, null, null, 'e']);
    for (const id of ['a', 'b', 'd', 'e']) expect(c.actors[id].body.isSitting()).toBe(true);
    expect(c.stage.affordances.map((x) => x.handle.trace.join('>'))).toEqual(Array(4).fill('approach>align>sit>report'));
  });

  it('removing an actor mid-approach ends its affordance and frees the seat it reserved', () => {
    const c = cast([chair('c1')], { a: { at: [0, 0, 3] } }, [sitOn('onChair', 'c1')]);
    const ev = c.stage.scheduler.startEvent({ id: 'onChair', tree: 'onChair', args: { who: 'a' } });
    c.run(3);
    expect(c.stage.objects.occupants('c1')).toEqual(['a']);
    expect(c.stage.affordances[0].handle.status()).toBe('running');
    c.stage.removeActor('a');
    c.run(10);
    expect(c.stage.affordances[0].handle.status()).toBe('failure');
    expect(c.stage.objects.occupants('c1')).toEqual([null]);
    expect(c.stage.scheduler.event(ev)?.status).toBe('failure');
  });

  it('an unknown object fails the leaf with behavior/unknown-object', () => {
    const c = cast([chair('c1')], { a: { at: [0, 0, 0] } }, [sitOn('onSofa', 'sofa')]);
    const ev = c.stage.scheduler.startEvent({ id: 'sofa', tree: 'onSofa', args: { who: 'a' } });
    c.run(4);
    expect(c.stage.scheduler.event(ev)?.status).toBe('failure');
    expect(c.stage.diagnostics().map((d) => d.code)).toContain('behavior/unknown-object');
    expect(c.actors.a.body.isSitting()).toBe(false);
  });

  it('the hand-over event: the receiver takes the phone from its holder', () => {
    const c = cast([phone('phone', 'ann')], { ann: { at: [0, 0, 0] }, bob: { at: [2, 0, 0] } });
    const ev = c.stage.scheduler.startEvent({ id: 'give', tree: 'hand-over', args: { giver: 'ann', receiver: 'bob' } });
    c.run(60);
    expect(c.stage.scheduler.event(ev)?.status).toBe('success');
    expect(c.stage.objects.holder('phone')).toBe('bob');
    expect(c.stage.diagnostics()).toEqual([]);
    const gestures = (id: string) => c.actors[id].log.filter((l) => l.capability === 'Gesture' && l.status === 'running').length;
    expect([gestures('ann'), gestures('bob')]).toEqual([1, 1]);
  });

  it('the take affordance is refused when nobody holds the object', () => {
    const c = cast([phone('phone', null)], { ann: { at: [0, 0, 0] }, bob: { at: [2, 0, 0] } });
    const ev = c.stage.scheduler.startEvent({ id: 'give', tree: 'hand-over', args: { giver: 'ann', receiver: 'bob' } });
    c.run(40);
    expect(c.stage.scheduler.event(ev)?.status).toBe('failure');
    expect(c.stage.diagnostics().map((d) => d.code)).toContain('behavior/unknown-actor');
  });

  it('chase ends when the near condition holds, not before', () => {
    const c = cast([], { dog: { at: [0, 0, 0] }, cat: { at: [5, 0, 0] } });
    const ev = c.stage.scheduler.startEvent({ id: 'chase', tree: 'chase', args: { chaser: 'dog', quarry: 'cat' } });
    c.run(30);
    expect(c.stage.scheduler.event(ev)?.status).toBe('running');
    c.at.dog = [4.2, 0, 0]; // the scripted walk does not move: move the chaser by hand
    c.run(60);
    expect(c.stage.scheduler.event(ev)?.status).toBe('success');
  });
});
