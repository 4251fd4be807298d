import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createBuiltinSkeleton } from '../../../src/assets/humanoid/index.ts';
import type { ImportSuccess } from '../../../src/assets/import/index.ts';
import { traceClip, type ClipTrace } from '../../../src/assets/merge/index.ts';
import { retargetClip } from '../../../src/assets/retarget/index.ts';
import { bindClip, sampleClip, type ClipDef } from '../../../src/core/clip/index.ts';
import type { Diagnostic } from '../../../src/core/diagnostics/index.ts';
import { createPose } from '../../../src/core/pose/index.ts';
import { computeWorldTransforms, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { HAS_FIXTURES, loadFixture } from './fixture-files.ts';
import { contactReport, groundTravel } from './gait.ts';

// The issue's bounds: never loosened.
const FOOT_BOUND_M = 0.03;
const HEAD_BOUND = 0.05;
const STRIDE_BOUND = 0.15;

const builtin = createBuiltinSkeleton();

/** Mean leg length at rest: upper leg to lower leg to foot joint, both sides. */
function legLength(s: SkeletonDef): number {
  const n = s.parents.length, t = new Float32Array(3 * n), r = new Float32Array(4 * n);
  computeWorldTransforms(s, s.restT, s.restR, t, r);
  const d = (a: number, b: number): number => Math.hypot(t[3 * b] - t[3 * a], t[3 * b + 1] - t[3 * a + 1], t[3 * b + 2] - t[3 * a + 2]);
  const h = s.humanoid as Record<string, number>;
  return (['left', 'right'] as const).reduce((sum, side) => sum + d(h[`${side}UpperLeg`], h[`${side}LowerLeg`]) + d(h[`${side}LowerLeg`], h[`${side}Foot`]), 0) / 2;
}

const mean = (a: Float64Array): number => a.reduce((x, y) => x + y, 0) / a.length;

/** A clip retargeted onto the built-in humanoid, traced (30 Hz) on both skeletons, with the measures the bounds look at. */
interface Measured {
  readonly clip: ClipDef;
  readonly diagnostics: readonly Diagnostic[];
  readonly source: ClipTrace;
  readonly target: ClipTrace;
  readonly contactFrames: number;
  /** The largest |lowest sole| at contact frames, metres. */
  readonly footWorst: number;
  /** Mean head height over the clip / the built-in humanoid's head height, less 1. */
  readonly headError: number;
  /** The largest per-frame difference of the head height relative to rest, target vs source. */
  readonly headFollow: number;
  /** Target stride / (source stride * leg-length ratio), or NaN for a clip that does not step. */
  readonly strideRatio: number;
}

const table: string[] = [];

function measure(file: string, r: ImportSuccess, clipName?: string): Measured {
  const source = clipName === undefined ? r.clips[0] : r.clips.find((c) => c.name === clipName);
  if (!source) throw new Error(`${file}: no clip ${clipName}`);
  const rt = retargetClip(source, r.skeleton, builtin);
  if (!rt.ok) throw new Error(rt.diagnostics.map((d) => d.message).join('; '));
  const ts = traceClip(r.skeleton, source), tt = traceClip(builtin, rt.clip);
  const contact = contactReport(tt, source.loop);
  let headFollow = 0;
  for (let k = 0; k < tt.nFrames; k++) headFollow = Math.max(headFollow, Math.abs(tt.headY[k] / tt.rest.headY - ts.headY[k] / ts.rest.headY));
  const strideS = groundTravel(ts), strideT = groundTravel(tt);
  const strideRatio = strideS > 0.1 ? strideT / (strideS * (legLength(builtin) / legLength(r.skeleton))) : NaN;
  const m = { clip: rt.clip, diagnostics: rt.diagnostics, source: ts, target: tt, contactFrames: contact.frames.length, footWorst: contact.worst, headError: mean(tt.headY) / tt.rest.headY - 1, headFollow, strideRatio };
  table.push(`${`${file} ${source.name}`.padEnd(34)} contact ${String(m.contactFrames).padStart(3)}/${String(tt.nFrames).padEnd(4)} foot ${(1000 * m.footWorst).toFixed(1).padStart(5)} mm  head ${(100 * m.headError).toFixed(1).padStart(5)} %  follows ${(100 * headFollow).toFixed(1).padStart(4)} %  stride x${Number.isNaN(strideRatio) ? '  -  ' : strideRatio.toFixed(3)}`);
  return m;
}

function expectOnTheFloor(m: Measured, minContactFrames: number): void {
  expect(m.target.finite).toBe(true);
  expect(m.contactFrames, 'contact frames').toBeGreaterThanOrEqual(minContactFrames);
  expect(m.footWorst, 'lowest foot at contact frames, m').toBeLessThanOrEqual(FOOT_BOUND_M);
  expect(Math.abs(m.headError), 'mean head height vs the built-in humanoid').toBeLessThanOrEqual(HEAD_BOUND);
  expect(m.headFollow, 'head height relative to rest, frame by frame vs the source').toBeLessThanOrEqual(HEAD_BOUND);
}

afterAll(() => {
  if (table.length > 0) console.log(`retargeted onto the built-in humanoid (30 Hz)\n${table.join('\n')}`);
});

describe.skipIf(!HAS_FIXTURES)('RobotExpressive.glb retargeted onto the built-in humanoid', () => {
  let r: ImportSuccess;
  beforeAll(async () => { r = await loadFixture('characters/RobotExpressive.glb'); });

  it('walks (Walking) with the lowest foot within 3 cm of the floor at contact, the head within 5%, the stride within 15%', () => {
    const m = measure('RobotExpressive', r, 'Walking');
    expectOnTheFloor(m, 8);
    expect(Math.abs(m.strideRatio - 1), `stride ratio ${m.strideRatio}`).toBeLessThanOrEqual(STRIDE_BOUND);
    // the walk is in place: it steps (the stride is long), and the retarget keeps it in place
    expect(groundTravel(m.source)).toBeGreaterThan(0.5);
    expect(Math.abs(m.target.hips[3 * (m.target.nFrames - 1) + 2] - m.target.hips[2])).toBeLessThan(0.05);
  });

  it('waves (Wave) standing on the floor with the head within 5%', () => {
    const m = measure('RobotExpressive', r, 'Wave');
    expectOnTheFloor(m, m.target.nFrames);
    expect(m.clip.joints).toContain('rightUpperArm');
  });
});

describe.skipIf(!HAS_FIXTURES)('CesiumMan.glb retargeted onto the built-in humanoid', () => {
  let r: ImportSuccess;
  beforeAll(async () => { r = await loadFixture('characters/CesiumMan.glb'); });

  it('maps by topology and says which bones it lacks', () => {
    expect(r.mapping.method.hips).toBe('topology');
    expect(r.mapping.lacks).toEqual(expect.arrayContaining(['no shoulders', 'no fingers', 'no eyes']));
    // no head joint: the leaf at the top of its neck stands in for the head
    const head = r.skeleton.humanoid.head as number;
    expect(r.skeleton.parents[head]).toBe(r.skeleton.humanoid.neck);
    expect(Array.from(r.skeleton.parents).includes(head)).toBe(false);
  });

  it('walks retargeted with the same foot bounds and the neck\'s top as the head height', () => {
    const m = measure('CesiumMan', r);
    expectOnTheFloor(m, 4);
    // the retarget names the built-in humanoid's bones CesiumMan lacks (they keep their rest)
    const lacking = m.diagnostics.find((d) => d.code === 'retarget/bones-missing')?.message ?? '';
    for (const bone of ['leftShoulder', 'rightShoulder', 'leftEye', 'leftIndexProximal']) expect(lacking).toContain(bone);
    expect(Math.abs(m.strideRatio - 1), `stride ratio ${m.strideRatio}`).toBeLessThanOrEqual(STRIDE_BOUND);
  });
});

describe.skipIf(!HAS_FIXTURES)('sphere.vrm and idle_loop.vrma', () => {
  it('sphere.vrm maps from its declared map', async () => {
    const r = await loadFixture('characters/sphere.vrm');
    expect(Object.keys(r.mapping.bones)).toHaveLength(22);
    expect(Object.values(r.mapping.method).every((m) => m === 'declared')).toBe(true);
    expect(r.mapping.missing).toEqual([]);
  });

  it('idle_loop.vrma plays on the built-in humanoid: no NaN, feet on the floor, head within 5%', async () => {
    const r = await loadFixture('motion/idle_loop.vrma');
    const m = measure('idle_loop', r);
    expectOnTheFloor(m, m.target.nFrames);
  });
});

describe.skipIf(!HAS_FIXTURES)('pirouette.bvh retargeted onto the built-in humanoid', () => {
  it('plays without NaN and with the hips above the floor, every frame at 120 Hz', async () => {
    const r = await loadFixture('motion/pirouette.bvh');
    expect(r.clips[0].nFrames).toBe(592);
    expect(r.clips[0].fps).toBe(120);
    const rt = retargetClip(r.clips[0], r.skeleton, builtin);
    if (!rt.ok) throw new Error('retarget failed');
    const t = traceClip(builtin, rt.clip, { fps: 120 });
    expect(t.nFrames).toBe(592);
    expect(t.finite).toBe(true);
    for (let i = 0; i < rt.clip.r.length; i++) expect(Number.isFinite(rt.clip.r[i])).toBe(true);
    expect(Math.min(...t.hipsY)).toBeGreaterThan(0.5);
    expect(Math.min(...t.hipsY)).toBeLessThan(Math.min(...t.headY));
  });
});

/** Every frame of `clip` on `skeleton` at 30 Hz, model-space positions. */
function playOwn(s: SkeletonDef, clip: ClipDef): Float32Array[] {
  const bound = bindClip(clip, s), pose = createPose(s), n = s.parents.length, out: Float32Array[] = [];
  const nFrames = Math.floor(((clip.nFrames - 1) / clip.fps) * 30) + 1;
  for (let k = 0; k < nFrames; k++) {
    pose.t.set(s.restT); pose.r.set(s.restR);
    sampleClip(bound, { time: k / 30 }, pose);
    const t = new Float32Array(3 * n), r = new Float32Array(4 * n);
    computeWorldTransforms(s, pose.t, pose.r, t, r);
    out.push(t);
  }
  return out;
}

describe.skipIf(!HAS_FIXTURES)('Fox.glb, a quadruped', () => {
  it('imports as a non-humanoid, plays its three clips on its own skeleton, and cannot be retargeted', async () => {
    const r = await loadFixture('characters/Fox.glb');
    expect(r.mapping.isHumanoid).toBe(false);
    expect(r.report.lacks).toEqual(['not a humanoid']);
    expect(r.clips.map((c) => c.name)).toEqual(['Survey', 'Walk', 'Run']);
    for (const clip of r.clips) {
      expect(bindClip(clip, r.skeleton).missing).toEqual([]);
      const frames = playOwn(r.skeleton, clip);
      expect(frames.length).toBeGreaterThan(10);
      let moved = 0;
      for (const f of frames) {
        expect(f.every(Number.isFinite)).toBe(true);
        for (let i = 0; i < f.length; i++) moved = Math.max(moved, Math.abs(f[i] - frames[0][i]));
      }
      expect(moved, `${clip.name}: largest joint travel from the first frame, m`).toBeGreaterThan(0.05);
    }
    const rt = retargetClip(r.clips[1], r.skeleton, builtin);
    expect(rt.ok).toBe(false);
    expect(rt.diagnostics.map((d) => d.code)).toEqual(['retarget/missing-hips']);
  });
});
