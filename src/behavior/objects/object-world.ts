/**
 * The object world: smart objects with their occupancy and state, and the affordance tasks
 * that run over Actors. `useAffordance(actor, target, name, args)` returns a TaskHandle (the
 * Actor's interface, so a tree leaf can hold it as it holds a capability task); `tick` after
 * the actors' tick advances every affordance (30 Hz). A seat affordance reserves a free seat
 * when it starts (the one nearest `args.from` when given, else the first free), so a crowd
 * never takes a seat twice; the reservation is freed when the task fails or is terminated,
 * at its success unless it holds while sitting, and then when the actor stands up.
 * Terminating an affordance terminates its running capability task and reports once that
 * task has ended. Objects are plain data held by this world; no module state.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import type { Actor, ActorClock, TaskEnd, TaskHandle, TaskStatus } from '../body/index.ts';
import { resolveArgs, seatCount, seatPlace, type SeatPlace } from './expr.ts';
import type { AffordanceDef, SmartObject, StateValue } from './schema.ts';
import { validateSmartObjects } from './validate.ts';

/** An affordance task: a TaskHandle with the state it is in and the seat it holds. */
export interface AffordanceHandle extends TaskHandle {
  readonly objectId: string;
  readonly affordance: string;
  /** The current state name ('' once ended or refused before the start state). */
  current(): string;
  /** The reserved seat index, or -1. */
  seat(): number;
  /** The states entered, in order. */
  readonly trace: readonly string[];
}

/** Who occupies a seat or slot. */
interface Claim { readonly handle: number; readonly characterId: string; readonly actor: Actor; held: boolean }

/** An object with its live state, seats and slots. */
export interface ObjectEntry { readonly object: SmartObject; state: Record<string, StateValue>; holder: string | null; seats: (Claim | null)[]; slots: Claim[] }

/** A target: an object id, or the first object of a kind with room. */
export type AffordanceTarget = string | { readonly kind: string };

/** The world of smart objects. */
export interface ObjectWorld {
  /** What validation reported (invalid objects are left out). */
  readonly diagnostics: readonly Diagnostic[];
  ids(): readonly string[];
  get(id: string): SmartObject | undefined;
  state(id: string): Readonly<Record<string, StateValue>> | undefined;
  /** Writes a state key (an existing one); diagnostics for an unknown object or key. */
  setState(id: string, key: string, value: StateValue): Diagnostic[];
  holder(id: string): string | null;
  setHolder(id: string, characterId: string | null): Diagnostic[];
  /** Per seat: the character id holding it, or null. */
  occupants(id: string): readonly (string | null)[];
  /** Free seats (an object with seats or a seat affordance), else free slots (Infinity without a capacity). */
  free(id: string): number;
  useAffordance(actor: Actor, target: AffordanceTarget, name: string, args?: Readonly<Record<string, unknown>>): AffordanceHandle;
  /** Advances every affordance task; call after the actors' tick. */
  tick(clock: ActorClock): void;
  running(): readonly AffordanceHandle[];
  /** Plain data of every object's live state, holder and seat occupants (for snapshots and the monitor). */
  snapshot(): ObjectWorldSnapshot;
  /** A fresh task id (shared by every affordance and hand-over handle of this world). */
  nextId(): number;
  /** Registers an extra task to be ticked (hand-over). Internal to this folder. */
  addTask(task: WorldTask): void;
  /** The entry of an object (hand-over). Internal to this folder. */
  entry(id: string): ObjectEntry | undefined;
}

/** Plain data of the live part of each object. */
export type ObjectWorldSnapshot = Readonly<Record<string, { readonly state: Readonly<Record<string, StateValue>>; readonly holder: string | null; readonly seats: readonly (string | null)[]; readonly slots: readonly string[] }>>;

/** A task the world ticks. */
export interface WorldTask { readonly handle: AffordanceHandle; advance(): void }

interface Run {
  readonly h: AffordanceHandle;
  readonly actor: Actor;
  readonly entry: ObjectEntry;
  readonly def: AffordanceDef;
  readonly args: Readonly<Record<string, unknown>>;
  readonly place: SeatPlace | null;
  readonly claim: Claim | null;
  readonly diagnostics: Diagnostic[];
  readonly trace: string[];
  state: string;
  sub: TaskHandle | null;
  waited: number;
  st: TaskStatus;
  why: TaskEnd | undefined;
  ending: boolean;
}

/** A handle that has already ended (refused: diagnostics; failed: no room). */
export function refusedAffordance(
  id: number, objectId: string, affordance: string, args: Readonly<Record<string, unknown>>, diagnostics: readonly Diagnostic[], why: TaskEnd = 'refused',
): AffordanceHandle {
  return {
    id, capability: `${objectId}.${affordance}`, args, diagnostics, objectId, affordance, trace: [],
    status: () => 'failure', reason: () => why, terminating: () => false, terminate() {}, current: () => '', seat: () => -1,
  };
}

/** Builds an object world from smart object documents (validated). Bind-time: allocates. */
export function createObjectWorld(docs: readonly unknown[]): ObjectWorld {
  const v = validateSmartObjects(docs);
  const entries = new Map<string, ObjectEntry>();
  for (const o of v.objects) entries.set(o.id, { object: o, state: { ...o.state }, holder: o.holder, seats: new Array<Claim | null>(seatCount(o)).fill(null), slots: [] });
  const list = [...entries.values()];
  const runs: Run[] = [];
  const tasks: WorldTask[] = [];
  let nextId = 1;
  const unknown = (id: string): Diagnostic[] => [diagnostic('behavior/unknown-object', ['objects', id], `there is no object "${id}"`)];

  const freeOf = (e: ObjectEntry, def: AffordanceDef | undefined): number => {
    const seated = e.object.seats !== undefined || Object.values(e.object.affordances).some((a) => a.reserve === 'seat');
    if (def?.reserve === 'slot' || (def === undefined && !seated)) {
      return e.object.capacity === undefined ? Infinity : e.object.capacity - e.slots.length;
    }
    return e.seats.filter((c) => c === null).length;
  };

  const release = (r: Run): void => {
    const c = r.claim;
    if (c === null) return;
    const i = r.entry.seats.indexOf(c);
    if (i >= 0) r.entry.seats[i] = null;
    const j = r.entry.slots.indexOf(c);
    if (j >= 0) r.entry.slots.splice(j, 1);
  };

  const finish = (r: Run, status: 'success' | 'failure', why: TaskEnd): void => {
    r.st = status; r.why = why; r.ending = false; r.state = '';
    const i = runs.indexOf(r);
    if (i >= 0) runs.splice(i, 1);
    if (status === 'success' && r.def.hold === 'sitting' && r.claim !== null && r.actor.body.isSitting()) r.claim.held = true;
    else release(r);
  };

  /** Enters a state; set states and ends pass through at once (at most 64 in a row). */
  const enter = (r: Run, name: string): void => {
    for (let hops = 0; hops < 64; hops++) {
      r.state = name;
      r.trace.push(name);
      r.sub = null;
      r.waited = 0;
      const s = r.def.states[name];
      if ('end' in s) { finish(r, s.end, s.end === 'success' ? 'done' : 'failed'); return; }
      if ('set' in s) { Object.assign(r.entry.state, s.set); name = s.then; continue; }
      if ('wait' in s) {
        if (r.entry.state[s.wait.key] === s.wait.equals) { name = s.then; continue; }
        return;
      }
      const { values, missing } = resolveArgs(r.entry.object, r.place, r.args, s.args);
      if (missing !== null) {
        r.diagnostics.push(diagnostic('behavior/bad-argument', ['objects', r.entry.object.id, 'affordances', r.h.affordance, 'states', name], `the affordance needs the argument "${missing}"`));
        finish(r, 'failure', 'refused');
        return;
      }
      const sub = r.actor.start(s.do, values, s.standFirst ? { whileSitting: 'stand-first' } : {});
      r.sub = sub;
      if (sub.status() === 'failure') { r.diagnostics.push(...sub.diagnostics); name = s.onFailure; continue; }
      return;
    }
    finish(r, 'failure', 'failed');
  };

  const advance = (r: Run): void => {
    const sub = r.sub;
    if (r.ending) {
      if (sub === null || sub.status() !== 'running') finish(r, 'failure', 'terminated');
      return;
    }
    const s = r.def.states[r.state];
    if ('wait' in s) {
      if (r.entry.state[s.wait.key] === s.wait.equals) enter(r, s.then);
      else if (++r.waited >= s.maxTicks) enter(r, s.onTimeout);
      return;
    }
    if (!('do' in s) || sub === null) return;
    const st = sub.status();
    if (st === 'success') enter(r, s.onSuccess);
    else if (st === 'failure') enter(r, s.onFailure);
  };

  const refused = (objectId: string, affordance: string, args: Readonly<Record<string, unknown>>, diagnostics: Diagnostic[], why: TaskEnd = 'refused'): AffordanceHandle =>
    refusedAffordance(nextId++, objectId, affordance, args, diagnostics, why);

  const pick = (target: AffordanceTarget, name: string): ObjectEntry | undefined => {
    if (typeof target === 'string') return entries.get(target);
    let first: ObjectEntry | undefined;
    for (const e of entries.values()) {
      if (e.object.kind !== target.kind) continue;
      first ??= e;
      const def = e.object.affordances[name];
      if (def !== undefined && freeOf(e, def) > 0) return e;
    }
    return first;
  };

  const chooseSeat = (e: ObjectEntry, from: unknown): number => {
    let best = -1, bestD = Infinity;
    const p = Array.isArray(from) && from.length === 3 && from.every((x) => typeof x === 'number') ? (from as number[]) : null;
    for (let i = 0; i < e.seats.length; i++) {
      if (e.seats[i] !== null) continue;
      if (p === null) return i;
      const a = seatPlace(e.object, i).approach;
      const d = (a[0] - p[0]) ** 2 + (a[2] - p[2]) ** 2;
      if (d < bestD) { best = i; bestD = d; }
    }
    return best;
  };

  const world: ObjectWorld = {
    diagnostics: v.diagnostics,
    ids: () => [...entries.keys()],
    get: (id) => entries.get(id)?.object,
    state: (id) => entries.get(id)?.state,
    setState(id, key, value) {
      const e = entries.get(id);
      if (e === undefined) return unknown(id);
      if (!Object.hasOwn(e.state, key)) return [diagnostic('behavior/bad-argument', ['objects', id, 'state', key], `"${id}" has no state "${key}"`)];
      e.state[key] = value;
      return [];
    },
    holder: (id) => entries.get(id)?.holder ?? null,
    setHolder(id, characterId) {
      const e = entries.get(id);
      if (e === undefined) return unknown(id);
      e.holder = characterId;
      return [];
    },
    occupants: (id) => entries.get(id)?.seats.map((c) => c?.characterId ?? null) ?? [],
    free(id) {
      const e = entries.get(id);
      return e === undefined ? 0 : freeOf(e, undefined);
    },
    useAffordance(actor, target, name, args = {}) {
      const label = typeof target === 'string' ? target : `{kind: ${target.kind}}`;
      const e = pick(target, name);
      if (e === undefined) return refused(label, name, args, unknown(label));
      const id = e.object.id;
      const def = e.object.affordances[name];
      if (def === undefined) {
        return refused(id, name, args, [diagnostic('behavior/bad-argument', ['objects', id, 'affordances', name], `"${id}" has no affordance "${name}" (it has: ${Object.keys(e.object.affordances).join(', ') || 'none'})`)]);
      }
      let claim: Claim | null = null;
      let seat = -1;
      const who = actor.body.characterId;
      if (def.reserve === 'seat') {
        seat = chooseSeat(e, args.from);
        if (seat < 0) return refused(id, name, args, [], 'failed'); // no free seat: a plain failure
        claim = { handle: nextId, characterId: who, actor, held: false };
        e.seats[seat] = claim;
      } else if (def.reserve === 'slot') {
        if (freeOf(e, def) <= 0) return refused(id, name, args, [], 'failed');
        claim = { handle: nextId, characterId: who, actor, held: false };
        e.slots.push(claim);
      }
      const diagnostics: Diagnostic[] = [];
      const trace: string[] = [];
      const h: AffordanceHandle = {
        id: nextId++, capability: `${id}.${name}`, args, diagnostics, objectId: id, affordance: name, trace,
        status: () => r.st, reason: () => r.why, terminating: () => r.ending, current: () => r.state, seat: () => seat,
        terminate() {
          if (r.st !== 'running' || r.ending) return;
          r.ending = true;
          if (r.sub !== null && r.sub.status() === 'running') r.sub.terminate();
        },
      };
      const r: Run = {
        h, actor, entry: e, def, args, place: seat >= 0 ? seatPlace(e.object, seat) : null, claim, diagnostics, trace,
        state: '', sub: null, waited: 0, st: 'running', why: undefined, ending: false,
      };
      runs.push(r);
      enter(r, def.start);
      return h;
    },
    tick() {
      // indexed loops, no copies: an advance only ever removes its own run
      for (let i = 0; i < runs.length;) {
        const r = runs[i];
        advance(r);
        if (runs[i] === r) i++;
      }
      for (let i = tasks.length - 1; i >= 0; i--) {
        const t = tasks[i];
        if (t.handle.status() === 'running') t.advance();
        if (t.handle.status() !== 'running') tasks.splice(i, 1);
      }
      for (let k = 0; k < list.length; k++) {
        const seats = list[k].seats;
        for (let i = 0; i < seats.length; i++) {
          const c = seats[i];
          if (c !== null && c.held && !c.actor.body.isSitting()) seats[i] = null;
        }
      }
    },
    running: () => [...runs.map((r) => r.h), ...tasks.map((t) => t.handle)],
    snapshot() {
      const out: Record<string, ObjectWorldSnapshot[string]> = {};
      for (const [id, e] of entries) out[id] = { state: { ...e.state }, holder: e.holder, seats: e.seats.map((c) => c?.characterId ?? null), slots: e.slots.map((c) => c.characterId) };
      return out;
    },
    nextId: () => nextId++,
    addTask: (t) => { tasks.push(t); },
    entry: (id) => entries.get(id),
  };
  return world;
}
