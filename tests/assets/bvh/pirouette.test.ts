import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { importBvh } from '../../../src/assets/bvh/index.ts';
import { retargetClip } from '../../../src/assets/retarget/index.ts';
import { createReferenceHumanoid } from '../../../src/core/skeleton/index.ts';
import { playWorld, restWorld } from '../retarget/fixtures.ts';

const FIXTURE = path.resolve(process.cwd(), '../shared/fixtures/motion/pirouette.bvh');
const present = existsSync(FIXTURE);
if (!present) console.warn(`[pirouette] skipping: the fixture ${FIXTURE} is absent`);

describe.skipIf(!present)('pirouette.bvh (CMU, Daz/Poser names)', () => {
  const text = present ? readFileSync(FIXTURE, 'utf8') : '';

  it('imports with 43 joints and 592 frames at 120 Hz', () => {
    const r = importBvh(text, { name: 'pirouette' });
    if (!r.ok) throw new Error(JSON.stringify(r.diagnostics));
    expect(r.skeleton.jointNames.length).toBe(43);
    expect(r.nFrames).toBe(592);
    expect(r.fps).toBe(120);
    expect(r.clip.joints.length).toBe(43);
    expect(r.diagnostics.every((d) => d.severity !== 'error')).toBe(true);
    expect(r.diagnostics.find((d) => d.code === 'bvh/units')?.message).toMatch(/centimetres/);
  });

  it('maps its Daz/Poser names onto the canonical bones', () => {
    const r = importBvh(text);
    if (!r.ok) throw new Error('import failed');
    const names = r.skeleton.jointNames;
    const mapped = Object.fromEntries(Object.entries(r.skeleton.humanoid).map(([bone, j]) => [bone, names[j as number]]));
    expect(mapped).toMatchObject({
      hips: 'hip', spine: 'abdomen', chest: 'chest', neck: 'neck', head: 'head', leftEye: 'leftEye', rightEye: 'rightEye',
      leftShoulder: 'lCollar', leftUpperArm: 'lShldr', leftLowerArm: 'lForeArm', leftHand: 'lHand',
      rightShoulder: 'rCollar', rightUpperArm: 'rShldr', rightLowerArm: 'rForeArm', rightHand: 'rHand',
      leftUpperLeg: 'lThigh', leftLowerLeg: 'lShin', leftFoot: 'lFoot',
      rightUpperLeg: 'rThigh', rightLowerLeg: 'rShin', rightFoot: 'rFoot',
      leftThumbMetacarpal: 'lThumb1', leftIndexProximal: 'lIndex1', leftLittleIntermediate: 'lPinky2',
    });
    // the Daz buttock joints between the hips and the thighs are not humanoid bones
    expect(Object.values(mapped)).not.toContain('lButtock');
    // a plausible standing height, in metres
    const rest = restWorld(r.skeleton);
    const head = r.skeleton.humanoid.head as number;
    expect(rest.t[3 * head + 1]).toBeGreaterThan(1.3);
    expect(rest.t[3 * head + 1]).toBeLessThan(1.8);
  });

  it('plays retargeted onto the reference humanoid without NaN, hips above the floor and still feet on it', () => {
    const r = importBvh(text, { name: 'pirouette' });
    if (!r.ok) throw new Error('import failed');
    const target = createReferenceHumanoid();
    const result = retargetClip(r.clip, r.skeleton, target);
    if (!result.ok) throw new Error(JSON.stringify(result.diagnostics));
    expect(result.clip.joints.every((j) => j in target.humanoid)).toBe(true);
    // every frame at 120 Hz: finite, hips above the floor
    const all = playWorld(target, result.clip);
    const h = target.humanoid;
    let minHips = Infinity;
    for (const t of all.t) {
      expect(t.every(Number.isFinite)).toBe(true);
      minHips = Math.min(minHips, t[3 * (h.hips as number) + 1]);
    }
    expect(minHips).toBeGreaterThan(0.5);
    // at 30 Hz: in frames where a foot is still (under 0.1 m/s), the lowest foot is within 5 cm
    // of standing height (how far the lower of the ankle and the toes is from its rest height)
    const rest = restWorld(target);
    const fps = 30, n = Math.floor(((r.nFrames - 1) / r.fps) * fps) + 1;
    const w = playWorld(target, result.clip, fps, n);
    const feet = [[h.leftFoot, h.leftToes], [h.rightFoot, h.rightToes]] as [number, number][];
    const lowest: number[] = [];
    for (let k = 1; k < n; k++) {
      const still = feet.some(([f]) => Math.hypot(w.t[k][3 * f] - w.t[k - 1][3 * f], w.t[k][3 * f + 1] - w.t[k - 1][3 * f + 1], w.t[k][3 * f + 2] - w.t[k - 1][3 * f + 2]) * fps < 0.1);
      if (!still) continue;
      lowest.push(Math.min(...feet.flatMap(([f, toe]) => [w.t[k][3 * f + 1] - rest.t[3 * f + 1], w.t[k][3 * toe + 1] - rest.t[3 * toe + 1]])));
    }
    expect(lowest.length).toBeGreaterThan(20);
    const worst = Math.max(...lowest.map(Math.abs));
    expect(worst, `lowest foot off its standing height by up to ${worst.toFixed(3)} m in ${lowest.length} still frames`).toBeLessThan(0.05);
  });
});
