import { describe, expect, it } from 'vitest';
import { importGltf, type ImportSuccess } from '../../../src/assets/import/index.ts';
import { computeWorldTransforms, createReferenceHumanoid, type HumanoidBoneName, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { humanoidSpec, toGlb, toGltfJson, type HumanoidSpecOptions } from './gltf-builder.ts';

const S = Math.SQRT1_2;
/** Quaternions (x y z w). */
const ROT_X_90: [number, number, number, number] = [S, 0, 0, S]; // +Y up becomes +Z up, +Z forward becomes -Y
const ROT_X_M90: [number, number, number, number] = [-S, 0, 0, S];
const ROT_Y_180: [number, number, number, number] = [0, 1, 0, 0];

async function imported(options: HumanoidSpecOptions, importOptions: { heightM?: number } = {}, json = false): Promise<ImportSuccess> {
  const { spec } = humanoidSpec(options);
  const r = await importGltf(json ? toGltfJson(spec) : toGlb(spec), importOptions);
  if (!r.ok) throw new Error(r.diagnostics.map((d) => d.message).join('; '));
  return r;
}

function world(s: SkeletonDef): (bone: HumanoidBoneName) => [number, number, number] {
  const n = s.parents.length, t = new Float32Array(3 * n), r = new Float32Array(4 * n);
  computeWorldTransforms(s, s.restT, s.restR, t, r);
  return (bone) => { const j = s.humanoid[bone] as number; return [t[3 * j], t[3 * j + 1], t[3 * j + 2]]; };
}

/** The reference humanoid's own world positions, for comparison. */
const REF = world((() => { const s = createReferenceHumanoid(); return { ...s, humanoid: Object.fromEntries(s.jointNames.map((n, j) => [n, j])) }; })());

function expectLikeReference(r: ImportSuccess, tolerance = 0.02, height = 1.75): void {
  const p = world(r.skeleton), k = height / 1.75;
  for (const bone of ['hips', 'head', 'leftHand', 'rightHand', 'leftFoot', 'rightToes'] as HumanoidBoneName[]) {
    const a = p(bone), b = REF(bone);
    // same shape, lifted so that the floor is y = 0 (the reference's feet are at its floor already)
    for (let c = 0; c < 3; c++) expect(Math.abs(a[c] - k * b[c]), `${bone}[${c}]`).toBeLessThan(tolerance);
  }
}

describe('normalization', () => {
  it('keeps a Y-up, metre, +Z-facing humanoid as it is', async () => {
    const r = await imported({});
    expect(r.report.rescaled).toBe(false);
    expect(r.report.upAxis).toBe('+Y');
    expect(r.report.forwardAxis).toBe('+Z');
    expect(Math.abs(r.report.heightM - 1.75)).toBeLessThan(0.03);
    expectLikeReference(r);
    expect(r.report.restPose).toBe('T-pose');
  });

  it("bakes Mixamo's centimetres under a 0.01 armature that also turns Z-up into Y-up", async () => {
    const r = await imported({ unitsPerMetre: 100, frame: ROT_X_90, armature: { r: ROT_X_M90, s: [0.01, 0.01, 0.01] } });
    expect(r.report.rescaled).toBe(false);
    expect(r.report.sourceUpAxis).toBe('+Z');
    expectLikeReference(r);
  });

  it('bakes an armature at 100 over joints in hundredths (RobotExpressive)', async () => {
    const r = await imported({ unitsPerMetre: 0.01, armature: { s: [100, 100, 100] } });
    expect(r.report.rescaled).toBe(false);
    expectLikeReference(r);
  });

  it('bakes an extra 0.1 on the root', async () => {
    const r = await imported({ unitsPerMetre: 10, armature: { s: [0.1, 0.1, 0.1] } }, {}, true);
    expect(r.report.scale).toBe(1);
    expectLikeReference(r);
  });

  it('stands a Z-up export (facing -Y, no converting node) upright, facing +Z', async () => {
    const r = await imported({ frame: ROT_X_90 });
    expect(r.report.upAxis).toBe('+Z');
    expect(r.report.forwardAxis).toBe('-Y');
    expect(r.diagnostics.some((d) => d.code === 'import/reoriented')).toBe(true);
    expectLikeReference(r);
  });

  it('turns a character facing -Z (VRM 0.x) around, its left to +X', async () => {
    const r = await imported({ frame: ROT_Y_180 });
    expect(r.report.forwardAxis).toBe('-Z');
    expect(r.report.facingFrom).toBe('toes');
    expectLikeReference(r);
  });

  it('rescales an implausible height to 1.75 m and says so, with the original', async () => {
    const r = await imported({ height: 1.0 });
    expect(r.report.rescaled).toBe(true);
    expect(Math.abs(r.report.originalHeight - 1.0)).toBeLessThan(0.03);
    expect(Math.abs(r.report.heightM - 1.75)).toBeLessThan(1e-6);
    expect(r.diagnostics.some((d) => d.code === 'import/rescaled')).toBe(true);
    expectLikeReference(r, 0.04);
  });

  it('guesses the unit from the height: a 175-unit skeleton is in centimetres', async () => {
    const r = await imported({ unitsPerMetre: 100 });
    expect(r.report.units).toBe('cm');
    expect(r.report.rescaled).toBe(true);
    expectLikeReference(r);
  });

  it('scales to the height asked for', async () => {
    const r = await imported({}, { heightM: 1.6 });
    expect(r.report.rescaled).toBe(true);
    expect(Math.abs(r.report.heightM - 1.6)).toBeLessThan(1e-6);
    expectLikeReference(r, 0.03, 1.6);
  });

  it('leaves an A-pose as it is and reports it, with the arm angle', async () => {
    const down = Math.PI / 8; // 45 degrees about Z: the left arm swings down, the right one too
    const r = await imported({ leftArmR: [0, 0, -Math.sin(down), Math.cos(down)], rightArmR: [0, 0, Math.sin(down), Math.cos(down)] });
    expect(r.report.restPose).toBe('A-pose');
    expect(Math.abs(r.report.armAngleDeg - 45)).toBeLessThan(1);
    const p = world(r.skeleton);
    expect(p('leftHand')[1]).toBeLessThan(p('leftUpperArm')[1] - 0.3);
  });
});
