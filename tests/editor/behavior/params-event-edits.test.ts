/**
 * A tree's parameters and an event's priority, policy, argument values and role bindings,
 * edited as change objects: each is applied and the result checked, a rename carries every
 * `$name` with it, and fields the author left out are written only when set.
 */
import { describe, expect, it } from 'vitest';
import { EventDefSchema } from '../../../src/behavior/scheduler/index.ts';
import {
  setEventArg, setEventMaxWait, setEventOnBusy, setEventPriority, setEventWhileSitting, setRoleActor,
} from '../../../src/editor/behavior/event-edits.ts';
import {
  removeTreeParam, renameTreeParam, retypeParam, setTreeDescription, setTreeParam,
} from '../../../src/editor/behavior/params-edits.ts';
import type { EventDocument, TreeDocument } from '../../../src/editor/behavior/tree-document.ts';
import { applyEdit, libraryTree, makeTree, validationCodes } from './fixtures.ts';

describe('tree parameters', () => {
  it('adds a parameter, replaces one, and writes params when the document had none', () => {
    const t = libraryTree('conversation');
    const added = applyEdit(t, setTreeParam(t, 'mood', { type: 'string', default: 'calm' }));
    expect(added.params?.mood).toEqual({ type: 'string', default: 'calm' });
    const r = setTreeParam(added, 'turns', { type: 'number', default: 4 });
    expect(r.ok && r.label).toBe('Edit parameter turns');
    expect(applyEdit(added, r).params?.turns).toEqual({ type: 'number', default: 4 });
    const bare: TreeDocument = { kind: 'behavior-tree', schemaVersion: 1, id: 'b', root: { type: 'sequence' } };
    expect(applyEdit(bare, setTreeParam(bare, 'who', { type: 'actor' })).params).toEqual({ who: { type: 'actor' } });
  });

  it('refuses a name the schema would not take', () => {
    const t = libraryTree('conversation');
    for (const bad of ['1st', 'has space', '$a', '']) expect(setTreeParam(t, bad, { type: 'actor' }).ok, bad).toBe(false);
  });

  it('removes a parameter, leaving its uses to show as unbound', () => {
    const t = libraryTree('conversation');
    const next = applyEdit(t, removeTreeParam(t, 'turns'));
    expect(Object.keys(next.params ?? {})).toEqual(['a', 'b', 'meetA', 'meetB']);
    expect(validationCodes(next)).toEqual(['behavior/unbound-param']);
    expect(removeTreeParam(t, 'nope').ok).toBe(false);
  });

  it('renames a parameter in place and rewrites every $name, nested ones too', () => {
    const t = makeTree({ type: 'sequence', children: [
      { type: 'goTo', args: { target: '$spot', actor: '$who' } },
      { type: 'subtree', args: { tree: 'x', args: { actor: '$who', deep: ['$who', { k: '$who' }] } } },
      { type: 'say', args: { text: '$whoever' } },
    ] }, { spot: { type: 'point' }, who: { type: 'actor' }, whoever: { type: 'string' } });
    const r = renameTreeParam(t, 'who', 'guest');
    const next = applyEdit(t, r);
    expect(Object.keys(next.params ?? {})).toEqual(['spot', 'guest', 'whoever']);
    expect(next.root.children?.[0].args).toEqual({ target: '$spot', actor: '$guest' });
    expect(next.root.children?.[1].args?.args).toEqual({ actor: '$guest', deep: ['$guest', { k: '$guest' }] });
    expect(next.root.children?.[2].args).toEqual({ text: '$whoever' });
    expect(r.ok && r.changes.length).toBe(3);
    expect(renameTreeParam(t, 'who', 'spot').ok).toBe(false);
    expect(renameTreeParam(t, 'who', 'who').ok).toBe(false);
  });

  it('renames the conversation\'s actors and still validates', () => {
    const t = libraryTree('conversation');
    const next = applyEdit(t, renameTreeParam(t, 'a', 'speaker'));
    expect(validationCodes(next)).toEqual([]);
    expect(JSON.stringify(next)).not.toContain('"$a"');
  });

  it('retypes a parameter, dropping a default that would not fit', () => {
    expect(retypeParam({ type: 'number', default: 2, description: 'rounds' }, 'string')).toEqual({ type: 'string', description: 'rounds' });
  });

  it('sets and clears the description', () => {
    const t = libraryTree('conversation');
    expect(applyEdit(t, setTreeDescription(t, 'Talk.')).description).toBe('Talk.');
    const cleared = applyEdit(t, setTreeDescription(t, ''));
    expect('description' in cleared).toBe(false);
    expect(cleared.root).toBe(t.root);
  });
});

describe('event edits', () => {
  const bare: EventDocument = { id: 'ev', tree: 'conversation' };

  it('sets the priority, rounded and clamped to the schema\'s range', () => {
    const ev: EventDocument = { id: 'ev', tree: 't', priority: 10 };
    const r = setEventPriority(ev, 20);
    expect(r.ok && r.changes).toEqual([{ op: 'set', path: ['priority'], value: 20, previous: 10 }]);
    expect(applyEdit(ev, setEventPriority(ev, 0)).priority).toBe(1);
    expect(applyEdit(ev, setEventPriority(ev, 5000)).priority).toBe(1000);
    expect(applyEdit(ev, setEventPriority(ev, 7.6)).priority).toBe(8);
    expect(setEventPriority(ev, Number.NaN).ok).toBe(false);
    expect(setEventPriority(ev, 10).ok).toBe(false);
  });

  it('sets the wait policy fields, writing them only when set', () => {
    let ev = applyEdit(bare, setEventOnBusy(bare, 'fail'));
    ev = applyEdit(ev, setEventMaxWait(ev, -3));
    ev = applyEdit(ev, setEventWhileSitting(ev, 'fail'));
    expect(ev).toEqual({ id: 'ev', tree: 'conversation', onBusy: 'fail', maxWait: 0, whileSitting: 'fail' });
    expect(EventDefSchema.safeParse(ev).success).toBe(true);
  });

  it('sets and clears an argument value, creating args when there were none', () => {
    const ev = applyEdit(bare, setEventArg(bare, 'turns', 3));
    expect(ev.args).toEqual({ turns: 3 });
    const more = applyEdit(ev, setEventArg(ev, 'meetA', [1, 0, 1]));
    expect(more.args).toEqual({ turns: 3, meetA: [1, 0, 1] });
    expect(applyEdit(more, setEventArg(more, 'turns', undefined)).args).toEqual({ meetA: [1, 0, 1] });
    expect(setEventArg(bare, 'turns', undefined).ok).toBe(false);
  });

  it('binds a role to an actor, rebinds it and unbinds it; a role filled by a query is refused', () => {
    let ev = applyEdit(bare, setRoleActor(bare, 'a', 'ann'));
    expect(ev.bindings).toEqual([{ param: 'a', actor: 'ann' }]);
    ev = applyEdit(ev, setRoleActor(ev, 'b', 'bob'));
    ev = applyEdit(ev, setRoleActor(ev, 'a', 'cat'));
    expect(ev.bindings).toEqual([{ param: 'a', actor: 'cat' }, { param: 'b', actor: 'bob' }]);
    expect(applyEdit(ev, setRoleActor(ev, 'a', undefined)).bindings).toEqual([{ param: 'b', actor: 'bob' }]);
    const query: EventDocument = { id: 'q', tree: 'conversation', bindings: [{ params: ['a', 'b'], near: [0, 0, 0] }] };
    expect(setRoleActor(query, 'b', 'bob').ok).toBe(false);
  });
});
