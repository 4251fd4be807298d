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
  /** True when nothing was sent last frame and nothing waits: the frame has nothing to deliver. */
  isIdle(): boolean;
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
  return new DoubleBufferedBus();
}

const emptyQueue = <T>(): Queue<T> => ({ items: [], count: 0 });

/** The bus as a class, so all coordinators share its methods (monomorphic, optimized once). */
class DoubleBufferedBus implements MessageBus {
  private nextTargets: Queue<number> = emptyQueue();
  private nextMessages: Queue<Message> = emptyQueue();
  private nextBroadcasts: Queue<Message> = emptyQueue();
  private curTargets: Queue<number> = emptyQueue();
  private curMessages: Queue<Message> = emptyQueue();
  private curBroadcasts: Queue<Message> = emptyQueue();
  private listeners: readonly ((message: Message) => void)[] = [];

  queue(target: number, message: Message): void {
    push(this.nextTargets, target);
    push(this.nextMessages, message);
  }

  broadcast(message: Message): void {
    push(this.nextBroadcasts, message);
  }

  beginFrame(): void {
    const t = this.curTargets, m = this.curMessages, b = this.curBroadcasts;
    this.curTargets = this.nextTargets;
    this.curMessages = this.nextMessages;
    this.curBroadcasts = this.nextBroadcasts;
    t.count = 0; m.count = 0; b.count = 0;
    this.nextTargets = t;
    this.nextMessages = m;
    this.nextBroadcasts = b;
  }

  isIdle(): boolean {
    return this.nextTargets.count === 0 && this.nextBroadcasts.count === 0
      && this.curTargets.count === 0 && this.curBroadcasts.count === 0;
  }

  nPending(): number {
    return this.curTargets.count;
  }

  pendingTarget(i: number): number {
    return this.curTargets.items[i];
  }

  pendingMessage(i: number): Message {
    return this.curMessages.items[i];
  }

  nDelivering(): number {
    return this.curBroadcasts.count;
  }

  delivering(i: number): Message {
    return this.curBroadcasts.items[i];
  }

  notify(message: Message): void {
    const ls = this.listeners;
    for (let i = 0; i < ls.length; i++) ls[i](message);
  }

  subscribe(listener: (message: Message) => void): () => void {
    this.listeners = [...this.listeners, listener];
    return () => {
      this.listeners = this.listeners.filter((l) => l !== listener);
    };
  }

  snapshot(): { pending: { to: number; message: Message }[]; broadcasts: Message[] } {
    const { nextTargets, nextMessages, nextBroadcasts } = this;
    return {
      pending: nextTargets.items.slice(0, nextTargets.count).map((to, i) => ({ to, message: structuredClone(nextMessages.items[i]) })),
      broadcasts: nextBroadcasts.items.slice(0, nextBroadcasts.count).map((m) => structuredClone(m)),
    };
  }

  restore(s: { pending: readonly { to: number; message: Message }[]; broadcasts: readonly Message[] }): void {
    this.nextTargets.count = 0;
    this.nextMessages.count = 0;
    this.nextBroadcasts.count = 0;
    for (const p of s.pending) {
      push(this.nextTargets, p.to);
      push(this.nextMessages, structuredClone(p.message));
    }
    for (const m of s.broadcasts) push(this.nextBroadcasts, structuredClone(m));
  }
}
