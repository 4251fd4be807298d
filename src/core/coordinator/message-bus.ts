/**
 * A coordinator's message bus: direct messages (to one choreographer) and broadcasts (to all,
 * and to outside listeners), double-buffered so that what is sent during frame f is
 * delivered at the start of frame f + 1, in the order it was sent.
 *
 * Queues are arrays with a separate count that never shrink, so steady-state traffic does
 * not allocate (setting `length = 0` would free their backing stores every frame).
 */
import type { Message } from './choreographer.ts';

/** The bus; the coordinator drives it, choreographers only broadcast. */
export interface MessageBus {
  /** Queues a direct message for choreographer `target` (plan index). */
  queue(target: number, message: Message): void;
  /** Publishes a broadcast for the next frame. */
  broadcast(message: Message): void;
  /** Makes last frame's messages deliverable and starts collecting this frame's. Allocates: no. */
  beginFrame(): void;
  nPending(): number;
  pendingTarget(i: number): number;
  pendingMessage(i: number): Message;
  nDelivering(): number;
  delivering(i: number): Message;
  /** Hands a delivered broadcast to every outside listener. */
  notify(message: Message): void;
  subscribe(listener: (message: Message) => void): () => void;
  /** Messages made but not yet delivered, as plain data. */
  snapshot(): { pending: { to: number; message: Message }[]; broadcasts: Message[] };
  restore(s: { pending: readonly { to: number; message: Message }[]; broadcasts: readonly Message[] }): void;
}

/** A growable queue with a count; slots are reused, never freed. */
interface Queue<T> {
  items: T[];
  count: number;
}

function push<T>(q: Queue<T>, item: T): void {
  if (q.count < q.items.length) q.items[q.count] = item;
  else q.items.push(item);
  q.count++;
}

/** Creates an empty bus. */
export function createMessageBus(): MessageBus {
  let nextTargets: Queue<number> = { items: [], count: 0 };
  let nextMessages: Queue<Message> = { items: [], count: 0 };
  let nextBroadcasts: Queue<Message> = { items: [], count: 0 };
  let curTargets: Queue<number> = { items: [], count: 0 };
  let curMessages: Queue<Message> = { items: [], count: 0 };
  let curBroadcasts: Queue<Message> = { items: [], count: 0 };
  let listeners: readonly ((message: Message) => void)[] = [];
  return {
    queue(target, message) {
      push(nextTargets, target);
      push(nextMessages, message);
    },
    broadcast(message) {
      push(nextBroadcasts, message);
    },
    beginFrame() {
      const t = curTargets, m = curMessages, b = curBroadcasts;
      curTargets = nextTargets; curMessages = nextMessages; curBroadcasts = nextBroadcasts;
      t.count = 0; m.count = 0; b.count = 0;
      nextTargets = t; nextMessages = m; nextBroadcasts = b;
    },
    nPending: () => curTargets.count,
    pendingTarget: (i) => curTargets.items[i],
    pendingMessage: (i) => curMessages.items[i],
    nDelivering: () => curBroadcasts.count,
    delivering: (i) => curBroadcasts.items[i],
    notify(message) {
      const ls = listeners;
      for (let i = 0; i < ls.length; i++) ls[i](message);
    },
    subscribe(listener) {
      listeners = [...listeners, listener];
      return () => {
        listeners = listeners.filter((l) => l !== listener);
      };
    },
    snapshot() {
      return {
        pending: nextTargets.items.slice(0, nextTargets.count).map((to, i) => ({ to, message: structuredClone(nextMessages.items[i]) })),
        broadcasts: nextBroadcasts.items.slice(0, nextBroadcasts.count).map((m) => structuredClone(m)),
      };
    },
    restore(s) {
      nextTargets.count = 0; nextMessages.count = 0; nextBroadcasts.count = 0;
      for (const p of s.pending) {
        push(nextTargets, p.to);
        push(nextMessages, structuredClone(p.message));
      }
      for (const m of s.broadcasts) push(nextBroadcasts, structuredClone(m));
    },
  };
}
