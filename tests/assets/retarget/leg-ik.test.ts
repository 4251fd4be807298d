import { describe, expect, it } from 'vitest';
import { legMetrics, retargetClip } from '../../../src/assets/retarget/index.ts';
import type { ClipDef } from '../../../src/core/clip/index.ts';
import { createReferenceHumanoid, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { quatAngleDeg } from '../../helpers/quat.ts';
import { makeWalkClip, playWorld, restWorld } from './fixtures.ts';

function copy(s: SkeletonDef): SkeletonDef & { restT: Float32Array; restR: Float32Array } {
  return { jointNames: [...s.jointNames], parents: s.parents.slice(), restT: s.restT.slice(), restR: s.restR.slice(), humanoid: { ...s.humanoid } };
}

/** The reference humanoid with thighs `thigh` and shins `shin` times as long (the hips raised or lowered to stand). */
function withLegProportions(s: SkeletonDef, thigh: number, shin: number): SkeletonDef {
  const out = copy(s), h = s.humanoid;
  let drop = 0;
  for (const side of ['left', 'right'] as const) {
    const knee = h[`${side}LowerLeg`] as number, ankle = h[`${side}Foot`] as number;
    if (side === 'left') drop = -(s.restT[3 * knee + 1] * (thigh - 1) + s.restT[3 * ankle + 1] * (shin - 1));
    for (let e = 0; e < 3; e++) { out.restT[3 * knee + e] *= thigh; out.restT[3 * ankle + e] *= shin; }
  }
  out.restT[3 * (h.hips as number) + 1] += drop;
  return out;
}

/** One frame: every joint at rest, the hips' translation included. */
function restClip(s: SkeletonDef): ClipDef {
  return { name: 'rest', fps: 30, nFrames: 2, joints: [...s.jointNames], r: new Float32Array([...s.restR, ...s.restR]), t: new Float32Array([...s.restT, ...s.restT]), loop: false };
}

const dist = (a: Float32Array, i: number, b: Float32Array | Float64Array, j: number): number => Math.hypot(a[3 * i] - b[3 * j], a[3 * i + 1] - b[3 * j + 1], a[3 * i + 2] - b[3 * j + 2]);

describe('foot placement when retargeting (two-bone leg IK)', () => {
  it('puts each ankle where the source\'s is, relative to rest and scaled, though thigh : shin differ (0.75 : 1.25)', () => {
    const target = createReferenceHumanoid();
    const source = withLegProportions(target, 0.75, 1.25);
    const walk = makeWalkClip(source, { fps: 30, cycles: 1 });
    const withIk = retargetClip(walk, source, target), withoutIk = retargetClip(walk, source, target, { legIk: false });
    if (!withIk.ok || !withoutIk.ok) throw new Error('retarget failed');
    expect(withIk.legRatio).toBeCloseTo(1, 6); // same chain length
    const ws = playWorld(source, walk), wi = playWorld(target, withIk.clip), wn = playWorld(target, withoutIk.clip);
    const rs = restWorld(source).t, rt = restWorld(target).t;
    let worstIk = 0, worstFk = 0;
    for (let k = 0; k < walk.nFrames; k++) {
      for (const bone of ['leftFoot', 'rightFoot'] as const) {
        const js = source.humanoid[bone] as number, jt = target.humanoid[bone] as number;
        const goal = new Float64Array(3);
        for (let e = 0; e < 3; e++) goal[e] = rt[3 * jt + e] + withIk.legRatio * (ws.t[k][3 * js + e] - rs[3 * js + e]);
        worstIk = Math.max(worstIk, dist(wi.t[k], jt, goal, 0));
        worstFk = Math.max(worstFk, dist(wn.t[k], jt, goal, 0));
      }
    }
    expect(worstIk, 'ankle from its goal with IK, m').toBeLessThan(1e-3);
    expect(worstFk, 'without IK the ankle is off by centimetres').toBeGreaterThan(0.01);
  });

  it('maps standing to standing: a rest with bent knees onto a straight-legged target stands straight on the floor', () => {
    const target = createReferenceHumanoid();
    const source = copy(target), h = target.humanoid;
    // knees bent 40 degrees at rest: thighs 20 forward, shins 20 back, feet level; the hips lowered to stand
    const q = (deg: number): number[] => [Math.sin((deg * Math.PI) / 360), 0, 0, Math.cos((deg * Math.PI) / 360)];
    for (const side of ['left', 'right'] as const) {
      source.restR.set(q(-20), 4 * (h[`${side}UpperLeg`] as number));
      source.restR.set(q(40), 4 * (h[`${side}LowerLeg`] as number));
      source.restR.set(q(-20), 4 * (h[`${side}Foot`] as number));
    }
    const lift = restWorld(source).t[3 * (h.leftFoot as number) + 1] - restWorld(target).t[3 * (h.leftFoot as number) + 1];
    source.restT[3 * (h.hips as number) + 1] -= lift;
    const r = retargetClip(restClip(source), source, target);
    if (!r.ok) throw new Error('retarget failed');
    expect(r.diagnostics.find((d) => d.code === 'retarget/rest-aligned')?.message).toMatch(/leftUpperLeg \(20 deg\)/);
    const w = playWorld(target, r.clip).t[0], rest = restWorld(target).t;
    for (const bone of ['hips', 'head', 'leftFoot', 'rightFoot', 'leftToes', 'rightToes'] as const) {
      expect(dist(w, h[bone] as number, rest, h[bone] as number), bone).toBeLessThan(1e-3);
    }
  });

  it('aligns feet by their heading only: a foot pointing steeply down to its ball at rest stays flat on the target', () => {
    const target = createReferenceHumanoid();
    const source = copy(target), h = target.humanoid;
    for (const side of ['left', 'right'] as const) source.restT.set([0, -0.06, 0.035], 3 * (h[`${side}Toes`] as number));
    const r = retargetClip(restClip(source), source, target);
    if (!r.ok) throw new Error('retarget failed');
    const played = playWorld(target, r.clip), restR = restWorld(target).r;
    for (const bone of ['leftFoot', 'rightFoot'] as const) {
      expect(quatAngleDeg(played.r[0], 4 * (h[bone] as number), restR, 4 * (h[bone] as number))).toBeLessThan(0.1);
    }
  });

  it('scales by the leg chain (thigh + shin), not by how far the hips joint is above the ankles', () => {
    const s = copy(createReferenceHumanoid()), h = s.humanoid;
    const m0 = legMetrics(s);
    // the hips joint 5 cm below the hip joints (RobotExpressive's Body): its children move up to stay put
    s.restT[3 * (h.hips as number) + 1] -= 0.05;
    for (let j = 0; j < s.parents.length; j++) if (s.parents[j] === h.hips) s.restT[3 * j + 1] += 0.05;
    const m1 = legMetrics(s);
    if (!m0 || !m1) throw new Error('no legs');
    expect(m1.legLength).toBeCloseTo(m0.legLength - 0.05, 5);
    expect(m1.chainLength).toBeCloseTo(m0.chainLength, 5);
    const rest = restWorld(s).t;
    const chain = dist(rest, h.leftUpperLeg as number, rest, h.leftLowerLeg as number) + dist(rest, h.leftLowerLeg as number, rest, h.leftFoot as number);
    expect(m1.chainLength).toBeCloseTo(chain, 5);
  });
});
