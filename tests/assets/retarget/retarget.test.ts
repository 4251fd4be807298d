import { describe, expect, it } from 'vitest';
import { retargetClip } from '../../../src/assets/retarget/index.ts';
import type { ClipDef } from '../../../src/core/clip/index.ts';
import { createReferenceHumanoid, createSkeletonDef, type HumanoidBoneName, type JointSpec, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { mulQuat, quatAngleDeg } from '../../helpers/quat.ts';
import { mulberry32 } from '../../helpers/rng.ts';
import { makeWalkClip, playWorld, randomClip, withArmatureRoot, withLongerLegs, withRotatedFrames } from './fixtures.ts';

function retargeted(clip: ClipDef, source: SkeletonDef, target: SkeletonDef): ClipDef {
  const result = retargetClip(clip, source, target);
  if (!result.ok) throw new Error(JSON.stringify(result.diagnostics));
  return result.clip;
}

/** The frames (at the clip's fps) inside each contact interval of one foot. */
function contactFrames(clip: ClipDef, foot: 'left' | 'right'): number[][] {
  return (clip.footContacts ?? []).filter((c) => c.foot === foot).map((c) => {
    const frames: number[] = [];
    for (let k = Math.ceil(c.start * clip.fps); k <= Math.floor(c.end * clip.fps) && k < clip.nFrames; k++) frames.push(k);
    return frames;
  });
}

describe('retargetClip', () => {
  it('leaves a clip retargeted from a skeleton onto itself unchanged (within 1e-5)', () => {
    const s = createReferenceHumanoid();
    const clip = randomClip(s, mulberry32(1), 10, 1.5);
    const out = retargeted(clip, s, s);
    expect(out.joints).toEqual(s.jointNames); // the reference humanoid's joints are its canonical names
    const n = s.parents.length;
    let worstR = 0, worstT = 0;
    for (let k = 0; k < clip.nFrames; k++) {
      for (let c = 0; c < n; c++) {
        const i = out.joints.indexOf(clip.joints[c]);
        const a = clip.r.subarray(4 * (k * n + c), 4 * (k * n + c) + 4), b = out.r.subarray(4 * (k * n + i), 4 * (k * n + i) + 4);
        const sign = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
        for (let e = 0; e < 4; e++) worstR = Math.max(worstR, Math.abs(a[e] - sign * b[e]));
        for (let e = 0; e < 3; e++) worstT = Math.max(worstT, Math.abs((clip.t as Float32Array)[3 * (k * n + c) + e] - (out.t as Float32Array)[3 * (k * n + i) + e]));
      }
    }
    expect(worstR).toBeLessThan(1e-5);
    expect(worstT).toBeLessThan(1e-5);
  });

  it('gives the same world pose on a skeleton whose joint frames are rotated but whose rest world pose is the same', () => {
    const a = createReferenceHumanoid();
    const { skeleton: b, frames } = withRotatedFrames(a, mulberry32(7));
    // the fixture is what it claims: non-identity rests, identical rest world positions
    const restA = playWorld(a, randomClip(a, mulberry32(0), 1, 0)).t[0];
    expect(Math.max(...Array.from(b.restR).filter((_, i) => i % 4 === 3).map((w) => 1 - Math.abs(w)))).toBeGreaterThan(0.1);
    const clip = randomClip(a, mulberry32(3), 8, 1.2);
    const out = retargeted(clip, a, b);
    const wa = playWorld(a, clip), wb = playWorld(b, out);
    let worstMm = 0, worstDeg = 0;
    const n = a.parents.length;
    for (let k = 0; k < clip.nFrames; k++) {
      for (let j = 0; j < n; j++) {
        const dx = wa.t[k][3 * j] - wb.t[k][3 * j], dy = wa.t[k][3 * j + 1] - wb.t[k][3 * j + 1], dz = wa.t[k][3 * j + 2] - wb.t[k][3 * j + 2];
        worstMm = Math.max(worstMm, 1000 * Math.hypot(dx, dy, dz));
        // the bone's orientation in the world: B's joint frame is A's turned by X_j
        const bAsA = mulQuat(wb.r[k], 4 * j, [-frames[4 * j], -frames[4 * j + 1], -frames[4 * j + 2], frames[4 * j + 3]], 0);
        worstDeg = Math.max(worstDeg, quatAngleDeg(wa.r[k], 4 * j, bAsA, 0));
      }
    }
    expect(restA.length).toBe(3 * n);
    expect(worstMm).toBeLessThan(1);
    expect(worstDeg).toBeLessThan(0.1);
  });

  it('moves the hips through a parent joint the source does not have (an armature root)', () => {
    const a = createReferenceHumanoid();
    const b = withArmatureRoot(a, [0, 0, 0], Math.PI / 2);
    const walk = makeWalkClip(a);
    const out = retargeted(walk, a, b);
    const wa = playWorld(a, walk), wb = playWorld(b, out);
    let worst = 0;
    for (let k = 0; k < walk.nFrames; k++) {
      for (let j = 0; j < a.parents.length; j++) {
        const jb = j + 1; // the armature comes first
        worst = Math.max(worst, Math.hypot(wa.t[k][3 * j] - wb.t[k][3 * jb], wa.t[k][3 * j + 1] - wb.t[k][3 * jb + 1], wa.t[k][3 * j + 2] - wb.t[k][3 * jb + 2]));
      }
    }
    expect(worst).toBeLessThan(0.001);
  });

  it('keeps planted feet planted on a skeleton with 20% longer legs and scales the stride by the leg ratio', () => {
    const source = createReferenceHumanoid();
    const target = withLongerLegs(source, 1.2);
    const walk = makeWalkClip(source);
    const result = retargetClip(walk, source, target);
    if (!result.ok) throw new Error('retarget failed');
    expect(result.legRatio).toBeGreaterThan(1.15);
    expect(result.legRatio).toBeLessThan(1.21);
    const ws = playWorld(source, walk), wt = playWorld(target, result.clip);
    for (const foot of ['left', 'right'] as const) {
      const j = (foot === 'left' ? target.humanoid.leftFoot : target.humanoid.rightFoot) as number;
      const starts: { s: number; t: number }[] = [];
      for (const frames of contactFrames(walk, foot)) {
        const k0 = frames[0];
        let slide = 0;
        for (const k of frames) {
          slide = Math.max(slide, Math.hypot(wt.t[k][3 * j] - wt.t[k0][3 * j], wt.t[k][3 * j + 1] - wt.t[k0][3 * j + 1], wt.t[k][3 * j + 2] - wt.t[k0][3 * j + 2]));
        }
        expect(slide, `${foot} foot slide in the contact from frame ${k0}`).toBeLessThan(0.02);
        starts.push({ s: ws.t[k0][3 * j + 2], t: wt.t[k0][3 * j + 2] });
      }
      for (let i = 1; i < starts.length; i++) {
        const strideS = starts[i].s - starts[i - 1].s, strideT = starts[i].t - starts[i - 1].t;
        expect(strideS).toBeGreaterThan(1);
        expect(Math.abs(strideT / strideS / result.legRatio - 1)).toBeLessThan(0.15);
      }
    }
    // the result keeps the clip's locomotion metadata
    expect(result.clip.footContacts).toEqual(walk.footContacts);
  });

  it('writes only the canonical target bones the clip moves', () => {
    const s = createReferenceHumanoid();
    const full = randomClip(s, mulberry32(5), 4, 0.5);
    // keep only the right arm's channels: an upper-body gesture
    const arm = ['rightUpperArm', 'rightLowerArm'];
    const cols = arm.map((b) => full.joints.indexOf(b));
    const n = full.joints.length;
    const r = new Float32Array(4 * arm.length * full.nFrames);
    for (let k = 0; k < full.nFrames; k++) cols.forEach((c, i) => r.set(full.r.subarray(4 * (k * n + c), 4 * (k * n + c) + 4), 4 * (k * arm.length + i)));
    const gesture: ClipDef = { name: 'gesture', fps: 30, nFrames: full.nFrames, joints: arm, r, loop: false };
    const out = retargeted(gesture, s, s);
    expect(out.joints).toEqual(['rightUpperArm', 'rightLowerArm', 'rightHand', 'rightThumbProximal', 'rightThumbDistal', 'rightIndexProximal', 'rightMiddleProximal']);
    expect(out.t).toBeUndefined();
  });

  it('keeps a bone the source lacks at its rest, and the bones below it follow the source', () => {
    const target = createReferenceHumanoid();
    const source = withoutJoint(target, 'upperChest');
    expect(source.humanoid.upperChest).toBeUndefined();
    const clip = randomClip(source, mulberry32(11), 6, 0.8);
    const result = retargetClip(clip, source, target);
    if (!result.ok) throw new Error('retarget failed');
    expect(result.clip.joints).not.toContain('upperChest');
    expect(result.diagnostics.map((d) => d.code)).toContain('retarget/bones-missing');
    const ws = playWorld(source, clip), wt = playWorld(target, result.clip);
    for (let k = 0; k < clip.nFrames; k++) {
      for (const bone of ['neck', 'head', 'leftHand', 'rightUpperArm'] as const) {
        const js = source.humanoid[bone] as number, jt = target.humanoid[bone] as number;
        expect(quatAngleDeg(ws.r[k], 4 * js, wt.r[k], 4 * jt)).toBeLessThan(0.1);
        const d = Math.hypot(ws.t[k][3 * js] - wt.t[k][3 * jt], ws.t[k][3 * js + 1] - wt.t[k][3 * jt + 1], ws.t[k][3 * js + 2] - wt.t[k][3 * jt + 2]);
        expect(d).toBeLessThan(0.001);
      }
    }
  });
});

/** The skeleton without joint `name`: its children hang from its parent (identity rests). */
function withoutJoint(s: SkeletonDef, name: string): SkeletonDef {
  const gone = s.jointNames.indexOf(name);
  const specs: JointSpec[] = [];
  for (let j = 0; j < s.parents.length; j++) {
    if (j === gone) continue;
    let p = s.parents[j];
    const t: [number, number, number] = [s.restT[3 * j], s.restT[3 * j + 1], s.restT[3 * j + 2]];
    if (p === gone) {
      for (let a = 0; a < 3; a++) t[a] += s.restT[3 * gone + a];
      p = s.parents[gone];
    }
    const bone = s.jointNames[j] as HumanoidBoneName;
    specs.push({ name: s.jointNames[j], parent: p < 0 ? null : s.jointNames[p], t, bone });
  }
  return createSkeletonDef(specs);
}
