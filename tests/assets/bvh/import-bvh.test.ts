import { describe, expect, it } from 'vitest';
import { importBvh, type BvhResult } from '../../../src/assets/bvh/index.ts';
import { quatAngleDeg, rotateBySandwich } from '../../helpers/quat.ts';
import { CHAIN_FRAMES, chainBvh, humanoidBvh } from './bvh-texts.ts';

type Ok = Extract<BvhResult, { ok: true }>;

function ok(result: BvhResult): Ok {
  if (!result.ok) throw new Error(JSON.stringify(result.diagnostics));
  return result;
}

type M3 = number[][];
const DEG = Math.PI / 180;

/** The rotation matrix about one axis (independent of the code under test). */
function axisMatrix(axis: string, deg: number): M3 {
  const c = Math.cos(deg * DEG), s = Math.sin(deg * DEG);
  if (axis === 'X') return [[1, 0, 0], [0, c, -s], [0, s, c]];
  if (axis === 'Y') return [[c, 0, s], [0, 1, 0], [-s, 0, c]];
  return [[c, -s, 0], [s, c, 0], [0, 0, 1]];
}

function mul(a: M3, b: M3): M3 {
  return a.map((row, i) => row.map((_, j) => a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j]));
}

/** R = R_first * R_second * R_third for channel order like 'ZXY' (BVH's intrinsic reading). */
function eulerMatrix(order: string, angles: number[]): M3 {
  return [0, 1, 2].reduce((m, i) => mul(m, axisMatrix(order[i], angles[i])), [[1, 0, 0], [0, 1, 0], [0, 0, 1]] as M3);
}

/** Largest difference between the quaternion's action on the basis and the matrix columns. */
function quatVsMatrix(q: Float32Array, o: number, m: M3): number {
  let worst = 0;
  for (let c = 0; c < 3; c++) {
    const e = [0, 0, 0];
    e[c] = 1;
    const v = rotateBySandwich(q, o, e, 0);
    for (let r = 0; r < 3; r++) worst = Math.max(worst, Math.abs(v[r] - m[r][c]));
  }
  return worst;
}

const order = (channels: string): string => channels.split(' ').map((c) => c[0]).join('');

describe('importBvh', () => {
  it('reads ZXY and XYZ Euler channels as intrinsic rotations in channel order', () => {
    for (const [rootOrder, childOrder] of [['Zrotation Xrotation Yrotation', 'Xrotation Yrotation Zrotation'], ['Xrotation Yrotation Zrotation', 'Yrotation Zrotation Xrotation']]) {
      const r = ok(importBvh(chainBvh({ rootOrder, childOrder })));
      expect(r.clip.joints).toEqual(['Root', 'Child']);
      for (let k = 0; k < CHAIN_FRAMES.length; k++) {
        const f = CHAIN_FRAMES[k];
        expect(quatVsMatrix(r.clip.r, 8 * k, eulerMatrix(order(rootOrder), f.slice(3, 6)))).toBeLessThan(1e-6);
        expect(quatVsMatrix(r.clip.r, 8 * k + 4, eulerMatrix(order(childOrder), f.slice(6, 9)))).toBeLessThan(1e-6);
        // the root's position channels are its translation
        expect(Array.from(r.clip.t?.subarray(6 * k, 6 * k + 3) ?? [])).toEqual(f.slice(0, 3).map(Math.fround));
        // a joint without position channels holds its OFFSET
        expect(Array.from(r.clip.t?.subarray(6 * k + 3, 6 * k + 6) ?? [])).toEqual([0, 0.5, 0]);
      }
    }
  });

  it('gives the exact quaternion of a single-axis rotation', () => {
    const r = ok(importBvh(chainBvh({ frames: [[0, 1, 0, 90, 0, 0, 0, 0, -30]] })));
    const s = Math.SQRT1_2;
    // root Zrotation 90: about +Z; child Zrotation -30 (XYZ order, only Z non-zero)
    expect(quatAngleDeg(r.clip.r, 0, [0, 0, s, s], 0)).toBeLessThan(1e-4);
    expect(quatAngleDeg(r.clip.r, 4, [0, 0, Math.sin(-15 * DEG), Math.cos(-15 * DEG)], 0)).toBeLessThan(1e-4);
  });

  it('builds the skeleton from the offsets with identity rests, and reads the frame rate', () => {
    const r = ok(importBvh(chainBvh({ frameTime: '0.0083333' }), { name: 'chain' }));
    expect(r.skeleton.jointNames).toEqual(['Root', 'Child']);
    expect(Array.from(r.skeleton.parents)).toEqual([-1, 0]);
    expect(Array.from(r.skeleton.restT.subarray(3, 6))).toEqual([0, 0.5, 0]);
    expect(Array.from(r.skeleton.restR)).toEqual([0, 0, 0, 1, 0, 0, 0, 1]);
    expect(r.fps).toBe(120);
    expect(r.nFrames).toBe(2);
    expect(r.clip.name).toBe('chain');
    expect(r.clip.loop).toBe(false);
  });

  it('keeps End Sites as leaf joints when asked, and says what it did with them', () => {
    const dropped = ok(importBvh(chainBvh()));
    expect(dropped.diagnostics.find((d) => d.code === 'bvh/end-sites')?.message).toMatch(/1 End Sites were dropped/);
    const kept = ok(importBvh(chainBvh(), { endSites: 'keep' }));
    expect(kept.skeleton.jointNames).toEqual(['Root', 'Child', 'Child_end']);
    expect(Array.from(kept.skeleton.restT.subarray(6, 9))).toEqual([0, 0.5, 0]);
    expect(kept.clip.joints).toEqual(['Root', 'Child']); // an End Site has no channels
    expect(kept.diagnostics.find((d) => d.code === 'bvh/end-sites')?.message).toMatch(/kept as leaf joints/);
  });

  it('detects centimetres by the skeleton size and scales to metres', () => {
    const m = ok(importBvh(chainBvh()));
    const cm = ok(importBvh(chainBvh({ unit: 100 })));
    expect(m.diagnostics.find((d) => d.code === 'bvh/units')?.message).toMatch(/metres/);
    expect(cm.diagnostics.find((d) => d.code === 'bvh/units')?.message).toMatch(/centimetres, scaled by 0.01/);
    for (let i = 0; i < m.skeleton.restT.length; i++) expect(cm.skeleton.restT[i]).toBeCloseTo(m.skeleton.restT[i], 6);
    for (let i = 0; i < (m.clip.t as Float32Array).length; i++) expect((cm.clip.t as Float32Array)[i]).toBeCloseTo((m.clip.t as Float32Array)[i], 6);
    expect(ok(importBvh(chainBvh({ unit: 100 }), { unitScale: 0.001 })).skeleton.restT[4]).toBeCloseTo(0.05, 6);
  });

  it('maps Daz/Poser joint names onto the canonical bones', () => {
    const r = ok(importBvh(humanoidBvh()));
    const names = r.skeleton.jointNames;
    const mapped = Object.fromEntries(Object.entries(r.skeleton.humanoid).map(([bone, j]) => [bone, names[j as number]]));
    expect(mapped).toMatchObject({
      hips: 'hip', spine: 'abdomen', chest: 'chest', neck: 'neck', head: 'head',
      leftShoulder: 'lCollar', leftUpperArm: 'lShldr', leftLowerArm: 'lForeArm', leftHand: 'lHand',
      rightShoulder: 'rCollar', rightUpperArm: 'rShldr', rightLowerArm: 'rForeArm', rightHand: 'rHand',
      leftUpperLeg: 'lThigh', leftLowerLeg: 'lShin', leftFoot: 'lFoot', rightUpperLeg: 'rThigh', rightLowerLeg: 'rShin', rightFoot: 'rFoot',
    });
    expect(r.diagnostics.map((d) => d.code)).not.toContain('bvh/humanoid-unmapped');
    expect(r.diagnostics.find((d) => d.code === 'bvh/units')?.message).toMatch(/centimetres/);
  });

  it('detects a Z-up file by its spine and turns it to Y-up', () => {
    const y = ok(importBvh(humanoidBvh('y')));
    const z = ok(importBvh(humanoidBvh('z')));
    expect(z.diagnostics.map((d) => d.code)).toContain('bvh/up-axis');
    expect(y.diagnostics.map((d) => d.code)).not.toContain('bvh/up-axis');
    for (let i = 0; i < y.skeleton.restT.length; i++) expect(z.skeleton.restT[i]).toBeCloseTo(y.skeleton.restT[i], 5);
    // the root's translation track turns too: frame 2 walks 20 cm forward (+Z) at 97 cm
    const t = z.clip.t as Float32Array, n = z.clip.joints.length;
    expect(t[3 * 2 * n]).toBeCloseTo(0, 5);
    expect(t[3 * 2 * n + 1]).toBeCloseTo(0.97, 5);
    expect(t[3 * 2 * n + 2]).toBeCloseTo(0.2, 5);
    // and its rotations: 30 degrees about the file's Z (up) is 30 degrees about the model's Y
    const s = Math.sin(15 * DEG), c = Math.cos(15 * DEG);
    expect(quatAngleDeg(z.clip.r, 4 * 2 * n, [0, s, 0, c], 0)).toBeLessThan(1e-4);
  });

  it('stands the rest skeleton on the floor: its End Sites on y = 0 without still frames to say better', () => {
    const r = ok(importBvh(humanoidBvh('y', 3)));
    expect(r.skeleton.restT[1]).toBeCloseTo(0.97, 5); // hips above the toe End Sites
  });

  it('stands the rest skeleton as high as the motion\'s planted feet', () => {
    // 30 frames standing still with the hips at 1.00 m: the ankles stand 3 cm higher than at rest
    const text = humanoidBvh('y', 30, 100);
    const r = ok(importBvh(text));
    expect(r.skeleton.restT[1]).toBeCloseTo(1.0, 3);
    expect(r.diagnostics.find((d) => d.code === 'bvh/floor')?.message).toMatch(/y = 0\.110 m/);
    expect(ok(importBvh(text, { standOnMotion: false })).skeleton.restT[1]).toBeCloseTo(0.97, 5);
  });

  it('reads position channels on a joint that is not the root', () => {
    const text = chainBvh().replace('CHANNELS 3 Xrotation Yrotation Zrotation', 'CHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation')
      .replace('0 1 0 30 45 60 10 20 30', '0 1 0 30 45 60 0.1 0.6 0.2 10 20 30')
      .replace('0.5 1 -0.25 -90 12.5 170 0 90 -45', '0.5 1 -0.25 -90 12.5 170 0 0.5 0 0 90 -45');
    const r = ok(importBvh(text));
    expect(Array.from(r.clip.t?.subarray(3, 6) ?? []).map((v) => +v.toFixed(6))).toEqual([0.1, 0.6, 0.2]);
    expect(quatVsMatrix(r.clip.r, 4, eulerMatrix('XYZ', [10, 20, 30]))).toBeLessThan(1e-6);
  });

  it('renames a second joint of the same name, with a warning', () => {
    const r = ok(importBvh(chainBvh().replace('JOINT Child', 'JOINT Root')));
    expect(r.skeleton.jointNames).toEqual(['Root', 'Root_2']);
    expect(r.diagnostics.map((d) => d.code)).toContain('bvh/duplicate-name');
  });

  it('accepts names with spaces, braces on the keyword line and CRLF line ends', () => {
    const text = chainBvh().replace('JOINT Child\n  {', 'JOINT Left Child {').replace(/\n/g, '\r\n');
    const r = ok(importBvh(text));
    expect(r.skeleton.jointNames).toEqual(['Root', 'Left Child']);
  });
});
