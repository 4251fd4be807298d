import { beforeAll, describe, expect, it } from 'vitest';
import { CORE_BONES, importGltf, importVrma, type ImportSuccess } from '../../../src/assets/import/index.ts';
import { clipDuration, type ClipDef } from '../../../src/core/clip/index.ts';
import { computeWorldTransforms, type HumanoidBoneName, type SkeletonDef } from '../../../src/core/skeleton/index.ts';
import { HAS_FIXTURES, readFixture } from './fixtures.ts';

async function load(path: string): Promise<ImportSuccess> {
  const bytes = readFixture(path);
  const fileName = path.split('/').pop() as string;
  const r = path.endsWith('.vrma') ? await importVrma(bytes, { fileName }) : await importGltf(bytes, { fileName });
  if (!r.ok) throw new Error(`${path}: ${r.diagnostics.map((d) => d.message).join('; ')}`);
  return r;
}

/** Rest world positions, 3 per joint. */
function restWorld(s: SkeletonDef): Float32Array {
  const n = s.parents.length;
  const t = new Float32Array(3 * n), r = new Float32Array(4 * n);
  computeWorldTransforms(s, s.restT, s.restR, t, r);
  return t;
}

/** World positions of a clip frame on its skeleton (channels by joint name). */
function frameWorld(s: SkeletonDef, clip: ClipDef, k: number): Float32Array {
  const n = s.parents.length, c = clip.joints.length;
  const lt = s.restT.slice(), lr = s.restR.slice();
  clip.joints.forEach((name, ci) => {
    const j = s.jointNames.indexOf(name) >= 0 ? s.jointNames.indexOf(name) : (s.humanoid[name as HumanoidBoneName] ?? -1);
    if (j < 0) return;
    lr.set(clip.r.subarray(4 * (k * c + ci), 4 * (k * c + ci) + 4), 4 * j);
    if (clip.t) lt.set(clip.t.subarray(3 * (k * c + ci), 3 * (k * c + ci) + 3), 3 * j);
  });
  const t = new Float32Array(3 * n), r = new Float32Array(4 * n);
  computeWorldTransforms(s, lt, lr, t, r);
  return t;
}

const y = (w: Float32Array, s: SkeletonDef, bone: HumanoidBoneName): number => w[3 * (s.humanoid[bone] as number) + 1];
const x = (w: Float32Array, s: SkeletonDef, bone: HumanoidBoneName): number => w[3 * (s.humanoid[bone] as number)];

function expectParentsFirst(s: SkeletonDef): void {
  for (let j = 0; j < s.parents.length; j++) expect(s.parents[j]).toBeLessThan(j);
  expect(new Set(s.jointNames).size).toBe(s.jointNames.length);
}

function expectUpright(r: ImportSuccess): void {
  const s = r.skeleton, w = restWorld(s);
  const top = y(w, s, s.humanoid.head !== undefined ? 'head' : 'neck');
  expect(top).toBeGreaterThan(y(w, s, 'hips'));
  expect(y(w, s, 'hips')).toBeGreaterThan(y(w, s, 'leftFoot'));
  expect(y(w, s, 'hips')).toBeGreaterThan(y(w, s, 'rightFoot'));
  expect(x(w, s, 'leftUpperArm')).toBeGreaterThan(0); // faces +Z: its left is +X
  expect(x(w, s, 'rightUpperArm')).toBeLessThan(0);
  expect(x(w, s, 'leftUpperLeg')).toBeGreaterThan(x(w, s, 'rightUpperLeg'));
  expect(r.report.heightM).toBeGreaterThanOrEqual(1.5);
  expect(r.report.heightM).toBeLessThanOrEqual(2.0);
}

describe.skipIf(!HAS_FIXTURES)('RobotExpressive.glb', () => {
  let r: ImportSuccess;
  beforeAll(async () => { r = await load('characters/RobotExpressive.glb'); });

  it('maps the 17 core bones though its legs hang from Body, its hands are Palm joints and its feet IK targets', () => {
    expect(r.mapping.missing).toEqual([]);
    for (const bone of CORE_BONES) expect(r.skeleton.humanoid[bone], bone).toBeDefined();
    expect(r.mapping.bones.hips).toBe('Body');
    expect(r.mapping.bones.leftHand).toMatch(/^Palm\d\.L$/);
    expect(r.mapping.bones.leftFoot).toBe('Foot.L');
    expect(r.mapping.bones.rightFoot).toBe('Foot.R');
    expect(r.mapping.bones.leftUpperArm).toBe('UpperArm.L');
    expect(r.diagnostics.some((d) => d.code === 'import/foot-outside-chain')).toBe(true);
    expect(r.diagnostics.some((d) => d.code === 'import/name-rejected' && d.message.includes('"Hips"'))).toBe(true);
  });

  it('stands upright, facing +Z, 1.5 to 2.0 m tall or rescaled and saying so', () => {
    expectUpright(r);
    expect(r.skeleton.jointNames).toHaveLength(43);
    expectParentsFirst(r.skeleton);
    if (r.report.rescaled) expect(r.diagnostics.some((d) => d.code === 'import/rescaled')).toBe(true);
    expect(r.report.sourceUpAxis).toBe('+Z'); // the armature is Z-up under a converting node
  });

  it('keeps its 14 clips, Walking and Wave among them, with their durations', () => {
    expect(r.clips).toHaveLength(14);
    const names = r.clips.map((c) => c.name);
    for (const n of ['Idle', 'Walking', 'Running', 'Wave', 'Sitting', 'Standing', 'Jump', 'Yes', 'No', 'ThumbsUp']) expect(names).toContain(n);
    const walking = r.clips.find((c) => c.name === 'Walking') as ClipDef;
    expect(Math.abs(clipDuration(walking) - 0.9583)).toBeLessThan(1e-3);
    expect(walking.fps).toBe(24);
    expect(walking.nFrames).toBe(24);
    for (const j of walking.joints) expect(r.skeleton.jointNames).toContain(j);
  });

  it('walks on the floor: the lower foot joint stays near y = 0, the head high', () => {
    const s = r.skeleton, walking = r.clips.find((c) => c.name === 'Walking') as ClipDef;
    let lowest = Infinity;
    for (let k = 0; k < walking.nFrames; k++) {
      const w = frameWorld(s, walking, k);
      const low = Math.min(y(w, s, 'leftFoot'), y(w, s, 'rightFoot'));
      lowest = Math.min(lowest, low);
      expect(low).toBeGreaterThan(-0.05);
      expect(low).toBeLessThan(0.2);
      expect(y(w, s, 'head')).toBeGreaterThan(1.0);
    }
    expect(lowest).toBeLessThan(0.08);
  });
});

describe.skipIf(!HAS_FIXTURES)('CesiumMan.glb', () => {
  let r: ImportSuccess;
  beforeAll(async () => { r = await load('characters/CesiumMan.glb'); });

  it('maps by topology where its names say nothing, and says what it lacks', () => {
    for (const bone of ['hips', 'spine', 'leftUpperLeg', 'leftLowerLeg', 'leftFoot', 'leftUpperArm', 'rightLowerArm'] as const) {
      expect(r.mapping.method[bone], bone).toBe('topology');
    }
    expect(r.mapping.bones.leftUpperLeg).toBe('leg_joint_L_1');
    expect(r.mapping.bones.rightUpperLeg).toBe('leg_joint_R_1');
    expect(r.mapping.bones.leftUpperArm).toBe('Skeleton_arm_joint_L__4_');
    expect(r.mapping.bones.leftToes).toBe('leg_joint_L_5');
    expect(r.mapping.lacks).toEqual(expect.arrayContaining(['no shoulders', 'no fingers', 'no eyes']));
    expect(r.report.lacks).toEqual(r.mapping.lacks);
  });

  it('stands upright after import though it is Z-up: head and neck above hips above feet', () => {
    expectUpright(r);
    const s = r.skeleton, w = restWorld(s);
    expect(y(w, s, 'neck')).toBeGreaterThan(y(w, s, 'hips'));
    expect(r.report.sourceUpAxis).toBe('+Z');
    expect(r.report.facingFrom).toBe('toes');
    expect(w[3 * (s.humanoid.leftToes as number) + 2]).toBeGreaterThan(w[3 * (s.humanoid.leftFoot as number) + 2]);
  });

  it('keeps its walk (named after the file) and warns once that scale channels were ignored', () => {
    expect(r.clips).toHaveLength(1);
    expect(r.clips[0].name).toBe('CesiumMan');
    expect(r.diagnostics.filter((d) => d.code === 'import/scale-ignored')).toHaveLength(1);
    const s = r.skeleton, clip = r.clips[0];
    for (let k = 0; k < clip.nFrames; k += 4) {
      const w = frameWorld(s, clip, k);
      expect(y(w, s, 'head')).toBeGreaterThan(y(w, s, 'hips'));
      // its walk floats a little (both feet leave the ground for a few frames in the source)
      expect(Math.min(y(w, s, 'leftToes'), y(w, s, 'rightToes'))).toBeLessThan(0.2);
      expect(Math.min(y(w, s, 'leftToes'), y(w, s, 'rightToes'))).toBeGreaterThan(-0.05);
    }
  });
});

describe.skipIf(!HAS_FIXTURES)('sphere.vrm', () => {
  it('maps its 22 bones from the declared VRM 0.x map and turns from -Z to face +Z', async () => {
    const r = await load('characters/sphere.vrm');
    expect(r.report.format).toBe('vrm0');
    expect(Object.keys(r.mapping.bones)).toHaveLength(22);
    for (const bone of Object.keys(r.mapping.bones)) expect(r.mapping.method[bone as HumanoidBoneName]).toBe('declared');
    expect(r.mapping.bones.leftUpperArm).toBe('UpperArm.L');
    expect(r.report.forwardAxis).toBe('-Z');
    expectUpright(r);
  });
});

describe.skipIf(!HAS_FIXTURES)('idle_loop.vrma', () => {
  it('gives one clip on canonical bones with the file duration', async () => {
    const r = await load('motion/idle_loop.vrma');
    expect(r.report.format).toBe('vrma');
    expect(r.clips).toHaveLength(1);
    const clip = r.clips[0];
    expect(Math.abs(clipDuration(clip) - 10.375)).toBeLessThan(1e-3);
    expect(clip.joints).toHaveLength(22);
    for (const j of clip.joints) expect(Object.keys(r.mapping.bones)).toContain(j);
    expect(clip.joints).toContain('hips');
    expect(clip.t).toBeDefined();
    expect(clip.loop).toBe(true);
    for (let i = 0; i < clip.r.length; i++) expect(Number.isFinite(clip.r[i])).toBe(true);
    expectUpright(r);
  });
});

describe.skipIf(!HAS_FIXTURES)('Fox.glb', () => {
  it('imports as a non-humanoid that keeps its three clips, without an error', async () => {
    const r = await load('characters/Fox.glb');
    expect(r.mapping.isHumanoid).toBe(false);
    expect(r.report.lacks).toEqual(['not a humanoid']);
    expect(r.mapping.confidence).toBeLessThanOrEqual(0.1);
    expect(r.mapping.bones).toEqual({});
    expect(r.skeleton.humanoid).toEqual({});
    expect(r.skeleton.jointNames).toHaveLength(24);
    expect(r.clips.map((c) => c.name)).toEqual(['Survey', 'Walk', 'Run']);
    expect(r.diagnostics.some((d) => d.code === 'import/not-humanoid')).toBe(true);
    expect(r.diagnostics.some((d) => d.severity === 'error')).toBe(false);
    expect(r.report.rescaled).toBe(false);
  });
});

describe.skipIf(!HAS_FIXTURES)('SimpleSkin.gltf', () => {
  it('imports its two joints and one clip from the embedded buffer', async () => {
    const r = await load('characters/SimpleSkin.gltf');
    expect(r.report.format).toBe('gltf');
    expect(r.skeleton.jointNames).toEqual(['node1', 'node2']);
    expect(Array.from(r.skeleton.parents)).toEqual([-1, 0]);
    expect(r.clips).toHaveLength(1);
    expect(r.clips[0].joints).toEqual(['node2']);
    expect(Math.abs(clipDuration(r.clips[0]) - 5.5)).toBeLessThan(1e-6);
    expect(Array.from(r.skeleton.restT.subarray(0, 3))).toEqual([0, 1, 0]);
  });
});
