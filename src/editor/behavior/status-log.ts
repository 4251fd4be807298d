/**
 * The monitor's reading of the scheduler's log (src/behavior/scheduler: `scheduler.log`).
 * The log is time-ordered and holds, per tree instance (`actor/treeId` for a personal tree,
 * `eventId#n` for an event), one entry per node status change (`{ time, tree, path, status }`,
 * path = 'root/0/1'), plus `{ kind: 'process', actor, state, tree? }` and
 * `{ kind: 'event', event, status, reason? }` transitions. `statusAt` replays it up to a
 * time: each node's latest status (`halted` shown as idle), a restarted tree (its root
 * reporting again after it ended) starting from idle. Pure; the log is only read.
 */
import type { EventFailure, EventStatus, ProcessState, SchedulerLogEntry } from '../../behavior/scheduler/index.ts';
import type { StatusLogEntry } from '../../behavior/tree/index.ts';
import type { DisplayStatus } from './flow-types.ts';
import { parentKey } from './tree-paths.ts';

/** Node statuses of one tree instance by node key. */
export type NodeStatusMap = { readonly [key: string]: DisplayStatus };

/** Node statuses of every tree instance the log has seen by then. */
export type InstanceStatuses = { readonly [instance: string]: NodeStatusMap };

/** Whether a log entry is a node status change. */
export function isNodeEntry(e: SchedulerLogEntry): e is StatusLogEntry {
  return !('kind' in e);
}

/** The number of entries with a time at or before `time` (binary search; the log is time-ordered). */
export function entriesUpTo(log: readonly { readonly time: number }[], time: number): number {
  let lo = 0, hi = log.length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (log[mid].time <= time) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

const isActive = (s: string | undefined): boolean => s === 'running' || s === 'halting';

/** Every node's status in every instance at simulated time `time` (seconds), entries at `time` included. */
export function statusAt(log: readonly SchedulerLogEntry[], time: number): InstanceStatuses {
  const n = entriesUpTo(log, time);
  const seen = new Map<string, Map<string, { status: StatusLogEntry['status']; time: number }>>();
  for (let i = 0; i < n; i++) {
    const e = log[i];
    if (!isNodeEntry(e)) continue;
    let nodes = seen.get(e.tree);
    if (nodes === undefined) seen.set(e.tree, (nodes = new Map()));
    // A root reporting while not running starts a fresh run (a restarted personal tree); the
    // children it ticked in that same tick were logged just before it, so they stay.
    const startsRun = e.path === 'root' && e.status !== 'halting' && e.status !== 'halted' && !isActive(nodes.get('root')?.status);
    if (startsRun) {
      for (const [k, v] of nodes) if (v.time < e.time) nodes.delete(k);
    }
    nodes.set(e.path, { status: e.status, time: e.time });
  }
  const out: { [instance: string]: { [key: string]: DisplayStatus } } = {};
  for (const [instance, nodes] of seen) {
    const m: { [key: string]: DisplayStatus } = {};
    for (const [k, v] of nodes) m[k] = v.status === 'halted' ? 'idle' : v.status;
    out[instance] = m;
  }
  return out;
}

/**
 * The running path: every running (or halting) node whose ancestors up to the root all
 * run too, as node keys in document order. A parallel node gives a branching path.
 */
export function runningPath(statuses: NodeStatusMap): string[] {
  const on = (key: string): boolean => {
    for (let k: string | null = key; k !== null; k = parentKey(k)) if (!isActive(statuses[k])) return false;
    return true;
  };
  return Object.keys(statuses).filter(on).sort(compareKeys);
}

/** Orders node keys depth first in document order ('root' < 'root/0' < 'root/0/3' < 'root/1'). */
export function compareKeys(a: string, b: string): number {
  const pa = a.split('/'), pb = b.split('/');
  for (let i = 1; i < Math.min(pa.length, pb.length); i++) {
    const d = Number(pa[i]) - Number(pb[i]);
    if (d !== 0) return d;
  }
  return pa.length - pb.length;
}

/** The statuses under a subtree call, re-keyed as the callee's own ('<call>/0/...' -> 'root/...'). */
export function calleeStatuses(statuses: NodeStatusMap, callKey: string): NodeStatusMap {
  const prefix = `${callKey}/0`;
  const out: { [key: string]: DisplayStatus } = {};
  for (const k of Object.keys(statuses)) {
    if (k === prefix) out.root = statuses[k];
    else if (k.startsWith(`${prefix}/`)) out[`root${k.slice(prefix.length)}`] = statuses[k];
  }
  return out;
}

/** One character at a time: its process state, the tree instance it runs and the event it is in. */
export interface ActorMonitorState {
  readonly actor: string;
  readonly state: ProcessState;
  /** The tree instance it runs ('ann/wander', 'conversation#1'), or null. */
  readonly instance: string | null;
  /** The event it is in or winding down for (an event instance id), or null. */
  readonly event: string | null;
  /** When it entered this state, seconds. */
  readonly since: number;
}

/** One event instance at a time. */
export interface EventMonitorState {
  readonly id: string;
  readonly status: EventStatus;
  readonly reason?: EventFailure;
  readonly since: number;
}

/** Every event instance's status at `time`, in the order they were started. */
export function eventsAt(log: readonly SchedulerLogEntry[], time: number): EventMonitorState[] {
  const n = entriesUpTo(log, time);
  const out = new Map<string, EventMonitorState>();
  for (let i = 0; i < n; i++) {
    const e = log[i];
    if (!('kind' in e) || e.kind !== 'event') continue;
    out.set(e.event, { id: e.event, status: e.status, since: e.time, ...(e.reason !== undefined ? { reason: e.reason } : {}) });
  }
  return [...out.values()];
}

/** Every character's state at `time`, in the order they were added. */
export function actorsAt(log: readonly SchedulerLogEntry[], time: number): ActorMonitorState[] {
  const n = entriesUpTo(log, time);
  const events = new Set<string>();
  const out = new Map<string, ActorMonitorState>();
  for (let i = 0; i < n; i++) {
    const e = log[i];
    if (!('kind' in e)) continue;
    if (e.kind === 'event') { events.add(e.event); continue; }
    const instance = e.tree ?? null;
    const prev = out.get(e.actor);
    out.set(e.actor, {
      actor: e.actor, state: e.state, instance,
      event: instance !== null && events.has(instance) ? instance : null,
      since: prev !== undefined && prev.state === e.state ? prev.since : e.time,
    });
  }
  return [...out.values()];
}

/** A tree instance the log ran. */
export interface TreeInstance {
  readonly instance: string;
  readonly kind: 'personal' | 'event';
  /** The owner of a personal tree. */
  readonly actor?: string;
  /** The event definition id of an event instance. */
  readonly eventDef?: string;
}

/**
 * The instances of tree `treeId` in the log, in order of first appearance: personal ones
 * (`actor/treeId` for an actor the log knows) and events whose definition runs the tree
 * (`eventTree(eventDefId)` gives the tree of an event definition).
 */
export function instancesOfTree(log: readonly SchedulerLogEntry[], treeId: string, eventTree: (eventDefId: string) => string | undefined): TreeInstance[] {
  const actors = new Set<string>();
  const events = new Set<string>();
  const out = new Map<string, TreeInstance>();
  for (const e of log) {
    if ('kind' in e) {
      if (e.kind === 'process') actors.add(e.actor);
      else events.add(e.event);
      continue;
    }
    if (out.has(e.tree)) continue;
    const hash = e.tree.lastIndexOf('#');
    if (events.has(e.tree) && hash > 0) {
      const def = e.tree.slice(0, hash);
      if (eventTree(def) === treeId) out.set(e.tree, { instance: e.tree, kind: 'event', eventDef: def });
      continue;
    }
    const actor = e.tree.endsWith(`/${treeId}`) ? e.tree.slice(0, -treeId.length - 1) : null;
    if (actor !== null && actors.has(actor)) out.set(e.tree, { instance: e.tree, kind: 'personal', actor });
  }
  return [...out.values()];
}

/** The times of the log's first and last entries (0, 0 when empty). */
export function logSpan(log: readonly { readonly time: number }[]): { start: number; end: number } {
  return log.length === 0 ? { start: 0, end: 0 } : { start: log[0].time, end: log[log.length - 1].time };
}

/** The distinct times at which something changed (of one instance, when given), ascending. */
export function changeTimes(log: readonly SchedulerLogEntry[], instance?: string): number[] {
  const out: number[] = [];
  for (const e of log) {
    if (instance !== undefined && (!isNodeEntry(e) || e.tree !== instance)) continue;
    if (out.length === 0 || out[out.length - 1] !== e.time) out.push(e.time);
  }
  return out;
}
