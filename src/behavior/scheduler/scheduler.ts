/**
 * The behavior scheduler (DESIGN.md section 7, paper section 6): ticks every active tree at
 * 30 Hz of simulated time (call `afterFrame` after every 60 Hz world frame, or `tick` per
 * behavior tick). Each character has a BehaviorProcess: idle, running (its personal tree),
 * terminating, inEvent. Events are trees over several actors with a priority; starting one
 * follows the paper's protocol: a participant held by a tree of higher or equal priority
 * keeps it (the event waits, at most its maxWait, or fails at once when onBusy is 'fail');
 * otherwise every participant's current tree is terminated (which may take several ticks),
 * the event waits until all are idle, runs, and hands them back when it ends. Personal trees
 * RESTART (a fresh runner; a terminated tree cannot resume). An event whose participant is
 * removed ends in failure and releases the others. One log holds every node status change
 * plus process and event transitions. Deterministic: time from the caller, randomness from
 * seeded streams (rngForStream(seed, 'behavior/...')).
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { rngForStream } from '../../core/world/rng.ts';
import type { Actor } from '../body/index.ts';
import {
  behaviorTickTime, createTreeRunner, type ArgValue, type BehaviorClock, type ConditionRegistry, type NodeTypeRegistry,
  type StatusLogEntry, type TreeArgs, type TreeLibrary, type TreeRunner, type TreeRunnerSnapshot,
} from '../tree/index.ts';
import { createActorTaskRunner, type ActorTaskRunner, type AffordanceHandler } from './actor-task-runner.ts';
import { EventDefSchema, planarDistance, type EventDef, type EventDefInput, type TriggerDefInput } from './event.ts';
import { createTriggers, type Triggers } from './triggers.ts';

export type ProcessState = 'idle' | 'running' | 'terminating' | 'inEvent' | 'removed';
export type EventStatus = 'waiting' | 'preempting' | 'running' | 'success' | 'failure';
/** Why an event failed: its tree failed, busy participants, waited too long, preempted, a participant removed, bad bindings. */
export type EventFailure = 'tree' | 'busy' | 'timeout' | 'preempted' | 'removed' | 'unbound';

export interface ProcessLogEntry { readonly kind: 'process'; readonly time: number; readonly actor: string; readonly state: ProcessState; readonly tree?: string }
export interface EventLogEntry { readonly kind: 'event'; readonly time: number; readonly event: string; readonly status: EventStatus; readonly reason?: EventFailure }
/** One log entry: a node status change (no `kind`), a process or an event transition. */
export type SchedulerLogEntry = StatusLogEntry | ProcessLogEntry | EventLogEntry;

/** A character given to the scheduler. */
export interface ActorRegistration {
  readonly id: string;
  readonly actor: Actor;
  readonly tags?: readonly string[];
  /** The root position [x, y, z] now. */
  readonly position: () => readonly number[];
  /** The personal tree (a library id) and its args. */
  readonly personal?: { readonly tree: string; readonly args?: TreeArgs };
}

export interface SchedulerOptions {
  readonly registry: NodeTypeRegistry;
  readonly library: TreeLibrary;
  /** The scene seed; every tree draws from its own stream of it. */
  readonly seed: number;
  readonly conditions?: ConditionRegistry;
  readonly affordances?: AffordanceHandler;
  readonly objectPoint?: (object: string) => readonly number[] | undefined;
}

export interface EventInfo {
  readonly id: string;
  readonly def: EventDef;
  readonly participants: readonly string[];
  readonly status: EventStatus;
  readonly reason?: EventFailure;
}

/** Plain-data state for the editor's monitor (not a restorable save: task handles are live). */
export interface SchedulerSnapshot {
  readonly time: number;
  readonly processes: readonly { readonly actor: string; readonly state: ProcessState; readonly tree: string | null; readonly claim: string | null; readonly personalRuns: number; readonly runner: TreeRunnerSnapshot | null }[];
  readonly events: readonly { readonly id: string; readonly status: EventStatus; readonly reason: EventFailure | null; readonly participants: readonly string[]; readonly since: number; readonly runner: TreeRunnerSnapshot | null }[];
}

export interface Scheduler {
  readonly log: readonly SchedulerLogEntry[];
  readonly diagnostics: readonly Diagnostic[];
  addActor(reg: ActorRegistration): void;
  /** Removes an actor: its tasks are cut loose, an event it is in fails and releases the others. */
  removeActor(id: string): void;
  /**
   * Replaces (or, undefined, removes) an actor's personal tree: a running one is terminated
   * and the new one starts once it has (not while an event holds the actor).
   */
  setPersonal(id: string, personal: ActorRegistration['personal']): void;
  /** Starts an event (extra args override the def's); returns its id, `${def.id}#n`. */
  startEvent(def: EventDefInput, extraArgs?: TreeArgs): string;
  addTrigger(def: TriggerDefInput): void;
  /** Queues a message; message triggers see it on the next tick. */
  message(name: string, data?: { readonly [k: string]: ArgValue }): void;
  /** One behavior tick at clock.time: actors, triggers, the event protocol, then every tree. */
  tick(clock: BehaviorClock): void;
  /** Call after every 60 Hz world frame: ticks on even frames. */
  afterFrame(frame: number, time: number): void;
  processState(id: string): ProcessState | undefined;
  event(id: string): EventInfo | undefined;
  /** The ids of actors no event holds or claims. */
  idleActors(): string[];
  snapshot(): SchedulerSnapshot;
  readonly time: number;
}

type Current = { kind: 'personal'; runner: TreeRunner } | { kind: 'event'; ev: Ev } | null;
interface Proc {
  reg: ActorRegistration; personal: ActorRegistration['personal']; current: Current; claim: Ev | null; runs: number; state: ProcessState;
}
interface Ev {
  id: string; def: EventDef; args: TreeArgs; participants: string[]; status: EventStatus; since: number;
  runner: TreeRunner | null; reason?: EventFailure; ending?: EventFailure;
}

/** Builds a scheduler. Bind-time: allocates. */
export function createScheduler(opts: SchedulerOptions): Scheduler {
  const log: SchedulerLogEntry[] = [];
  const treeLog = log as StatusLogEntry[];
  const diagnostics: Diagnostic[] = [];
  const procs = new Map<string, Proc>();
  const actors = new Map<string, Actor>();
  const adapters: ActorTaskRunner[] = [];
  const events: Ev[] = [];
  let eventCount = 0;
  let time = 0;
  const positionOf = (id: string) => procs.get(id)?.reg.position();

  const adapter = (owner: string | undefined, whileSitting: 'stand-first' | 'fail' = 'stand-first'): ActorTaskRunner => {
    const a = createActorTaskRunner(actors, owner, { positionOf, objectPoint: opts.objectPoint, affordances: opts.affordances, diagnostics, whileSitting });
    adapters.push(a);
    return a;
  };
  const makeRunner = (treeId: string, instanceId: string, args: TreeArgs, owner: string | undefined, stream: string, whileSitting?: 'stand-first' | 'fail'): TreeRunner | null => {
    const tree = opts.library[treeId];
    if (tree === undefined) { diagnostics.push(diagnostic('behavior/unknown-subtree', ['trees', treeId], `no tree "${treeId}" in the library`)); return null; }
    const r = createTreeRunner({ ...tree, id: instanceId }, {
      registry: opts.registry, library: opts.library, conditions: opts.conditions, tasks: adapter(owner, whileSitting),
      rng: rngForStream(opts.seed, stream), args, owner, log: treeLog,
    });
    if (!r.ok) { diagnostics.push(...r.diagnostics); return null; }
    return r.runner;
  };

  const setEvent = (ev: Ev, status: EventStatus, reason?: EventFailure): void => {
    ev.status = status;
    if (reason !== undefined) ev.reason = reason;
    log.push({ kind: 'event', time, event: ev.id, status, ...(reason !== undefined ? { reason } : {}) });
  };
  /** Ends an event that holds no running tree: releases its claims. */
  const finish = (ev: Ev, status: 'success' | 'failure', reason?: EventFailure): void => {
    for (const id of ev.participants) {
      const p = procs.get(id);
      if (p === undefined) continue;
      if (p.claim === ev) p.claim = null;
      if (p.current?.kind === 'event' && p.current.ev === ev) p.current = null;
    }
    setEvent(ev, status, reason);
  };
  /** Stops an event: waiting or preempting ones end now, running ones once their tree has terminated. */
  const stop = (ev: Ev, reason: EventFailure): void => {
    if (ev.status === 'waiting' || ev.status === 'preempting') finish(ev, 'failure', reason);
    else if (ev.status === 'running' && ev.ending === undefined) { ev.ending = reason; ev.runner?.requestTermination(); }
  };

  const resolve = (def: EventDef, extra: TreeArgs): { args: TreeArgs; fail?: string } => {
    const args: { [k: string]: ArgValue } = { ...(def.args as { [k: string]: ArgValue }) };
    const taken = new Set<string>();
    for (const b of def.bindings) {
      if ('actor' in b) { args[b.param] = b.actor; taken.add(b.actor); continue; }
      const from = typeof b.near === 'string' ? positionOf(b.near) : b.near;
      if (from === undefined) return { args, fail: `query near unknown actor "${String(b.near)}"` };
      const found = [...procs.values()]
        .filter((p) => !taken.has(p.reg.id) && (b.tag === undefined || (p.reg.tags ?? []).includes(b.tag)) && (!b.idleOnly || p.claim === null))
        .map((p) => ({ id: p.reg.id, d: planarDistance(p.reg.position(), from) }))
        .sort((x, y) => x.d - y.d || (x.id < y.id ? -1 : 1));
      if (found.length < b.params.length) return { args, fail: `only ${found.length} of ${b.params.length} actors${b.tag !== undefined ? ` tagged "${b.tag}"` : ''} are free` };
      b.params.forEach((name, i) => { args[name] = found[i].id; taken.add(found[i].id); });
    }
    return { args: { ...args, ...extra } };
  };

  const startEvent = (input: EventDefInput, extra: TreeArgs = {}): string => {
    const def = EventDefSchema.parse(input);
    const id = `${def.id}#${++eventCount}`;
    const { args, fail } = resolve(def, extra);
    const tree = opts.library[def.tree];
    const participants = tree === undefined ? [] : Object.entries(tree.params).filter(([, p]) => p.type === 'actor')
      .map(([name, p]) => (Object.hasOwn(args, name) ? args[name] : p.default)).filter((v): v is string => typeof v === 'string');
    const ev: Ev = { id, def, args, participants: [...new Set(participants)], status: 'waiting', since: time, runner: null };
    events.push(ev);
    setEvent(ev, 'waiting');
    const unknown = ev.participants.find((a) => !procs.has(a));
    if (fail !== undefined || tree === undefined || unknown !== undefined) {
      const msg = fail ?? (tree === undefined ? `no tree "${def.tree}"` : `no actor "${String(unknown)}"`);
      diagnostics.push(diagnostic(unknown !== undefined && fail === undefined ? 'behavior/unknown-actor' : 'behavior/unbound-param', ['events', id], msg));
      finish(ev, 'failure', 'unbound');
    }
    return id;
  };

  const triggers: Triggers = createTriggers({ positionOf, actorIds: () => [...procs.keys()], tagsOf: (id) => procs.get(id)?.reg.tags ?? [], startEvent });

  /** The paper's protocol for one waiting event. */
  const tryClaim = (ev: Ev): void => {
    const ps = ev.participants.map((id) => procs.get(id) as Proc);
    const blocked = ps.some((p) => p.claim !== null && p.claim.def.priority >= ev.def.priority);
    if (blocked) {
      if (ev.def.onBusy === 'fail') finish(ev, 'failure', 'busy');
      else if (time - ev.since > ev.def.maxWait + 1e-9) finish(ev, 'failure', 'timeout');
      return;
    }
    for (const p of ps) {
      if (p.claim !== null) stop(p.claim, 'preempted');
      p.claim = ev;
      if (p.current?.kind === 'personal') p.current.runner.requestTermination();
    }
    setEvent(ev, 'preempting');
  };

  const tryStart = (ev: Ev): void => {
    const ps = ev.participants.map((id) => procs.get(id) as Proc);
    if (ps.some((p) => p.current !== null)) return;
    ev.runner = makeRunner(ev.def.tree, ev.id, ev.args, ev.participants[0], `behavior/event/${ev.id}`, ev.def.whileSitting);
    if (ev.runner === null) { finish(ev, 'failure', 'unbound'); return; }
    for (const p of ps) p.current = { kind: 'event', ev };
    setEvent(ev, 'running');
  };

  const stateOf = (p: Proc): ProcessState => {
    const c = p.current;
    if (c === null) return 'idle';
    if (c.kind === 'personal') return c.runner.status() === 'terminating' || p.claim !== null ? 'terminating' : 'running';
    return c.ev === p.claim && c.ev.ending === undefined ? 'inEvent' : 'terminating';
  };

  const tick = (clock: BehaviorClock): void => {
    time = clock.time;
    for (const p of procs.values()) p.reg.actor.tick({ time });
    triggers.evaluate(time);
    const order = events.filter((e) => e.status === 'waiting').sort((a, b) => b.def.priority - a.def.priority);
    for (const ev of order) if (ev.status === 'waiting') tryClaim(ev);
    for (const ev of events) if (ev.status === 'preempting') tryStart(ev);
    for (const p of procs.values()) {
      if (p.current !== null || p.claim !== null || p.personal === undefined) continue;
      const n = ++p.runs;
      const r = makeRunner(p.personal.tree, `${p.reg.id}/${p.personal.tree}`, p.personal.args ?? {}, p.reg.id, `behavior/personal/${p.reg.id}/${n}`);
      if (r !== null) p.current = { kind: 'personal', runner: r };
    }
    for (const p of procs.values()) {
      if (p.current?.kind !== 'personal') continue;
      const s = p.current.runner.tick(clock);
      if (s === 'success' || s === 'failure' || s === 'terminated') p.current = null;
    }
    for (const ev of events) {
      if (ev.status !== 'running' || ev.runner === null) continue;
      const s = ev.runner.tick(clock);
      if (s === 'success') finish(ev, 'success');
      else if (s === 'failure') finish(ev, 'failure', 'tree');
      else if (s === 'terminated') finish(ev, 'failure', ev.ending ?? 'preempted');
    }
    for (const p of procs.values()) {
      const s = stateOf(p);
      if (s !== p.state) {
        p.state = s;
        const c = p.current;
        const tree = c === null ? undefined : c.kind === 'personal' ? c.runner.treeId : c.ev.id;
        log.push({ kind: 'process', time, actor: p.reg.id, state: s, ...(tree !== undefined ? { tree } : {}) });
      }
    }
  };

  return {
    log, diagnostics,
    get time() { return time; },
    addActor(reg) {
      if (procs.has(reg.id)) throw new Error(`[scheduler] actor "${reg.id}" added twice`);
      procs.set(reg.id, { reg, personal: reg.personal, current: null, claim: null, runs: 0, state: 'idle' });
      actors.set(reg.id, reg.actor);
      log.push({ kind: 'process', time, actor: reg.id, state: 'idle' });
    },
    removeActor(id) {
      const p = procs.get(id);
      if (p === undefined) return;
      for (const a of adapters) a.detach(id);
      if (p.current?.kind === 'personal') { p.current.runner.requestTermination(); p.current.runner.tick({ time }); }
      procs.delete(id);
      actors.delete(id);
      for (const ev of events) if (ev.participants.includes(id)) stop(ev, 'removed');
      log.push({ kind: 'process', time, actor: id, state: 'removed' });
    },
    setPersonal(id, personal) {
      const p = procs.get(id);
      if (p === undefined) return;
      p.personal = personal;
      if (p.current?.kind === 'personal') p.current.runner.requestTermination();
    },
    startEvent,
    addTrigger: (def) => triggers.add(def),
    message: (name, data = {}) => triggers.message(name, data),
    tick,
    afterFrame(frame, t) { if (frame % 2 === 0) tick({ time: t }); },
    processState: (id) => procs.get(id)?.state,
    event(id) {
      const e = events.find((x) => x.id === id);
      return e === undefined ? undefined : { id: e.id, def: e.def, participants: e.participants, status: e.status, ...(e.reason !== undefined ? { reason: e.reason } : {}) };
    },
    snapshot: () => ({
      time,
      processes: [...procs.values()].map((p) => ({
        actor: p.reg.id, state: p.state, claim: p.claim?.id ?? null, personalRuns: p.runs,
        tree: p.current === null ? null : p.current.kind === 'personal' ? p.current.runner.treeId : p.current.ev.id,
        runner: p.current?.kind === 'personal' ? p.current.runner.snapshot() : null,
      })),
      events: events.map((e) => ({
        id: e.id, status: e.status, reason: e.reason ?? null, participants: [...e.participants], since: e.since,
        runner: e.runner !== null && e.status === 'running' ? e.runner.snapshot() : null,
      })),
    }),
    idleActors: () => [...procs.values()].filter((p) => p.claim === null).map((p) => p.reg.id),
  };
}

/** Ticks a scheduler `n` behavior ticks from tick `from` (for tests and tools without a world). */
export function runTicks(s: Scheduler, from: number, n: number): number {
  for (let i = from; i < from + n; i++) s.tick({ time: behaviorTickTime(i) });
  return from + n;
}
