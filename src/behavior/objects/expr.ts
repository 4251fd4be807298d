/**
 * The argument expressions of affordances: a literal stays as written; a string starting
 * with `$` is a reference `$root.name` (roots: object, seat, args). checkReference says
 * whether a reference can resolve for an object and affordance; resolveArgs computes the
 * values at a state's start. Object points are given in the object's frame and come out in
 * world metres; a seat's `approach` is `seatBack` in front of the seat point on the floor,
 * `ahead` 20 m further along the seat's heading (a Face target far enough that
 * where the walk stopped hardly changes the direction).
 */
import type { SmartObject } from './schema.ts';

/** Metres from a seat's approach spot to its `ahead` point. */
export const AHEAD = 20;

/** The names a `$seat.` reference may take. */
export const SEAT_FIELDS = ['point', 'approach', 'ahead', 'heading'] as const;

/** A seat in world terms. */
export interface SeatPlace {
  readonly point: readonly [number, number, number];
  readonly approach: readonly [number, number, number];
  readonly ahead: readonly [number, number, number];
  readonly heading: number;
}

/** An object-frame point in world metres. */
export function toWorld(o: SmartObject, p: readonly number[]): [number, number, number] {
  const c = Math.cos(o.heading), s = Math.sin(o.heading);
  return [o.position[0] + c * p[0] + s * p[2], o.position[1] + p[1], o.position[2] - s * p[0] + c * p[2]];
}

/** The seats of an object (one above the position when it lists none). */
export function seatCount(o: SmartObject): number {
  return o.seats?.length ?? 1;
}

/** Seat `i` in world terms. */
export function seatPlace(o: SmartObject, i: number): SeatPlace {
  const seat = o.seats?.[i] ?? { offset: [0, o.seatHeight, 0] as const, heading: 0 };
  const point = toWorld(o, seat.offset);
  const h = o.heading + seat.heading;
  const fx = Math.sin(h), fz = Math.cos(h);
  const floor = point[1] - o.seatHeight;
  const approach: [number, number, number] = [point[0] + fx * o.seatBack, floor, point[2] + fz * o.seatBack];
  return { point, approach, ahead: [approach[0] + AHEAD * fx, floor, approach[2] + AHEAD * fz], heading: h };
}

/** A reference split into root and name, or null for a literal. */
export function parseReference(v: unknown): { root: string; name: string } | null {
  if (typeof v !== 'string' || !v.startsWith('$')) return null;
  const dot = v.indexOf('.');
  return dot < 0 ? { root: v.slice(1), name: '' } : { root: v.slice(1, dot), name: v.slice(dot + 1) };
}

/** Why a reference cannot resolve, or null when it can (args are checked at the start). */
export function checkReference(o: SmartObject, reservesSeat: boolean, v: unknown): string | null {
  const r = parseReference(v);
  if (r === null) return null;
  if (r.root === 'object') {
    if (r.name === 'position' || r.name === 'heading' || Object.hasOwn(o.points, r.name) || Object.hasOwn(o.state, r.name)) return null;
    return `"${String(v)}": the object has no point or state "${r.name}"`;
  }
  if (r.root === 'seat') {
    if (!reservesSeat) return `"${String(v)}": the affordance reserves no seat`;
    return (SEAT_FIELDS as readonly string[]).includes(r.name) ? null : `"${String(v)}": a seat has ${SEAT_FIELDS.join(', ')}`;
  }
  if (r.root === 'args') return r.name.length > 0 ? null : `"${String(v)}": $args needs a name`;
  return `"${String(v)}": a reference starts with $object, $seat or $args`;
}

/** Resolves one state's arguments; returns the name of a missing `$args` entry when one is missing. */
export function resolveArgs(
  o: SmartObject, seat: SeatPlace | null, callArgs: Readonly<Record<string, unknown>>, args: Readonly<Record<string, unknown>>,
): { values: Record<string, unknown>; missing: string | null } {
  const values: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(args)) {
    const r = parseReference(v);
    if (r === null) { values[k] = v; continue; }
    if (r.root === 'object') {
      values[k] = r.name === 'position' ? [...o.position] : r.name === 'heading' ? o.heading
        : Object.hasOwn(o.points, r.name) ? toWorld(o, o.points[r.name]) : o.state[r.name];
    } else if (r.root === 'seat' && seat !== null) {
      const f = seat[r.name as (typeof SEAT_FIELDS)[number]];
      values[k] = typeof f === 'number' ? f : [...f];
    } else if (r.root === 'args' && Object.hasOwn(callArgs, r.name)) values[k] = callArgs[r.name];
    else return { values, missing: r.name };
  }
  return { values, missing: null };
}
