/**
 * The broadcast a choreographer makes when it plays through one of a clip's named events
 * (footstep, grab, release, ...): `clipEvent` { clip, event, time, choreographer }. Built
 * once per clip at bind time, so broadcasting one per frame allocates nothing.
 */
import type { ClipEvent } from '../clip/index.ts';
import type { Message } from './choreographer.ts';

/** A clip event broadcast. */
export interface ClipEventMessage extends Message {
  readonly type: 'clipEvent';
  readonly data: { readonly clip: string; readonly event: string; readonly time: number; readonly choreographer: string };
}

/** One message per event of the clip `clip`, in its order, from the choreographer `choreographer`. Bind-time. */
export function clipEventMessages(clip: string, events: readonly ClipEvent[] | undefined, choreographer: string): ClipEventMessage[] {
  return (events ?? []).map((e) => ({ type: 'clipEvent', data: { clip, event: e.name, time: e.time, choreographer } }));
}
