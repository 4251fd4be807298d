/**
 * A binary min-heap of timed items, the one queue for anything delivered later (STYLE.md:
 * no ad-hoc delayed-message queues). Order, first out first:
 *   1. earlier `time` (seconds of simulated time);
 *   2. at equal time, LARGER `priority` (as event priorities: a priority-5 event beats a
 *      priority-1 event scheduled for the same instant);
 *   3. at equal time and priority, earlier insertion (FIFO), by a sequence counter.
 * The key is total, so the pop order is fully determined by the pushes: no dependence on
 * heap layout or engine.
 *
 * Storage is four parallel arrays (times, priorities, sequences, items), so a push does
 * not allocate an entry object; arrays grow amortised.
 */

/** One pending item in plain form, from {@link EventHeap.snapshot}. */
export interface EventHeapEntry<T> {
  time: number;
  priority: number;
  sequence: number;
  item: T;
}

/**
 * The heap's state as data: its entries in pop order and the next sequence number. Items
 * are held by reference; the snapshot is plain data only when the items are.
 */
export interface EventHeapSnapshot<T> {
  entries: EventHeapEntry<T>[];
  nextSequence: number;
}

/** A heap of items keyed by (time, priority, sequence); see the file header for the order. */
export interface EventHeap<T> {
  /** How many items are pending. */
  readonly size: number;
  /**
   * Schedules `item` at `time` seconds with `priority` (larger first at equal time).
   * Throws on a NaN time or priority. Allocates: no (amortised array growth).
   */
  push(time: number, priority: number, item: T): void;
  /** The next item, or undefined when empty. Allocates: no. */
  peek(): T | undefined;
  /** The next item's time, or Infinity when empty. Allocates: no. */
  peekTime(): number;
  /** Removes and returns the next item, or undefined when empty. Allocates: no. */
  pop(): T | undefined;
  /**
   * Pops every item with `time <= now`, in order, appending them to `out` (not cleared).
   * Returns how many were appended. Allocates: no beyond `out`'s growth.
   */
  popDue(now: number, out: T[]): number;
  /** Removes everything and restarts the sequence counter. */
  clear(): void;
  /** The pending entries in pop order, and the sequence counter. Allocates: yes. */
  snapshot(): EventHeapSnapshot<T>;
  /**
   * Replaces the contents with a snapshot's. Throws, leaving the heap unchanged, on NaN keys,
   * or sequences that repeat or are not below `nextSequence`.
   */
  restore(s: EventHeapSnapshot<T>): void;
}

class BinaryEventHeap<T> implements EventHeap<T> {
  private readonly times: number[] = [];
  private readonly priorities: number[] = [];
  private readonly sequences: number[] = [];
  private readonly items: T[] = [];
  private nextSequence = 0;

  get size(): number {
    return this.times.length;
  }

  /** True when entry i pops before entry j. */
  private before(i: number, j: number): boolean {
    const ti = this.times[i], tj = this.times[j];
    if (ti !== tj) return ti < tj;
    const pi = this.priorities[i], pj = this.priorities[j];
    if (pi !== pj) return pi > pj;
    return this.sequences[i] < this.sequences[j];
  }

  private swap(i: number, j: number): void {
    const t = this.times, p = this.priorities, s = this.sequences, it = this.items;
    const tt = t[i]; t[i] = t[j]; t[j] = tt;
    const pp = p[i]; p[i] = p[j]; p[j] = pp;
    const ss = s[i]; s[i] = s[j]; s[j] = ss;
    const ii = it[i]; it[i] = it[j]; it[j] = ii;
  }

  private siftUp(i: number): void {
    while (i > 0) {
      const parent = (i - 1) >> 1;
      if (!this.before(i, parent)) return;
      this.swap(i, parent);
      i = parent;
    }
  }

  private siftDown(i: number): void {
    const n = this.times.length;
    for (;;) {
      const l = 2 * i + 1;
      if (l >= n) return;
      const r = l + 1;
      const child = r < n && this.before(r, l) ? r : l;
      if (!this.before(child, i)) return;
      this.swap(i, child);
      i = child;
    }
  }

  private insert(time: number, priority: number, sequence: number, item: T): void {
    if (time !== time || priority !== priority) {
      throw new Error(`[world] event-heap keys must not be NaN (time ${time}, priority ${priority})`);
    }
    this.times.push(time);
    this.priorities.push(priority);
    this.sequences.push(sequence);
    this.items.push(item);
    this.siftUp(this.times.length - 1);
  }

  push(time: number, priority: number, item: T): void {
    this.insert(time, priority, this.nextSequence, item);
    this.nextSequence++;
  }

  peek(): T | undefined {
    return this.times.length > 0 ? this.items[0] : undefined;
  }

  peekTime(): number {
    return this.times.length > 0 ? this.times[0] : Infinity;
  }

  pop(): T | undefined {
    const n = this.times.length;
    if (n === 0) return undefined;
    const top = this.items[0];
    const last = n - 1;
    if (last > 0) this.swap(0, last);
    this.times.pop();
    this.priorities.pop();
    this.sequences.pop();
    this.items.pop();
    if (last > 0) this.siftDown(0);
    return top;
  }

  popDue(now: number, out: T[]): number {
    let count = 0;
    while (this.times.length > 0 && this.times[0] <= now) {
      out.push(this.pop() as T);
      count++;
    }
    return count;
  }

  clear(): void {
    this.times.length = 0;
    this.priorities.length = 0;
    this.sequences.length = 0;
    this.items.length = 0;
    this.nextSequence = 0;
  }

  snapshot(): EventHeapSnapshot<T> {
    const order: number[] = [];
    for (let i = 0; i < this.times.length; i++) order.push(i);
    order.sort((a, b) => (this.before(a, b) ? -1 : this.before(b, a) ? 1 : 0));
    const entries: EventHeapEntry<T>[] = [];
    for (let k = 0; k < order.length; k++) {
      const i = order[k];
      entries.push({ time: this.times[i], priority: this.priorities[i], sequence: this.sequences[i], item: this.items[i] });
    }
    return { entries, nextSequence: this.nextSequence };
  }

  restore(s: EventHeapSnapshot<T>): void {
    // Validate everything first, so a bad snapshot leaves the heap as it was.
    if (!Number.isInteger(s.nextSequence) || s.nextSequence < 0) {
      throw new Error(`[world] event-heap snapshot has a bad nextSequence: ${s.nextSequence}`);
    }
    const seen = new Set<number>();
    for (let k = 0; k < s.entries.length; k++) {
      const e = s.entries[k];
      if (!Number.isInteger(e.sequence) || e.sequence < 0 || e.sequence >= s.nextSequence || seen.has(e.sequence)) {
        throw new Error(`[world] event-heap snapshot entry ${k} has a bad or repeated sequence: ${e.sequence}`);
      }
      if (e.time !== e.time || e.priority !== e.priority) {
        throw new Error(`[world] event-heap snapshot entry ${k} has a NaN key`);
      }
      seen.add(e.sequence);
    }
    this.clear();
    for (let k = 0; k < s.entries.length; k++) {
      const e = s.entries[k];
      this.insert(e.time, e.priority, e.sequence, e.item);
    }
    this.nextSequence = s.nextSequence;
  }
}

/** An empty event heap; see {@link EventHeap} for the order. */
export function createEventHeap<T>(): EventHeap<T> {
  return new BinaryEventHeap<T>();
}
