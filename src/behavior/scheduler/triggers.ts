/**
 * Triggers that start events (the scheduler evaluates them once per behavior tick, after the
 * actors and before the event protocol): at a time; when an actor enters an x/z box (an
 * actor inside at the first evaluation counts as entering); when two actors come within a
 * distance (again on each new approach when `repeat`); on a message queued with
 * `message(name, data)`, seen on the next tick. Firing binds the entering or meeting actors
 * to the params the trigger names.
 */
import type { ArgValue, TreeArgs } from '../tree/index.ts';
import { inRegion, planarDistance, TriggerSchema, type EventDefInput, type TriggerDef, type TriggerDefInput } from './event.ts';

export interface TriggerHost {
  positionOf(id: string): readonly number[] | undefined;
  actorIds(): string[];
  tagsOf(id: string): readonly string[];
  startEvent(def: EventDefInput, extra?: TreeArgs): string;
}

export interface Triggers {
  add(def: TriggerDefInput): void;
  message(name: string, data: { readonly [k: string]: ArgValue }): void;
  evaluate(time: number): void;
  /** The event ids each trigger started, by trigger id. */
  readonly fired: ReadonlyMap<string, readonly string[]>;
}

interface Live { def: TriggerDef; inside: Set<string>; near: boolean }

/** Builds the trigger set of one scheduler. */
export function createTriggers(host: TriggerHost): Triggers {
  const live: Live[] = [];
  const queue: { name: string; data: { readonly [k: string]: ArgValue } }[] = [];
  const fired = new Map<string, string[]>();
  const fire = (t: Live, extra: TreeArgs): void => {
    const list = fired.get(t.def.id) ?? [];
    if (list.length > 0 && !t.def.repeat) return;
    list.push(host.startEvent(t.def.event, extra));
    fired.set(t.def.id, list);
  };
  return {
    fired,
    add(def) { live.push({ def: TriggerSchema.parse(def), inside: new Set(), near: false }); },
    message(name, data) { queue.push({ name, data }); },
    evaluate(time) {
      const messages = queue.splice(0, queue.length);
      for (const t of live) {
        const d = t.def;
        if (d.kind === 'time') { if (!fired.has(d.id) && time >= d.at - 1e-9) fire(t, {}); continue; }
        if (d.kind === 'message') {
          for (const m of messages) if (m.name === d.name) fire(t, d.dataAsArgs ? m.data : {});
          continue;
        }
        if (d.kind === 'region') {
          for (const id of host.actorIds()) {
            if (d.tag !== undefined && !host.tagsOf(id).includes(d.tag)) continue;
            const p = host.positionOf(id);
            const now = p !== undefined && inRegion(p, d.min, d.max);
            if (now && !t.inside.has(id)) { t.inside.add(id); fire(t, d.bindEntering !== undefined ? { [d.bindEntering]: id } : {}); }
            else if (!now) t.inside.delete(id);
          }
          continue;
        }
        const pa = host.positionOf(d.a), pb = host.positionOf(d.b);
        const near = pa !== undefined && pb !== undefined && planarDistance(pa, pb) <= d.distance;
        if (near && !t.near) {
          const extra: { [k: string]: ArgValue } = {};
          if (d.bindA !== undefined) extra[d.bindA] = d.a;
          if (d.bindB !== undefined) extra[d.bindB] = d.b;
          fire(t, extra);
        }
        t.near = near;
      }
    },
  };
}
