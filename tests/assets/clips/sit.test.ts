import { describe, expect, it } from 'vitest';
import { clipDuration } from '../../../src/core/clip/index.ts';
import { createReferenceHumanoid, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { createBuiltinClips, SEAT_HEIGHT, sitGeometry } from '../../../src/assets/clips/index.ts';
import { createClipProbe, createShortHumanoid, restWorld } from './clip-probe.ts';

const SKELETONS: readonly [string, () => SkeletonDef][] = [
  ['the reference humanoid (1.75 m)', () => createReferenceHumanoid()],
  ['a 1.55 m humanoid with other proportions and joint names', createShortHumanoid],
];

describe.each(SKELETONS)('sitting on a 0.45 m seat with %s', (_label, makeSkeleton) => {
  const skeleton = makeSkeleton();
  const clips = new Map(createBuiltinClips(skeleton).map((c) => [c.name, c]));
  const geometry = sitGeometry(skeleton);
  const rest = restWorld(skeleton);
  const hips = skeleton.humanoid.hips!;
  const h = skeleton.humanoid;
  const feet = [h.leftFoot!, h.rightFoot!, h.leftToes!, h.rightToes!];

  it('documents a seat point 0.45 m up, behind the feet, and a hips height above it', () => {
    expect(geometry.seatHeight).toBe(SEAT_HEIGHT);
    expect(geometry.seatPoint[1]).toBe(0.45);
    expect(geometry.seatPoint[2]).toBeLessThan(-0.2);
    expect(geometry.hipsAboveSeat).toBeGreaterThan(0.05);
    expect(geometry.hipsAboveSeat).toBeLessThan(0.25);
    expect(geometry.seatedHipsHeight).toBeCloseTo(0.45 + geometry.hipsAboveSeat, 12);
  });

  it('ends sit-down with the hips within 3 cm of 0.45 m + the hips offset, over the seat point', () => {
    const clip = clips.get('sit-down')!;
    const probe = createClipProbe(clip, skeleton);
    probe.at(clipDuration(clip));
    const [x, y, z] = probe.pos(hips);
    expect(Math.abs(y - (SEAT_HEIGHT + geometry.hipsAboveSeat))).toBeLessThan(0.03);
    expect(Math.hypot(x - geometry.seatPoint[0], z - geometry.seatPoint[2])).toBeLessThan(0.03);
  });

  it('reaches the seat at the seated event and stays on it through sit-idle and the start of stand-up', () => {
    const sitDown = createClipProbe(clips.get('sit-down')!, skeleton);
    const seated = clips.get('sit-down')!.events!.find((e) => e.name === 'seated')!.time;
    sitDown.at(seated);
    expect(Math.abs(sitDown.pos(hips)[1] - geometry.seatedHipsHeight)).toBeLessThan(0.03);
    const idle = createClipProbe(clips.get('sit-idle')!, skeleton);
    for (let k = 0; k < idle.clip.nFrames; k += 10) {
      idle.frame(k);
      expect(Math.abs(idle.pos(hips)[1] - geometry.seatedHipsHeight)).toBeLessThan(0.03);
    }
    const standUp = createClipProbe(clips.get('stand-up')!, skeleton);
    standUp.at(0);
    expect(Math.abs(standUp.pos(hips)[1] - geometry.seatedHipsHeight)).toBeLessThan(0.03);
  });

  it.each(['sit-down', 'sit-idle', 'stand-up'])('%s keeps both feet flat on the floor where they stood', (name) => {
    const clip = clips.get(name)!;
    const probe = createClipProbe(clip, skeleton);
    let worst = 0;
    for (let k = 0; k < clip.nFrames; k++) {
      probe.frame(k);
      for (const j of feet) {
        const [x, y, z] = probe.pos(j);
        worst = Math.max(worst, Math.hypot(x - rest[3 * j], y - rest[3 * j + 1], z - rest[3 * j + 2]));
      }
    }
    expect(worst).toBeLessThan(0.01);
  });

  it('starts sit-down standing and ends stand-up standing, in the same stance', () => {
    const sitDown = createClipProbe(clips.get('sit-down')!, skeleton);
    const standUp = createClipProbe(clips.get('stand-up')!, skeleton);
    sitDown.at(0);
    standUp.at(clipDuration(standUp.clip));
    const a = sitDown.pos(hips), b = standUp.pos(hips);
    expect(Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2])).toBeLessThan(1e-4);
    expect(a[1]).toBeGreaterThan(rest[3 * hips + 1] - 0.03);
  });
});
