/**
 * The time slider's model: the span it covers, the step (one behavior tick), the previous
 * and next times something changed (to step from change to change), and markers for the
 * event transitions (an event waiting, running, succeeding or failing) along the track.
 */
import type { SchedulerLogEntry } from '../../behavior/scheduler/index.ts';
import { BEHAVIOR_HZ } from '../../behavior/tree/index.ts';

/** One behavior tick, seconds: the slider's step. */
export const TIMELINE_STEP = 1 / BEHAVIOR_HZ;

/** A marker on the track. */
export interface TimelineMarker {
  readonly time: number;
  /** 0 at the start of the span, 1 at its end. */
  readonly at: number;
  readonly event: string;
  readonly status: string;
  readonly label: string;
}

/** The latest change time strictly before `time` (or the first time when there is none). */
export function previousChange(times: readonly number[], time: number): number | null {
  let out: number | null = null;
  for (const t of times) {
    if (t < time - 1e-9) out = t;
    else break;
  }
  return out ?? (times.length > 0 ? times[0] : null);
}

/** The earliest change time strictly after `time` (or the last time when there is none). */
export function nextChange(times: readonly number[], time: number): number | null {
  for (const t of times) if (t > time + 1e-9) return t;
  return times.length > 0 ? times[times.length - 1] : null;
}

/** Where `time` lies in the span, 0..1 (0 for an empty span). */
export function spanFraction(time: number, span: { start: number; end: number }): number {
  const len = span.end - span.start;
  return len <= 0 ? 0 : Math.max(0, Math.min(1, (time - span.start) / len));
}

/** The event transitions of a log as markers over its span. */
export function timelineMarkers(log: readonly SchedulerLogEntry[], span: { start: number; end: number }): TimelineMarker[] {
  const out: TimelineMarker[] = [];
  for (const e of log) {
    if (!('kind' in e) || e.kind !== 'event') continue;
    const reason = e.reason !== undefined ? ` (${e.reason})` : '';
    out.push({ time: e.time, at: spanFraction(e.time, span), event: e.event, status: e.status, label: `${e.event} ${e.status}${reason} at ${e.time.toFixed(2)} s` });
  }
  return out;
}
