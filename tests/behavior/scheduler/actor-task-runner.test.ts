/**
 * The adapter from a tree's TaskRunner to Actors, with scripted bodies: tasks go to the
 * owner or the named actor with their args; a target naming an actor becomes its position
 * (lifted for GazeAt and ReachFor); UseAffordance goes to the handler or fails with a
 * diagnostic; an unknown actor fails with behavior/unknown-actor; detach fails handles.
 */
import { describe, expect, it } from 'vitest';
import { createActor, createScriptedBody, type Actor, type ScriptedBody } from '../../../src/behavior/body/index.ts';
import { ACTOR_HAND_HEIGHT, ACTOR_HEAD_HEIGHT, createActorTaskRunner } from '../../../src/behavior/scheduler/index.ts';
import { SCRIPT } from './fixtures.ts';

function setup() {
  const bodies: Record<string, ScriptedBody> = {};
  const actors = new Map<string, Actor>();
  for (const id of ['ann', 'bob']) { bodies[id] = createScriptedBody({ characterId: id, capabilities: SCRIPT }); actors.set(id, createActor(bodies[id])); }
  const pos: Record<string, number[]> = { ann: [0, 0, 0], bob: [2, 0, 1] };
  return { bodies, actors, pos };
}
const lastStart = (b: ScriptedBody) => b.calls.filter((c) => c.kind === 'start').at(-1);

describe('createActorTaskRunner', () => {
  it('runs tasks on the owner or the named actor, args passed through', () => {
    const { bodies, actors } = setup();
    const r = createActorTaskRunner(actors, 'ann');
    const h = r.start('Gesture', { name: 'wave' }, undefined);
    r.start('Say', { text: 'hi', duration: 1 }, 'bob');
    expect(lastStart(bodies.ann)).toMatchObject({ capability: 'Gesture', args: { name: 'wave' } });
    expect(lastStart(bodies.bob)).toMatchObject({ capability: 'Say', args: { text: 'hi', duration: 1 } });
    for (let i = 0; i < 10; i++) actors.get('ann')?.tick({ time: i / 30 });
    expect(h.status()).toBe('success');
    expect(r.diagnostics).toEqual([]);
  });

  it('turns a target naming an actor into its position, lifted for gaze and reach', () => {
    const { bodies, actors, pos } = setup();
    const r = createActorTaskRunner(actors, 'ann', { positionOf: (id) => pos[id] });
    r.start('Face', { target: 'bob' }, undefined);
    expect(lastStart(bodies.ann)?.args).toEqual({ target: [2, 0, 1] });
    r.start('GazeAt', { target: 'bob' }, undefined);
    expect(lastStart(bodies.ann)?.args).toEqual({ target: [2, ACTOR_HEAD_HEIGHT, 1] });
    r.start('ReachFor', { target: 'bob' }, undefined);
    expect(lastStart(bodies.ann)?.args).toEqual({ target: [2, ACTOR_HAND_HEIGHT, 1] });
    r.start('GoTo', { target: [1, 0, 1] }, 'bob');
    expect(lastStart(bodies.bob)?.args).toEqual({ target: [1, 0, 1] });
    expect(r.start('Face', { target: 'nobody' }, undefined).status()).toBe('failure');
    expect(r.diagnostics.map((d) => d.code)).toEqual(['behavior/unknown-actor']);
  });

  it('UseAffordance goes to the handler, or fails with a diagnostic without one', () => {
    const { actors } = setup();
    const bare = createActorTaskRunner(actors, 'ann');
    expect(bare.start('UseAffordance', { object: 'chair', affordance: 'sit' }, undefined).status()).toBe('failure');
    expect(bare.diagnostics.map((d) => d.code)).toEqual(['behavior/unknown-object']);
    const seen: unknown[] = [];
    const withHandler = createActorTaskRunner(actors, 'ann', {
      affordances: (args, actor) => { seen.push([args, actor]); return { status: () => 'running', terminate: () => undefined }; },
    });
    expect(withHandler.start('UseAffordance', { object: 'chair', affordance: 'sit' }, 'bob').status()).toBe('running');
    expect(seen).toEqual([[{ object: 'chair', affordance: 'sit' }, 'bob']]);
  });

  it('fails tasks of unknown actors, and of detached ones at once', () => {
    const { bodies, actors } = setup();
    const r = createActorTaskRunner(actors, undefined);
    expect(r.start('Gesture', { name: 'wave' }, 'zed').status()).toBe('failure');
    expect(r.start('Gesture', { name: 'wave' }, undefined).status()).toBe('failure');
    expect(r.diagnostics.map((d) => d.code)).toEqual(['behavior/unknown-actor', 'behavior/unbound-param']);
    const reach = r.start('ReachFor', { target: [0, 1, 1] }, 'bob');
    expect(reach.status()).toBe('running');
    r.detach('bob');
    expect(reach.status()).toBe('failure');
    expect(bodies.bob.calls.at(-1)).toMatchObject({ kind: 'stop', capability: 'ReachFor' });
  });

  it('a GoTo for a seated actor stands up first, or fails when the event says so', () => {
    for (const whileSitting of ['stand-first', 'fail'] as const) {
      const { bodies, actors } = setup();
      const r = createActorTaskRunner(actors, 'ann', { whileSitting });
      const sit = r.start('SitDown', { seat: [0, 0.45, -0.5] }, undefined);
      for (let i = 0; i < 20; i++) actors.get('ann')?.tick({ time: i / 30 });
      expect(sit.status()).toBe('success');
      const go = r.start('GoTo', { target: [3, 0, 3] }, undefined);
      for (let i = 20; i < 60; i++) actors.get('ann')?.tick({ time: i / 30 });
      const started = bodies.ann.calls.filter((c) => c.kind === 'start' && c.refused.length === 0).map((c) => c.capability);
      if (whileSitting === 'fail') {
        expect(go.status()).toBe('failure');
        expect(started).toEqual(['SitDown']);
      } else {
        expect(go.status()).toBe('success');
        expect(started).toEqual(['SitDown', 'StandUp', 'GoTo']);
      }
    }
  });
});
