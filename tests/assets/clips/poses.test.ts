import { describe, expect, it } from 'vitest';
import { clipDuration } from '../../../src/core/clip/index.ts';
import { createReferenceHumanoid, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { createBuiltinClips } from '../../../src/assets/clips/index.ts';
import { createClipProbe, createShortHumanoid, restWorld } from './clip-probe.ts';

const SKELETONS: readonly [string, () => SkeletonDef][] = [
  ['the reference humanoid (1.75 m)', () => createReferenceHumanoid()],
  ['a 1.55 m humanoid with other proportions and joint names', createShortHumanoid],
];

/** Signed distance of the knee in front of the hip-ankle line (+Z side), metres. */
function kneeAhead(hip: number[], knee: number[], ankle: number[]): number {
  // the point on the hip-ankle segment nearest the knee, then the knee's z beyond it
  const d = [ankle[0] - hip[0], ankle[1] - hip[1], ankle[2] - hip[2]];
  const l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const s = ((knee[0] - hip[0]) * d[0] + (knee[1] - hip[1]) * d[1] + (knee[2] - hip[2]) * d[2]) / l2;
  return knee[2] - (hip[2] + s * d[2]);
}

describe.each(SKELETONS)('poses of the built-in clips on %s', (_label, makeSkeleton) => {
  const skeleton = makeSkeleton();
  const clips = new Map(createBuiltinClips(skeleton).map((c) => [c.name, c]));
  const h = skeleton.humanoid;
  const rest = restWorld(skeleton);
  const shoulderY = rest[3 * h.leftUpperArm! + 1];
  /** Shoulder to wrist, from the T-pose. */
  const armLength = Math.abs(rest[3 * h.leftHand!] - rest[3 * h.leftUpperArm!]);
  const scale = rest[3 * h.hips! + 1] / 0.99;

  it('hangs the arms down from the T-pose in the idle, hands beside the thighs', () => {
    const probe = createClipProbe(clips.get('idle')!, skeleton);
    for (let k = 0; k < probe.clip.nFrames; k += 30) {
      probe.frame(k);
      for (const hand of [h.leftHand!, h.rightHand!]) {
        const [x, y] = probe.pos(hand);
        expect(y).toBeLessThan(shoulderY - 0.75 * armLength);
        expect(Math.abs(x)).toBeLessThan(0.3);
      }
    }
  });

  it.each(['walk', 'run', 'walk-backward', 'strafe-left', 'turn-left', 'sit-down', 'jump'])('%s bends the knees forward, never backward', (name) => {
    const clip = clips.get(name)!;
    const probe = createClipProbe(clip, skeleton);
    for (let k = 0; k < clip.nFrames; k++) {
      probe.frame(k);
      for (const [u, l, f] of [[h.leftUpperLeg!, h.leftLowerLeg!, h.leftFoot!], [h.rightUpperLeg!, h.rightLowerLeg!, h.rightFoot!]]) {
        expect(kneeAhead(probe.pos(u), probe.pos(l), probe.pos(f))).toBeGreaterThan(-1e-3);
      }
    }
  });

  it('raises the right hand above the shoulder to wave and points the right hand forward', () => {
    const wave = createClipProbe(clips.get('wave')!, skeleton);
    wave.at(1.2);
    expect(wave.pos(h.rightHand!)[1]).toBeGreaterThan(shoulderY + 0.1);
    const point = createClipProbe(clips.get('point')!, skeleton);
    point.at(1.0);
    const [, y, z] = point.pos(h.rightHand!);
    expect(z).toBeGreaterThan(0.7 * armLength);
    expect(Math.abs(y - shoulderY)).toBeLessThan(0.15);
  });

  it('brings the right palm to the ear for the phone and the hand out in front for the hand-over', () => {
    const phone = createClipProbe(clips.get('phone-to-ear')!, skeleton);
    phone.at(1.5);
    const head = phone.pos(h.head!), palm = phone.pos(h.rightMiddleProximal!);
    // the right ear: beside and a little above the head joint (the skull's base)
    const ear = [head[0] - 0.075 * scale, head[1] + 0.05 * scale, head[2]];
    expect(Math.hypot(palm[0] - ear[0], palm[1] - ear[1], palm[2] - ear[2])).toBeLessThan(0.15);
    const over = createClipProbe(clips.get('hand-over')!, skeleton);
    over.at(over.clip.events!.find((e) => e.name === 'release')!.time);
    expect(over.pos(h.rightHand!)[2]).toBeGreaterThan(0.6 * armLength);
  });

  it('keeps the walking hips within 8% of their standing height', () => {
    const clip = clips.get('walk')!;
    const probe = createClipProbe(clip, skeleton);
    const standing = rest[3 * h.hips! + 1];
    for (let k = 0; k < clip.nFrames; k++) {
      probe.frame(k);
      expect(probe.pos(h.hips!)[1]).toBeGreaterThan(0.92 * standing);
    }
  });

  it('lifts the whole body off the floor in the jump', () => {
    const clip = clips.get('jump')!;
    const probe = createClipProbe(clip, skeleton);
    const takeoff = clip.events!.find((e) => e.name === 'takeoff')!.time;
    const land = clip.events!.find((e) => e.name === 'land')!.time;
    probe.at((takeoff + land) / 2);
    for (const j of [h.leftToes!, h.rightToes!]) expect(probe.pos(j)[1] - rest[3 * j + 1]).toBeGreaterThan(0.1);
    expect(land).toBeLessThan(clipDuration(clip));
  });
});
