import { describe, expect, it } from 'vitest';
import { extractRootMotion } from '../../../src/assets/retarget/index.ts';
import type { ClipDef } from '../../../src/core/clip/index.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';
import { mulQuat } from '../../helpers/quat.ts';
import { makeWalkClip, playWorld, rotateVec, withArmatureRoot } from './fixtures.ts';

const skeleton = createReferenceHumanoid();
const hips = skeleton.humanoid.hips as number;

function hipsRange(clip: ClipDef): { x: [number, number]; z: [number, number]; y: number[] } {
  const w = playWorld(skeleton, clip);
  const xs = w.t.map((t) => t[3 * hips]), zs = w.t.map((t) => t[3 * hips + 2]);
  return { x: [Math.min(...xs), Math.max(...xs)], z: [Math.min(...zs), Math.max(...zs)], y: w.t.map((t) => t[3 * hips + 1]) };
}

describe('extractRootMotion', () => {
  it('turns a walk at 1.4 m/s into an in-place clip with a velocity of 1.4 m/s', () => {
    const walk = makeWalkClip(skeleton, { speed: 1.4 });
    const before = hipsRange(walk);
    expect(before.z[1] - before.z[0]).toBeGreaterThan(2.5); // it really travels
    const { clip, velocity, averageVelocity, turnRate, diagnostics } = extractRootMotion(walk, skeleton);
    expect(diagnostics).toEqual([]);
    expect(Math.abs(averageVelocity[2] / 1.4 - 1)).toBeLessThan(0.02);
    expect(Math.abs(averageVelocity[0])).toBeLessThan(0.01);
    expect(Math.abs(turnRate)).toBeLessThan(1e-3);
    for (let k = 0; k < walk.nFrames; k++) expect(Math.abs(velocity[3 * k + 2] - 1.4)).toBeLessThan(0.028);
    expect(clip.velocity?.[2]).toBeCloseTo(averageVelocity[2], 6);
    expect(clip.speed).toBeCloseTo(Math.hypot(averageVelocity[0], averageVelocity[2]), 6);
    const after = hipsRange(clip);
    expect(Math.max(Math.abs(after.x[0]), Math.abs(after.x[1]), Math.abs(after.z[0]), Math.abs(after.z[1]))).toBeLessThan(0.05);
    // bob kept: the hips height is untouched
    for (let k = 0; k < walk.nFrames; k++) expect(Math.abs(after.y[k] - before.y[k])).toBeLessThan(1e-6);
    // sway kept: the hips still move sideways by the walk's 2 cm
    expect(after.x[1] - after.x[0]).toBeGreaterThan(0.03);
  });

  it('measures the velocity in the character frame, whatever the heading', () => {
    const walk = makeWalkClip(skeleton, { speed: 1.4, headingRad: Math.PI / 2 });
    const { averageVelocity } = extractRootMotion(walk, skeleton);
    expect(Math.abs(averageVelocity[2] / 1.4 - 1)).toBeLessThan(0.02);
    expect(Math.abs(averageVelocity[0])).toBeLessThan(0.02);
  });

  it('smooths a clip that does not loop with a moving window and still finds 1.4 m/s', () => {
    const walk = { ...makeWalkClip(skeleton, { speed: 1.4, cycles: 4 }), loop: false };
    const { averageVelocity, clip } = extractRootMotion(walk, skeleton);
    expect(Math.abs(averageVelocity[2] / 1.4 - 1)).toBeLessThan(0.02);
    const after = hipsRange(clip);
    expect(Math.max(Math.abs(after.z[0]), Math.abs(after.z[1]))).toBeLessThan(0.05);
  });

  it('reports the turning rate of a clip that turns in place', () => {
    const nFrames = 61, fps = 60;
    const r = new Float32Array(4 * nFrames), t = new Float32Array(3 * nFrames);
    for (let k = 0; k < nFrames; k++) {
      const yaw = (Math.PI / 2) * (k / (nFrames - 1)); // a quarter turn in a second
      r.set([0, Math.sin(yaw / 2), 0, Math.cos(yaw / 2)], 4 * k);
      t.set([0, 0.99, 0], 3 * k);
    }
    const turn: ClipDef = { name: 'turn', fps, nFrames, joints: ['hips'], r, t, loop: false };
    const { turnRate, averageVelocity } = extractRootMotion(turn, skeleton);
    expect(turnRate).toBeCloseTo(Math.PI / 2, 3);
    expect(Math.hypot(averageVelocity[0], averageVelocity[2])).toBeLessThan(1e-6);
  });

  it('leaves a clip without a hips translation unchanged, with a warning', () => {
    const walk = makeWalkClip(skeleton);
    const noT: ClipDef = { ...walk, t: undefined };
    const result = extractRootMotion(noT, skeleton);
    expect(result.clip).toBe(noT);
    expect(result.averageVelocity).toEqual([0, 0, 0]);
    expect(result.diagnostics.map((d) => d.code)).toEqual(['retarget/root-motion-no-hips']);
  });

  it('works through a parent above the hips (an armature root, offset and turned)', () => {
    const yaw = Math.PI / 2, qc = [0, -Math.sin(yaw / 2), 0, Math.cos(yaw / 2)];
    const rigged = withArmatureRoot(skeleton, [0.5, 0, 0], yaw);
    // the walk, with the hips' world transform expressed under the armature
    const walk = makeWalkClip(skeleton, { speed: 1.4 });
    const n = walk.joints.length, t = (walk.t as Float32Array).slice(), r = walk.r.slice();
    for (let k = 0; k < walk.nFrames; k++) {
      const i3 = 3 * k * n, i4 = 4 * k * n;
      t.set(rotateVec(qc, [t[i3] - 0.5, t[i3 + 1], t[i3 + 2]]), i3);
      r.set(mulQuat(qc, 0, r, i4), i4);
    }
    const clip: ClipDef = { ...walk, t, r };
    const { averageVelocity, clip: inPlace } = extractRootMotion(clip, rigged);
    expect(Math.abs(averageVelocity[2] / 1.4 - 1)).toBeLessThan(0.02);
    const h = rigged.humanoid.hips as number;
    const w = playWorld(rigged, inPlace);
    for (const frame of w.t) {
      expect(Math.abs(frame[3 * h])).toBeLessThan(0.05); // where the rest pose has the hips
      expect(Math.abs(frame[3 * h + 2])).toBeLessThan(0.05);
    }
  });
});
