/**
 * Smart object validation: zod issues as behavior/schema at their paths, duplicate ids,
 * bad references and transitions as behavior/bad-argument (the object is left out), an
 * unknown object or affordance at use, and a missing $args value at a state's start.
 */
import { describe, expect, test } from 'vitest';
import { createActor, createScriptedBody } from '../../../src/behavior/body/index.ts';
import { chair, createObjectWorld, SIT_AFFORDANCE, validateSmartObjects } from '../../../src/behavior/objects/index.ts';

const codes = (ds: readonly { code: string }[]): string[] => ds.map((d) => d.code);

describe('validateSmartObjects', () => {
  test('the library objects are valid and take their defaults', () => {
    const v = validateSmartObjects([chair('c', { position: [1, 0, 2] })]);
    expect(v.diagnostics).toEqual([]);
    expect(v.objects[0].seatBack).toBe(0.45);
    expect(v.objects[0].affordances.sit.states.approach).toMatchObject({ do: 'GoTo', onFailure: 'failed' });
  });

  test('schema errors are behavior/schema at their paths', () => {
    const v = validateSmartObjects([{ id: 'x', kind: 'chair', position: [0, 0] }, { kind: 'chair' }, { id: 'y', kind: 'chair', extra: 1 }]);
    expect(v.ok).toBe(false);
    expect(v.objects).toEqual([]);
    expect(new Set(codes(v.diagnostics))).toEqual(new Set(['behavior/schema']));
    expect(v.diagnostics.map((d) => d.path.slice(0, 2))).toEqual(expect.arrayContaining([[0, 'position'], [1, 'id']]));
    expect(v.diagnostics.some((d) => d.path[0] === 2)).toBe(true);
  });

  test('two objects with one id: the second is left out', () => {
    const v = validateSmartObjects([chair('c'), chair('c')]);
    expect(codes(v.diagnostics)).toEqual(['behavior/schema']);
    expect(v.diagnostics[0].path).toEqual([1, 'id']);
    expect(v.objects).toHaveLength(1);
  });

  test('bad references, transitions and state keys are behavior/bad-argument', () => {
    const bad = {
      id: 'b', kind: 'chair',
      affordances: {
        sit: {
          start: 'nowhere', reserve: 'none',
          states: {
            go: { do: 'GoTo', args: { target: '$seat.approach', other: '$object.nope', third: '$who.x' }, onSuccess: 'gone' },
            w: { wait: { key: 'open', equals: true }, then: 'failed' },
            failed: { end: 'failure' },
          },
        },
      },
    };
    const v = validateSmartObjects([bad]);
    expect(v.objects).toEqual([]);
    expect(new Set(codes(v.diagnostics))).toEqual(new Set(['behavior/bad-argument']));
    const paths = v.diagnostics.map((d) => d.path.join('.'));
    expect(paths).toEqual(expect.arrayContaining([
      '0.affordances.sit.start', '0.affordances.sit.states.go.onSuccess', '0.affordances.sit.states.go.args.target',
      '0.affordances.sit.states.go.args.other', '0.affordances.sit.states.go.args.third', '0.affordances.sit.states.w.wait.key',
    ]));
    expect(v.diagnostics).toHaveLength(6);
  });
});

describe('use-time diagnostics', () => {
  test('an unknown object, an unknown affordance, a missing $args value', () => {
    const objects = createObjectWorld([
      chair('c'),
      { id: 'spot', kind: 'marker', affordances: { visit: { start: 'go', states: { go: { do: 'GoTo', args: { target: '$args.where' }, onSuccess: 'ok' }, ok: { end: 'success' }, failed: { end: 'failure' } } } } },
    ]);
    expect(objects.diagnostics).toEqual([]);
    const a = createActor(createScriptedBody({ characterId: 'a' }));
    const none = objects.useAffordance(a, 'ghost', 'sit');
    expect(none.reason()).toBe('refused');
    expect(codes(none.diagnostics)).toEqual(['behavior/unknown-object']);
    expect(codes(objects.useAffordance(a, { kind: 'sofa' }, 'sit').diagnostics)).toEqual(['behavior/unknown-object']);
    expect(codes(objects.useAffordance(a, 'c', 'dance').diagnostics)).toEqual(['behavior/bad-argument']);
    const miss = objects.useAffordance(a, 'spot', 'visit');
    expect(miss.reason()).toBe('refused');
    expect(codes(miss.diagnostics)).toEqual(['behavior/bad-argument']);
    const ok = objects.useAffordance(a, 'spot', 'visit', { where: [1, 0, 1] });
    expect(ok.status()).toBe('running');
    expect(SIT_AFFORDANCE.states.sit.do).toBe('SitDown');
  });
});
