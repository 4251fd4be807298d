import { describe, expect, it } from 'vitest';
import { createEventHeap, type EventHeap } from '../../../src/core/world/event-heap.ts';
import { createRng } from '../../../src/core/world/rng.ts';

interface Rec { time: number; priority: number; seq: number }

/** Pop order by the documented key: time up, priority down, insertion up. */
function byKey(a: Rec, b: Rec): number {
  return a.time - b.time || b.priority - a.priority || a.seq - b.seq;
}

/** Pops everything left in `heap`. */
function drain<T>(heap: EventHeap<T>): T[] {
  const out: T[] = [];
  while (heap.size > 0) out.push(heap.pop() as T);
  return out;
}

describe('createEventHeap', () => {
  it('pops earlier times first', () => {
    const heap = createEventHeap<string>();
    heap.push(3, 0, 'c');
    heap.push(1, 0, 'a');
    heap.push(2, 0, 'b');
    expect(drain(heap)).toEqual(['a', 'b', 'c']);
  });

  it('pops the larger priority first at equal time, whatever the insertion order', () => {
    const heap = createEventHeap<string>();
    heap.push(1, 1, 'low');
    heap.push(1, 5, 'high');
    heap.push(0.5, -10, 'earlier');
    heap.push(1, 3, 'mid');
    expect(drain(heap)).toEqual(['earlier', 'high', 'mid', 'low']);
  });

  it('pops in insertion order at equal time and priority', () => {
    const heap = createEventHeap<number>();
    for (let i = 0; i < 50; i++) heap.push(2, 1, i);
    expect(drain(heap)).toEqual(Array.from({ length: 50 }, (_, i) => i));
  });

  it('peeks without removing and reports size, and returns undefined when empty', () => {
    const heap = createEventHeap<string>();
    expect(heap.peek()).toBeUndefined();
    expect(heap.pop()).toBeUndefined();
    expect(heap.peekTime()).toBe(Infinity);
    heap.push(4, 0, 'x');
    heap.push(2, 0, 'y');
    expect(heap.peek()).toBe('y');
    expect(heap.peekTime()).toBe(2);
    expect(heap.size).toBe(2);
    expect(heap.pop()).toBe('y');
    expect(heap.size).toBe(1);
  });

  it('popDue takes exactly the items due by now, in order, and appends them to out', () => {
    const heap = createEventHeap<string>();
    heap.push(1, 0, 'a');
    heap.push(2, 0, 'b');
    heap.push(2, 9, 'b-first');
    heap.push(2.0001, 0, 'late');
    const out = ['kept'];
    expect(heap.popDue(2, out)).toBe(3);
    expect(out).toEqual(['kept', 'a', 'b-first', 'b']);
    expect(heap.popDue(2, out)).toBe(0);
    expect(heap.size).toBe(1);
    expect(heap.peek()).toBe('late');
  });

  it('pops 1000 random pushes sorted by time, then priority, then insertion', () => {
    const rng = createRng(99);
    const heap = createEventHeap<Rec>();
    const recs: Rec[] = [];
    for (let seq = 0; seq < 1000; seq++) {
      // Few distinct times and priorities, so ties are common.
      const rec = { time: rng.int(0, 40) * 0.25, priority: rng.int(-2, 3), seq };
      recs.push(rec);
      heap.push(rec.time, rec.priority, rec);
    }
    expect(drain(heap)).toEqual(recs.slice().sort(byKey));
  });

  it('agrees with a sorted reference under interleaved pushes and pops', () => {
    const rng = createRng(100);
    const heap = createEventHeap<Rec>();
    let pending: Rec[] = [];
    const got: Rec[] = [];
    const want: Rec[] = [];
    for (let seq = 0; seq < 3000; seq++) {
      if (pending.length > 0 && rng.next() < 0.45) {
        pending.sort(byKey);
        want.push(pending[0]);
        pending = pending.slice(1);
        got.push(heap.pop() as Rec);
      } else {
        const rec = { time: rng.int(0, 20), priority: rng.int(0, 3), seq };
        pending.push(rec);
        heap.push(rec.time, rec.priority, rec);
      }
    }
    expect(got).toEqual(want);
    expect(heap.size).toBe(pending.length);
  });

  it('empties on clear and restarts insertion order', () => {
    const heap = createEventHeap<string>();
    heap.push(1, 0, 'x');
    heap.clear();
    expect(heap.size).toBe(0);
    expect(heap.peek()).toBeUndefined();
    heap.push(1, 0, 'first');
    heap.push(1, 0, 'second');
    expect(drain(heap)).toEqual(['first', 'second']);
    expect(heap.snapshot().nextSequence).toBe(2);
  });

  it('rejects NaN times and priorities and keeps Infinity as the latest time', () => {
    const heap = createEventHeap<string>();
    expect(() => heap.push(Number.NaN, 0, 'x')).toThrow(/\[world\]/);
    expect(() => heap.push(0, Number.NaN, 'x')).toThrow(/\[world\]/);
    heap.push(Infinity, 0, 'never');
    heap.push(1e9, 0, 'late');
    expect(drain(heap)).toEqual(['late', 'never']);
  });

  it('round-trips through a snapshot, keeping FIFO order against items pushed after restore', () => {
    const heap = createEventHeap<string>();
    heap.push(2, 0, 'b1');
    heap.push(1, 0, 'a');
    heap.push(2, 0, 'b2');
    const snap = heap.snapshot();
    expect(snap.entries.map((e) => e.item)).toEqual(['a', 'b1', 'b2']);
    expect(JSON.parse(JSON.stringify(snap))).toEqual(snap);
    drain(heap);
    heap.restore(JSON.parse(JSON.stringify(snap)) as typeof snap);
    heap.push(2, 0, 'b3');
    expect(drain(heap)).toEqual(['a', 'b1', 'b2', 'b3']);
  });

  it('refuses a snapshot with repeated or out-of-range sequences and leaves the heap unchanged', () => {
    const heap = createEventHeap<string>();
    heap.push(1, 0, 'kept');
    const entry = { time: 0, priority: 0, sequence: 0, item: 'x' };
    expect(() => heap.restore({ entries: [entry, { ...entry }], nextSequence: 2 })).toThrow(/\[world\]/);
    expect(() => heap.restore({ entries: [{ ...entry, sequence: 5 }], nextSequence: 2 })).toThrow(/\[world\]/);
    expect(() => heap.restore({ entries: [{ ...entry, time: Number.NaN }], nextSequence: 1 })).toThrow(/\[world\]/);
    expect(() => heap.restore({ entries: [], nextSequence: -1 })).toThrow(/\[world\]/);
    expect(drain(heap)).toEqual(['kept']);
  });
});
