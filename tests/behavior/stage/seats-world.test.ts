/**
 * Thirty real characters (the body tests' world: standard registry, builtin clips, simple
 * navigator) on a stage with three theatre rows of ten seats: each runs the library's
 * `find-seat` event (public/assets/behavior) with the row named by kind. Every actor ends
 * seated (its sit channel sitting or done), no seat is taken twice, and each hips joint ends
 * within 3 cm of its seat point + hipsAboveSeat (sitGeometry). The same run twice gives the
 * same seat assignment (determinism).
 */
import { describe, expect, it } from 'vitest';
import { sitGeometry } from '../../../src/assets/clips/index.ts';
import { seatPlace, theatreRow } from '../../../src/behavior/objects/index.ts';
import { createStage, type Stage } from '../../../src/behavior/stage/index.ts';
import { createNodeRegistry } from '../../../src/behavior/tree/index.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';
import { createTestWorld, SEAT, type TestWorld } from '../body/world-fixture.ts';
import { libraryJson, libraryTrees } from '../library/library-docs.ts';

const N = 30;
const MAX_FRAMES = 2400;
const skeleton = createReferenceHumanoid();
const geo = sitGeometry(skeleton);

/** Rows facing +Z at z = -3, -1.5, 0 (the back row first: it fills first); actors in a 10 x 3 grid in front. */
const ROWS = [theatreRow('rowC', 10, 0.6, { position: [0, 0, -3], seatBack: SEAT.back, seatHeight: SEAT.height }),
  theatreRow('rowB', 10, 0.6, { position: [0, 0, -1.5], seatBack: SEAT.back, seatHeight: SEAT.height }),
  theatreRow('rowA', 10, 0.6, { position: [0, 0, 0], seatBack: SEAT.back, seatHeight: SEAT.height })];
const ids = Array.from({ length: N }, (_, i) => `a${String(i).padStart(2, '0')}`);

async function seatCrowd(): Promise<{ tw: TestWorld; stage: Stage; events: string[]; frames: number }> {
  const places: Record<string, [number, number, number]> = {};
  ids.forEach((id, i) => { places[id] = [-4.5 + (i % 10), 0, 3 + 1.3 * Math.floor(i / 10)]; });
  const tw = await createTestWorld(places, 11);
  const stage = createStage({ registry: createNodeRegistry(), library: libraryTrees(), seed: 11, objects: ROWS });
  for (const id of ids) {
    const { body, actor } = tw.chars[id];
    stage.addActor({ id, actor, position: () => Array.from(body.character.root.position) });
  }
  const def = libraryJson('events/find-seat.json') as Record<string, unknown>;
  const events = ids.map((id) => stage.scheduler.startEvent({ ...def, bindings: [{ param: 'sitter', actor: id }] } as Parameters<Stage['scheduler']['startEvent']>[0]));
  let frames = 0;
  const done = (): boolean => events.every((e) => stage.scheduler.event(e)?.status === 'success' || stage.scheduler.event(e)?.status === 'failure');
  while (frames < MAX_FRAMES && !done()) {
    tw.world.step(1);
    stage.afterFrame(tw.world.frame, tw.world.time);
    frames++;
  }
  for (let f = 0; f < 30; f++) { tw.world.step(1); stage.afterFrame(tw.world.frame, tw.world.time); } // let the seated poses settle
  return { tw, stage, events, frames };
}

describe('thirty actors find free seats', () => {
  it('every actor sits on its own seat, hips within 3 cm of seat + hipsAboveSeat', async () => {
    const { tw, stage, events, frames } = await seatCrowd();
    expect(stage.diagnostics()).toEqual([]);
    expect(events.map((e) => stage.scheduler.event(e)?.status)).toEqual(ids.map(() => 'success'));
    expect(frames).toBeLessThan(MAX_FRAMES);
    const taken = new Map<string, string>();
    for (const row of ROWS) {
      const occ = stage.objects.occupants(row.id);
      expect(occ.every((o) => o !== null)).toBe(true);
      occ.forEach((who, i) => { expect(taken.has(who as string)).toBe(false); taken.set(who as string, `${row.id}#${i}`); });
    }
    expect([...taken.keys()].sort()).toEqual(ids);
    const hips = skeleton.humanoid.hips!;
    const seated = stage.affordances.filter((a) => a.handle.status() === 'success');
    expect(seated.map((a) => a.actor).sort()).toEqual(ids);
    for (const { actor, handle } of seated) {
      const ch = tw.chars[actor].body.character;
      expect(ch.coordinator.status('sit'), actor).toMatch(/^(sitting|done)$/);
      const place = seatPlace(stage.objects.get(handle.objectId)!, handle.seat());
      const m = [ch.worldT[3 * hips], ch.worldT[3 * hips + 1], ch.worldT[3 * hips + 2]];
      const h = ch.root.heading, c = Math.cos(h), s = Math.sin(h), p = ch.root.position;
      const at = [p[0] + c * m[0] + s * m[2], p[1] + m[1], p[2] - s * m[0] + c * m[2]];
      const want = [place.point[0], place.point[1] + geo.hipsAboveSeat, place.point[2]];
      expect(Math.hypot(at[0] - want[0], at[1] - want[1], at[2] - want[2]), `${actor} on ${handle.objectId}#${handle.seat()}`).toBeLessThan(0.03);
    }
  }, 120_000);

  it('is deterministic: the same seats, the same frame count, each refused sit retried', async () => {
    const runs = [await seatCrowd(), await seatCrowd()];
    const summary = runs.map(({ stage, frames }) => ({ frames, seats: stage.affordances.map((a) => `${a.actor}:${a.handle.objectId}#${a.handle.seat()}:${a.handle.status()}`) }));
    expect(summary[1]).toEqual(summary[0]);
    // every actor has exactly one successful sit; a refused one (a crowd jostles) was retried, not lost
    const ok = summary[0].seats.filter((x) => x.endsWith(':success')).map((x) => x.split(':')[0]).sort();
    expect(ok).toEqual(ids);
    expect(summary[0].seats.length - N).toBe(summary[0].seats.filter((x) => x.endsWith(':failure')).length);
  }, 120_000);
});
