/**
 * The snapshots a scrub restores from: the simulation's `snapshot()` taken every
 * SNAPSHOT_EVERY frames as it steps, kept in frame order. Seeking to a frame restores the
 * nearest one at or before it and steps forward from there.
 */
import type { SimulationSnapshot } from '../../runtime/scene/index.ts';

/** Frames between two snapshots (one simulated second at 60 Hz). */
export const SNAPSHOT_EVERY = 60;

/** The start of every run: frame 0, no inputs. */
export const START_SNAPSHOT: SimulationSnapshot = { kind: 'simulation', frame: 0, inputs: 0 };

/** Adds a snapshot in frame order (one per frame; a later one for the same frame replaces it). */
export function addSnapshot(list: SimulationSnapshot[], snapshot: SimulationSnapshot): void {
  let i = list.length;
  while (i > 0 && list[i - 1].frame > snapshot.frame) i--;
  if (i > 0 && list[i - 1].frame === snapshot.frame) list[i - 1] = snapshot;
  else list.splice(i, 0, snapshot);
}

/** The latest snapshot at or before `frame`, else the start. */
export function nearestSnapshot(list: readonly SimulationSnapshot[], frame: number): SimulationSnapshot {
  let best = START_SNAPSHOT;
  for (const s of list) {
    if (s.frame > frame) break;
    best = s;
  }
  return best;
}

/** Drops the snapshots after `frame` (the run changed from there on). */
export function dropSnapshotsAfter(list: SimulationSnapshot[], frame: number): void {
  while (list.length > 0 && list[list.length - 1].frame > frame) list.pop();
}
