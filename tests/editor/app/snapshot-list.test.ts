import { describe, expect, it } from 'vitest';
import { addSnapshot, dropSnapshotsAfter, nearestSnapshot, START_SNAPSHOT } from '../../../src/editor/app/snapshot-list.ts';
import type { SimulationSnapshot } from '../../../src/runtime/scene/index.ts';

const snap = (frame: number, inputs = 0): SimulationSnapshot => ({ kind: 'simulation', frame, inputs });

describe('snapshot list', () => {
  it('finds the latest snapshot at or before a frame, else the start', () => {
    const list: SimulationSnapshot[] = [];
    for (const f of [60, 180, 120]) addSnapshot(list, snap(f));
    expect(list.map((s) => s.frame)).toEqual([60, 120, 180]);
    expect(nearestSnapshot(list, 150).frame).toBe(120);
    expect(nearestSnapshot(list, 120).frame).toBe(120);
    expect(nearestSnapshot(list, 59)).toBe(START_SNAPSHOT);
  });

  it('keeps one snapshot per frame, the later one', () => {
    const list: SimulationSnapshot[] = [];
    addSnapshot(list, snap(60, 0));
    addSnapshot(list, snap(60, 2));
    expect(list).toEqual([snap(60, 2)]);
  });

  it('drops the snapshots after a frame', () => {
    const list = [snap(60), snap(120), snap(180)];
    dropSnapshotsAfter(list, 120);
    expect(list.map((s) => s.frame)).toEqual([60, 120]);
  });
});
