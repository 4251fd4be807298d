/**
 * Leg IK onto uneven ground, measured: walking up a slope and over a 10 cm step, the
 * planted toes stand within 1 cm of the ground height under them (plus the toes' own height
 * above the floor in the clips), the knees never bend backwards and nothing is NaN.
 */
import { describe, expect, test } from 'vitest';
import type { GroundQuery } from '../../../src/core/coordinator/index.ts';
import type { LocomotionParams } from '../../../src/choreographers/locomotion/index.ts';
import { HeightField, heightFieldFromTriangles } from '../../../src/core/ground/index.ts';
import { computeWorldTransforms } from '../../../src/core/skeleton/index.ts';
import { makeRig, type LocoRig } from './rig.ts';
import { drive, straight } from './scenarios.ts';

/** A plane rising `grade` m per m along +Z, from triangles. */
function slope(grade: number): GroundQuery {
  const p = [-5, -5 * grade, -5, 5, -5 * grade, -5, 5, 20 * grade, 20, -5, 20 * grade, 20];
  return heightFieldFromTriangles(p, [0, 1, 2, 0, 2, 3], 0.05);
}

/** Flat at 0, then up `height` m from z = `at` on (a 2 cm wide edge). */
function step(at: number, height: number): GroundQuery {
  const cell = 0.02, nx = 3, nz = Math.round(20 / cell) + 1;
  const heights = new Float32Array(nx * nz);
  for (let iz = 0; iz < nz; iz++) for (let ix = 0; ix < nx; ix++) heights[iz * nx + ix] = -5 + iz * cell >= at ? height : 0;
  return new HeightField({ originX: -1, originZ: -5, cellSize: cell, nx, nz, heights });
}

interface GroundReport { worstGap: number; worstAt: number; planted: number; worstKnee: number; finite: boolean; endY: number }

function walkOver(ground: GroundQuery, speed: number, seconds: number, startZ = 0, params: Partial<LocomotionParams> = {}): GroundReport {
  const rig: LocoRig = makeRig(params, ground);
  rig.root.position[2] = startZ;
  const io = new Float64Array(6);
  io[2] = startZ; ground.sample(io, 0); rig.root.position[1] = io[1];
  const s = rig.skeleton, h = s.humanoid;
  // the toes' height above the floor in the clips while planted: the rest pose's
  const n = s.parents.length, wt = new Float64Array(3 * n), wr = new Float64Array(4 * n);
  computeWorldTransforms(s, s.restT, s.restR, wt, wr);
  const legs = [[h.leftUpperLeg, h.leftLowerLeg, h.leftFoot, h.leftToes], [h.rightUpperLeg, h.rightLowerLeg, h.rightFoot, h.rightToes]] as number[][];
  const toesHeight = wt[3 * legs[0][3] + 1];
  const r: GroundReport = { worstGap: 0, worstAt: 0, planted: 0, worstKnee: 0, finite: true, endY: 0 };
  const p = new Float64Array(3), g = new Float64Array(6);
  drive(rig, straight(speed), seconds, () => {
    for (let k = 0; k < rig.shadow.r.length; k++) if (!Number.isFinite(rig.shadow.r[k])) r.finite = false;
    for (let k = 0; k < rig.shadow.t.length; k++) if (!Number.isFinite(rig.shadow.t[k])) r.finite = false;
    for (let f = 0; f < 2; f++) {
      const [u, l, a, toes] = legs[f];
      // knee bent backwards: the bend (thigh x shin) against the hinge axis, the character's
      // +X (left) while walking straight ahead; normal walking bends it the positive way
      const tx = rig.wt[3 * l] - rig.wt[3 * u], ty = rig.wt[3 * l + 1] - rig.wt[3 * u + 1], tz = rig.wt[3 * l + 2] - rig.wt[3 * u + 2];
      const sx = rig.wt[3 * a] - rig.wt[3 * l], sy = rig.wt[3 * a + 1] - rig.wt[3 * l + 1], sz = rig.wt[3 * a + 2] - rig.wt[3 * l + 2];
      const bend = (ty * sz - tz * sy) / (Math.hypot(tx, ty, tz) * Math.hypot(sx, sy, sz));
      r.worstKnee = Math.max(r.worstKnee, -bend); // > 0: bent the wrong way (sine of the angle)
      if (rig.state.contact[f] !== 1) continue;
      rig.world(toes, p, 0);
      g[0] = p[0]; g[2] = p[2];
      ground.sample(g, 0);
      const gap = Math.abs(p[1] - g[1] - toesHeight);
      if (gap > r.worstGap) { r.worstGap = gap; r.worstAt = rig.frame.time; }
      r.planted++;
    }
  }, ground);
  r.endY = rig.root.position[1];
  return r;
}

describe('leg IK onto uneven ground', () => {
  test('walking up a 15% slope: planted toes within 1 cm of the ground, no knee bent backwards, all finite', () => {
    const r = walkOver(slope(0.15), 1.4, 6);
    console.log(`[locomotion] slope: worst planted gap ${(r.worstGap * 100).toFixed(2)} cm (t=${r.worstAt.toFixed(2)} s) over ${r.planted} planted foot-frames; knee bent backwards at most ${(Math.asin(Math.max(0, r.worstKnee)) * 180 / Math.PI).toFixed(2)} deg`);
    expect(r.finite).toBe(true);
    expect(r.planted).toBeGreaterThan(200);
    expect(r.worstGap).toBeLessThan(0.01);
    expect(r.worstKnee).toBeLessThan(Math.sin(Math.PI / 180));
  });

  test('walking over a 10 cm step up and down: the same bars', () => {
    for (const height of [0.1, -0.1]) {
      const r = walkOver(step(2, height), 1.4, 4, 0);
      console.log(`[locomotion] step ${height > 0 ? 'up' : 'down'} 10 cm: worst planted gap ${(r.worstGap * 100).toFixed(2)} cm (t=${r.worstAt.toFixed(2)} s) over ${r.planted} planted foot-frames; knee bent backwards at most ${(Math.asin(Math.max(0, r.worstKnee)) * 180 / Math.PI).toFixed(2)} deg`);
      expect(r.finite).toBe(true);
      expect(r.endY).toBeCloseTo(height, 6); // it did cross the step
      expect(r.worstGap).toBeLessThan(0.01);
      expect(r.worstKnee).toBeLessThan(Math.sin(Math.PI / 180));
    }
  });

  test('a root standing 2 m above the ground query (a flat default under a raised navmesh) keeps the clips\' own foot heights', () => {
    const withIk = makeRig(), without = makeRig({ groundIk: false });
    let worst = 0;
    for (const rig of [withIk, without]) rig.root.position[1] = 2;
    for (let k = 0; k < 120; k++) {
      for (const rig of [withIk, without]) {
        rig.root.velocity[2] = 1.4;
        rig.step();
        rig.root.position[2] += 1.4 / 60;
      }
      for (let i = 0; i < withIk.shadow.t.length; i++) worst = Math.max(worst, Math.abs(withIk.shadow.t[i] - without.shadow.t[i]));
    }
    expect(worst).toBeLessThan(1e-6);
    expect(withIk.state.hipsDrop).toBeGreaterThan(-0.05); // no drop toward the far ground
  });

  test('without ground IK the slope leaves planted feet off the ground (the measurement can fail)', () => {
    const r = walkOver(slope(0.15), 1.4, 4, 0, { groundIk: false });
    console.log(`[locomotion] slope without ground IK: worst planted gap ${(r.worstGap * 100).toFixed(2)} cm`);
    expect(r.worstGap).toBeGreaterThan(0.01);
  });
});
