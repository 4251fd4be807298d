/**
 * Edits of an event definition as change objects relative to the event document: its
 * priority, its wait policy (onBusy, maxWait, whileSitting), the values it gives its tree's
 * parameters (`args`) and the explicit actor of a role (a `{ param, actor }` binding).
 * Fields the author left out are written when first set, so nothing else is added.
 */
import { cloneJson, type DocChange } from './doc-change.ts';
import type { EditRefused, EventDocument } from './tree-document.ts';
import type { EditResult } from './tree-edits.ts';

/** The priority range of the event schema (personal trees are 0). */
export const PRIORITY_MIN = 1;
export const PRIORITY_MAX = 1000;

function refuse(reason: string): EditRefused {
  return { ok: false, reason };
}

function setField(event: EventDocument, key: string, value: unknown, label: string): EditResult {
  const previous = (event as { [k: string]: unknown })[key];
  if (previous === value) return refuse(`${key} is unchanged`);
  return { ok: true, changes: [{ op: 'set', path: [key], value, ...(previous !== undefined ? { previous } : {}) }], label };
}

/** Sets the priority, rounded and clamped to 1..1000 (a non-finite number is refused). */
export function setEventPriority(event: EventDocument, priority: number): EditResult {
  if (!Number.isFinite(priority)) return refuse('the priority must be a number');
  const p = Math.max(PRIORITY_MIN, Math.min(PRIORITY_MAX, Math.round(priority)));
  return setField(event, 'priority', p, `Set the priority of ${event.id} to ${p}`);
}

/** Sets what the event does while a participant is busy: wait (at most maxWait) or fail. */
export function setEventOnBusy(event: EventDocument, onBusy: 'wait' | 'fail'): EditResult {
  return setField(event, 'onBusy', onBusy, `${event.id}: on busy, ${onBusy}`);
}

/** Sets how long (simulated seconds, clamped to 0..3600) the event waits for busy participants. */
export function setEventMaxWait(event: EventDocument, seconds: number): EditResult {
  if (!Number.isFinite(seconds)) return refuse('the wait must be a number of seconds');
  const s = Math.max(0, Math.min(3600, seconds));
  return setField(event, 'maxWait', s, `${event.id}: wait at most ${s} s`);
}

/** Sets what a GoTo does for a seated participant: stand up first, or fail. */
export function setEventWhileSitting(event: EventDocument, whileSitting: 'stand-first' | 'fail'): EditResult {
  return setField(event, 'whileSitting', whileSitting, `${event.id}: while sitting, ${whileSitting}`);
}

/** Sets (or, undefined, clears) the value the event gives its tree's parameter `name`. */
export function setEventArg(event: EventDocument, name: string, value: unknown): EditResult {
  const args = (event.args ?? {}) as { [k: string]: unknown };
  if (value === undefined) {
    if (!Object.hasOwn(args, name)) return refuse(`${name} is not set`);
    const rest = { ...args };
    delete rest[name];
    return { ok: true, changes: [{ op: 'set', path: ['args'], value: rest, previous: args }], label: `Clear ${name} of ${event.id}` };
  }
  const v = cloneJson(value);
  const label = `Set ${name} of ${event.id}`;
  if (event.args === undefined) return { ok: true, changes: [{ op: 'set', path: ['args'], value: { [name]: v } }], label };
  const previous = args[name];
  return { ok: true, changes: [{ op: 'set', path: ['args', name], value: v, ...(previous !== undefined ? { previous } : {}) }], label };
}

/**
 * Binds role `param` to one actor by id (an explicit `{ param, actor }` binding), or with
 * undefined removes that binding. A role filled by a query binding is refused: edit the query.
 */
export function setRoleActor(event: EventDocument, param: string, actor: string | undefined): EditResult {
  const bindings = event.bindings ?? [];
  if (bindings.some((b) => 'params' in b && b.params.includes(param))) return refuse(`${param} is filled by a query binding`);
  const at = bindings.findIndex((b) => 'param' in b && b.param === param);
  if (actor === undefined || actor === '') {
    if (at < 0) return refuse(`${param} has no explicit actor`);
    return { ok: true, changes: [{ op: 'remove', path: ['bindings', at], previous: bindings[at] }], label: `Unbind ${param} of ${event.id}` };
  }
  const value = { param, actor };
  const label = `Bind ${param} of ${event.id} to ${actor}`;
  let changes: DocChange[];
  if (at >= 0) changes = [{ op: 'set', path: ['bindings', at], value, previous: bindings[at] }];
  else if (event.bindings === undefined) changes = [{ op: 'set', path: ['bindings'], value: [value] }];
  else changes = [{ op: 'insert', path: ['bindings', bindings.length], value }];
  return { ok: true, changes, label };
}
