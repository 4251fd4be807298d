/**
 * Smart objects with real characters beyond the chair: two characters sent to one theatre
 * row at once sit on two different seats (each hips joint within 3 cm of its own seat);
 * a hand-over between two real characters changes the holder on the giver's `release` clip
 * event, before the giver's gesture has ended.
 */
import { describe, expect, test } from 'vitest';
import { sitGeometry } from '../../../src/assets/clips/index.ts';
import type { WorldBody } from '../../../src/behavior/body/index.ts';
import { createObjectWorld, handOver, phone, seatPlace, theatreRow, watchClipEvent } from '../../../src/behavior/objects/index.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';
import { createTestWorld, SEAT } from '../body/world-fixture.ts';

const skeleton = createReferenceHumanoid();
const geo = sitGeometry(skeleton);

/** The hips joint in world metres. */
function hipsOf(body: WorldBody): number[] {
  const ch = body.character, j = skeleton.humanoid.hips!;
  const m = [ch.worldT[3 * j], ch.worldT[3 * j + 1], ch.worldT[3 * j + 2]];
  const c = Math.cos(ch.root.heading), s = Math.sin(ch.root.heading), p = ch.root.position;
  return [p[0] + c * m[0] + s * m[2], p[1] + m[1], p[2] - s * m[0] + c * m[2]];
}

describe('real characters and objects', () => {
  test('two characters fill two different seats of one row', async () => {
    const tw = await createTestWorld({ a: [-1.5, 0, 0], b: [1.5, 0, 0] });
    const objects = createObjectWorld([theatreRow('row', 4, 0.8, { position: [0, 0, 3], heading: Math.PI, seatBack: SEAT.back, seatHeight: SEAT.height })]);
    expect(objects.diagnostics).toEqual([]);
    const ha = objects.useAffordance(tw.chars.a.actor, 'row', 'sit', { from: [-1.5, 0, 0] });
    const hb = objects.useAffordance(tw.chars.b.actor, 'row', 'sit', { from: [1.5, 0, 0] });
    expect(ha.seat()).not.toBe(hb.seat());
    tw.until(() => { objects.tick({ time: tw.world.time }); return ha.status() !== 'running' && hb.status() !== 'running'; }, 2400);
    expect([ha.status(), hb.status()]).toEqual(['success', 'success']);
    tw.run(30);
    const row = objects.get('row')!;
    for (const [h, id] of [[ha, 'a'], [hb, 'b']] as const) {
      const seat = seatPlace(row, h.seat()).point;
      const at = hipsOf(tw.chars[id].body);
      expect(Math.hypot(at[0] - seat[0], at[1] - (seat[1] + geo.hipsAboveSeat), at[2] - seat[2])).toBeLessThan(0.03);
    }
    expect(objects.occupants('row').filter((x) => x !== null).sort()).toEqual(['a', 'b']);
  });

  test('a hand-over changes the holder on the release event, before the gesture ends', async () => {
    const tw = await createTestWorld({ a: [0, 0, 0], b: [0.4, 0, 2] });
    const objects = createObjectWorld([phone('ph', 'a')]);
    const giver = tw.chars.a, receiver = tw.chars.b;
    const release = watchClipEvent(giver.body.character.coordinator, 'release');
    const h = handOver(objects, 'ph', giver.actor, receiver.actor, { giverAt: [0, 0, 0.3], receiverAt: [0, 0, 1.1], released: release.seen });
    expect(h.diagnostics).toEqual([]);
    let changedDuringGesture = false;
    tw.until(() => {
      objects.tick({ time: tw.world.time });
      if (objects.holder('ph') === 'b' && giver.body.state('Gesture') === 'running') changedDuringGesture = true;
      return h.status() !== 'running';
    }, 2400);
    release.dispose();
    expect(h.status()).toBe('success');
    expect(h.trace).toEqual(['approach', 'align', 'exchange']);
    expect(release.seen()).toBe(true);
    expect(changedDuringGesture).toBe(true);
    expect(objects.holder('ph')).toBe('b');
  });
});
