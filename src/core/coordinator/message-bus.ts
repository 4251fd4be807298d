/**
 * A coordinator's message bus: direct messages (to one choreographer) and broadcasts (to all,
 * and to outside listeners), double-buffered so that what is sent during frame f is
 * delivered at the start of frame f + 1, in the order it was sent.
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

/** Creates an empty bus. */
export function createMessageBus(): MessageBus {
  let nextTargets: number[] = [], nextMessages: Message[] = [], nextBroadcasts: Message[] = [];
  let curTargets: number[] = [], curMessages: Message[] = [], curBroadcasts: Message[] = [];
  const listeners = new Set<(message: Message) => void>();
  return {
    queue(target, message) {
      nextTargets.push(target);
      nextMessages.push(message);
    },
    broadcast(message) {
      nextBroadcasts.push(message);
    },
    beginFrame() {
      const t = curTargets, m = curMessages, b = curBroadcasts;
      curTargets = nextTargets; curMessages = nextMessages; curBroadcasts = nextBroadcasts;
      t.length = 0; m.length = 0; b.length = 0;
      nextTargets = t; nextMessages = m; nextBroadcasts = b;
    },
    nPending: () => curTargets.length,
    pendingTarget: (i) => curTargets[i],
    pendingMessage: (i) => curMessages[i],
    nDelivering: () => curBroadcasts.length,
    delivering: (i) => curBroadcasts[i],
    notify(message) {
      for (const l of listeners) l(message);
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => {
        listeners.delete(listener);
      };
    },
    snapshot() {
      return {
        pending: nextTargets.map((to, i) => ({ to, message: structuredClone(nextMessages[i]) })),
        broadcasts: nextBroadcasts.map((m) => structuredClone(m)),
      };
    },
    restore(s) {
      nextTargets.length = 0; nextMessages.length = 0; nextBroadcasts.length = 0;
      for (const p of s.pending) { nextTargets.push(p.to); nextMessages.push(structuredClone(p.message)); }
      for (const m of s.broadcasts) nextBroadcasts.push(structuredClone(m));
    },
  };
}
