import { describe, expect, it } from 'vitest';
import { BONE_NAME_TABLE, CORE_BONES, mapHumanoid, parseBoneName } from '../../../src/assets/import/index.ts';
import {
  createReferenceHumanoid, createSkeletonDef, type HumanoidBoneName, type JointSpec, type SkeletonDef,
} from '../../../src/core/skeleton/index.ts';

/** The reference humanoid with its joints renamed (bones left out keep their canonical names). */
function renamed(names: Partial<Record<HumanoidBoneName, string>>, ref: SkeletonDef = createReferenceHumanoid()): SkeletonDef {
  const nameOf = (j: number): string => names[ref.jointNames[j] as HumanoidBoneName] ?? ref.jointNames[j];
  const specs: JointSpec[] = ref.jointNames.map((_, j) => ({
    name: nameOf(j),
    parent: ref.parents[j] >= 0 ? nameOf(ref.parents[j]) : null,
    t: [ref.restT[3 * j], ref.restT[3 * j + 1], ref.restT[3 * j + 2]],
    r: [ref.restR[4 * j], ref.restR[4 * j + 1], ref.restR[4 * j + 2], ref.restR[4 * j + 3]],
  }));
  return createSkeletonDef(specs);
}

/** Left-side names and their right twins: 'L' -> 'R' in the given spots. */
function sided(left: Partial<Record<HumanoidBoneName, string>>, toRight: (s: string) => string): Partial<Record<HumanoidBoneName, string>> {
  const out: Partial<Record<HumanoidBoneName, string>> = { ...left };
  for (const [bone, name] of Object.entries(left)) {
    if (bone.startsWith('left')) out[`right${bone.slice(4)}` as HumanoidBoneName] = toRight(name as string);
  }
  return out;
}

const CONVENTIONS: Record<string, Partial<Record<HumanoidBoneName, string>>> = {
  mixamo: sided({
    hips: 'mixamorig:Hips', spine: 'mixamorig:Spine', chest: 'mixamorig:Spine1', upperChest: 'mixamorig:Spine2', neck: 'mixamorig:Neck', head: 'mixamorig:Head',
    leftEye: 'mixamorig:LeftEye', leftUpperLeg: 'mixamorig:LeftUpLeg', leftLowerLeg: 'mixamorig:LeftLeg', leftFoot: 'mixamorig:LeftFoot', leftToes: 'mixamorig:LeftToeBase',
    leftShoulder: 'mixamorig:LeftShoulder', leftUpperArm: 'mixamorig:LeftArm', leftLowerArm: 'mixamorig:LeftForeArm', leftHand: 'mixamorig:LeftHand',
    leftThumbProximal: 'mixamorig:LeftHandThumb1', leftThumbDistal: 'mixamorig:LeftHandThumb2', leftIndexProximal: 'mixamorig:LeftHandIndex1', leftMiddleProximal: 'mixamorig:LeftHandMiddle1',
  }, (s) => s.replace('Left', 'Right')),
  mixamoFlat: sided({
    hips: 'mixamorigHips', spine: 'mixamorigSpine', chest: 'mixamorigSpine1', upperChest: 'mixamorigSpine2', neck: 'mixamorigNeck', head: 'mixamorigHead',
    leftEye: 'mixamorigLeftEye', leftUpperLeg: 'mixamorigLeftUpLeg', leftLowerLeg: 'mixamorigLeftLeg', leftFoot: 'mixamorigLeftFoot', leftToes: 'mixamorigLeftToeBase',
    leftShoulder: 'mixamorigLeftShoulder', leftUpperArm: 'mixamorigLeftArm', leftLowerArm: 'mixamorigLeftForeArm', leftHand: 'mixamorigLeftHand',
  }, (s) => s.replace('Left', 'Right')),
  mixamoBare: sided({
    hips: 'Hips', spine: 'Spine', chest: 'Spine1', upperChest: 'Spine2', neck: 'Neck', head: 'Head', leftEye: 'LeftEye',
    leftUpperLeg: 'LeftUpLeg', leftLowerLeg: 'LeftLeg', leftFoot: 'LeftFoot', leftToes: 'LeftToeBase',
    leftShoulder: 'LeftShoulder', leftUpperArm: 'LeftArm', leftLowerArm: 'LeftForeArm', leftHand: 'LeftHand',
  }, (s) => s.replace('Left', 'Right')),
  rigify: sided({
    hips: 'DEF-spine', spine: 'DEF-spine.001', chest: 'DEF-spine.002', upperChest: 'DEF-spine.003', neck: 'DEF-spine.004', head: 'DEF-spine.005',
    leftEye: 'ORG-eye.L', leftUpperLeg: 'DEF-thigh.L', leftLowerLeg: 'DEF-shin.L', leftFoot: 'DEF-foot.L', leftToes: 'DEF-toe.L',
    leftShoulder: 'DEF-shoulder.L', leftUpperArm: 'DEF-upper_arm.L', leftLowerArm: 'DEF-forearm.L', leftHand: 'DEF-hand.L',
    leftThumbProximal: 'DEF-thumb.01.L', leftThumbDistal: 'DEF-thumb.02.L', leftIndexProximal: 'DEF-f_index.01.L', leftMiddleProximal: 'DEF-f_middle.01.L',
  }, (s) => s.replace(/\.L$/, '.R')),
  blender: sided({
    hips: 'Hips', spine: 'Spine', chest: 'Chest', upperChest: 'UpperChest', neck: 'Neck', head: 'Head', leftEye: 'Eye_L',
    leftUpperLeg: 'thigh_L', leftLowerLeg: 'shin_L', leftFoot: 'foot_L', leftToes: 'toe_L',
    leftShoulder: 'shoulder_L', leftUpperArm: 'upper_arm_L', leftLowerArm: 'forearm_L', leftHand: 'hand_L',
  }, (s) => s.replace(/_L$/, '_R')),
  unreal: sided({
    hips: 'pelvis', spine: 'spine_01', chest: 'spine_02', upperChest: 'spine_03', neck: 'neck_01', head: 'head', leftEye: 'eye_l',
    leftUpperLeg: 'thigh_l', leftLowerLeg: 'calf_l', leftFoot: 'foot_l', leftToes: 'ball_l',
    leftShoulder: 'clavicle_l', leftUpperArm: 'upperarm_l', leftLowerArm: 'lowerarm_l', leftHand: 'hand_l',
    leftThumbProximal: 'thumb_01_l', leftThumbDistal: 'thumb_02_l', leftIndexProximal: 'index_01_l', leftMiddleProximal: 'middle_01_l',
  }, (s) => s.replace(/_l$/, '_r')),
  characterCreator: sided({
    hips: 'CC_Base_Hip', spine: 'CC_Base_Waist', chest: 'CC_Base_Spine01', upperChest: 'CC_Base_Spine02', neck: 'CC_Base_NeckTwist01', head: 'CC_Base_Head',
    leftEye: 'CC_Base_L_Eye', leftUpperLeg: 'CC_Base_L_Thigh', leftLowerLeg: 'CC_Base_L_Calf', leftFoot: 'CC_Base_L_Foot', leftToes: 'CC_Base_L_ToeBase',
    leftShoulder: 'CC_Base_L_Clavicle', leftUpperArm: 'CC_Base_L_Upperarm', leftLowerArm: 'CC_Base_L_Forearm', leftHand: 'CC_Base_L_Hand',
    leftThumbProximal: 'CC_Base_L_Thumb1', leftThumbDistal: 'CC_Base_L_Thumb2', leftIndexProximal: 'CC_Base_L_Index1', leftMiddleProximal: 'CC_Base_L_Mid1',
  }, (s) => s.replace('_L_', '_R_')),
  robotExpressive: sided({
    hips: 'Body', spine: 'Abdomen', chest: 'Torso', upperChest: 'Chest2', neck: 'Neck', head: 'Head',
    leftUpperLeg: 'UpperLeg.L', leftLowerLeg: 'LowerLeg.L', leftFoot: 'Foot.L', leftToes: 'Toes.L',
    leftShoulder: 'Shoulder.L', leftUpperArm: 'UpperArm.L', leftLowerArm: 'LowerArm.L', leftHand: 'Palm2.L',
  }, (s) => s.replace(/\.L$/, '.R')),
  dazPoser: sided({
    hips: 'hip', spine: 'abdomen', chest: 'chest', upperChest: 'chestUpper', neck: 'neck', head: 'head', leftEye: 'lEye',
    leftUpperLeg: 'lThigh', leftLowerLeg: 'lShin', leftFoot: 'lFoot', leftToes: 'lToe',
    leftShoulder: 'lCollar', leftUpperArm: 'lShldr', leftLowerArm: 'lForeArm', leftHand: 'lHand',
    leftThumbProximal: 'lThumb1', leftThumbDistal: 'lThumb2', leftIndexProximal: 'lIndex1', leftMiddleProximal: 'lMid1',
  }, (s) => s.replace(/^l/, 'r')),
  vroid: sided({
    hips: 'J_Bip_C_Hips', spine: 'J_Bip_C_Spine', chest: 'J_Bip_C_Chest', upperChest: 'J_Bip_C_UpperChest', neck: 'J_Bip_C_Neck', head: 'J_Bip_C_Head',
    leftEye: 'J_Adj_L_FaceEye', leftUpperLeg: 'J_Bip_L_UpperLeg', leftLowerLeg: 'J_Bip_L_LowerLeg', leftFoot: 'J_Bip_L_Foot', leftToes: 'J_Bip_L_ToeBase',
    leftShoulder: 'J_Bip_L_Shoulder', leftUpperArm: 'J_Bip_L_UpperArm', leftLowerArm: 'J_Bip_L_LowerArm', leftHand: 'J_Bip_L_Hand',
  }, (s) => s.replace('_L_', '_R_')),
};

const BODY_BONES: HumanoidBoneName[] = [
  ...CORE_BONES, 'upperChest', 'leftShoulder', 'rightShoulder', 'leftToes', 'rightToes',
];

describe('mapHumanoid by name', () => {
  for (const [convention, names] of Object.entries(CONVENTIONS)) {
    it(`maps every body bone of a ${convention} rig to the joint of that name`, () => {
      const m = mapHumanoid(renamed(names));
      for (const bone of BODY_BONES) expect(m.bones[bone], `${convention} ${bone}`).toBe(names[bone] ?? bone);
      expect(m.missing).toEqual([]);
      expect(m.isHumanoid).toBe(true);
      expect(m.confidence).toBeGreaterThan(0.9);
      expect(m.diagnostics.filter((d) => d.code === 'import/name-rejected')).toEqual([]);
    });
  }

  it('maps Mixamo, Unreal, Daz and Rigify fingers in chain order (thumb 1 is the metacarpal)', () => {
    for (const convention of ['mixamo', 'unreal', 'dazPoser', 'rigify', 'characterCreator']) {
      const names = CONVENTIONS[convention];
      const m = mapHumanoid(renamed(names));
      expect(m.bones.leftThumbMetacarpal, convention).toBe(names.leftThumbProximal);
      expect(m.bones.leftThumbProximal, convention).toBe(names.leftThumbDistal);
      expect(m.bones.leftIndexProximal, convention).toBe(names.leftIndexProximal);
      expect(m.bones.rightMiddleProximal, convention).toBe(names.rightMiddleProximal);
    }
  });

  it('takes the canonical VRM names as they are', () => {
    const m = mapHumanoid(createReferenceHumanoid());
    for (const bone of BODY_BONES) expect(m.bones[bone]).toBe(bone);
    expect(m.method.hips).toBe('name');
  });

  it('says which method found each bone', () => {
    const m = mapHumanoid(renamed(CONVENTIONS.rigify));
    expect(m.method.leftUpperLeg).toBe('name');
    expect(m.method.hips).toBe('topology'); // Rigify's DEF-spine is the pelvis: found as the legs' and spine's common ancestor
  });
});

describe('mapHumanoid by topology', () => {
  const opaque = (): SkeletonDef => {
    const ref = createReferenceHumanoid();
    const names: Partial<Record<HumanoidBoneName, string>> = {};
    ref.jointNames.forEach((bone, j) => { names[bone as HumanoidBoneName] = `j${(j * 7) % 32}_${j}`; });
    return renamed(names, ref);
  };

  it('maps the core bones of a rig whose names say nothing, left at +X', () => {
    const s = opaque();
    const ref = createReferenceHumanoid();
    const m = mapHumanoid(s);
    for (const bone of [...CORE_BONES, 'leftToes', 'rightToes', 'leftShoulder', 'rightShoulder'] as HumanoidBoneName[]) {
      expect(m.bones[bone], bone).toBe(s.jointNames[ref.jointNames.indexOf(bone)]);
      expect(m.method[bone]).toBe('topology');
    }
    expect(m.isHumanoid).toBe(true);
    expect(m.confidence).toBeLessThan(0.9);
  });

  it('rejects a name match that breaks the chain and falls back to the shape', () => {
    // the left eye is called LeftHand: a hand in the head is no hand
    const s = renamed({ leftEye: 'LeftHand', leftHand: 'wrist_joint_x' });
    const m = mapHumanoid(s);
    expect(m.bones.leftHand).toBe('wrist_joint_x');
    expect(m.method.leftHand).toBe('topology');
    expect(m.unmapped).toContain('LeftHand');
    const rejected = m.diagnostics.filter((d) => d.code === 'import/name-rejected');
    expect(rejected).toHaveLength(1);
    expect(rejected[0].message).toContain('LeftHand');
  });

  it('moves the hips to the joint that holds both legs and the spine when the named one does not', () => {
    // RobotExpressive's layout: Body holds the legs and Hips, Hips holds the spine
    const specs: JointSpec[] = [
      { name: 'Body', parent: null, t: [0, 1, 0] },
      { name: 'Hips', parent: 'Body', t: [0, 0.02, 0] },
      { name: 'Spine', parent: 'Hips', t: [0, 0.15, 0] },
      { name: 'Chest', parent: 'Spine', t: [0, 0.2, 0] },
      { name: 'Neck', parent: 'Chest', t: [0, 0.2, 0] },
      { name: 'Head', parent: 'Neck', t: [0, 0.1, 0] },
      { name: 'UpperArm.L', parent: 'Chest', t: [0.2, 0.15, 0] },
      { name: 'LowerArm.L', parent: 'UpperArm.L', t: [0.3, 0, 0] },
      { name: 'Hand.L', parent: 'LowerArm.L', t: [0.25, 0, 0] },
      { name: 'UpperArm.R', parent: 'Chest', t: [-0.2, 0.15, 0] },
      { name: 'LowerArm.R', parent: 'UpperArm.R', t: [-0.3, 0, 0] },
      { name: 'Hand.R', parent: 'LowerArm.R', t: [-0.25, 0, 0] },
      { name: 'UpperLeg.L', parent: 'Body', t: [0.1, -0.05, 0] },
      { name: 'LowerLeg.L', parent: 'UpperLeg.L', t: [0, -0.45, 0] },
      { name: 'Foot.L', parent: 'LowerLeg.L', t: [0, -0.42, 0] },
      { name: 'UpperLeg.R', parent: 'Body', t: [-0.1, -0.05, 0] },
      { name: 'LowerLeg.R', parent: 'UpperLeg.R', t: [0, -0.45, 0] },
      { name: 'Foot.R', parent: 'LowerLeg.R', t: [0, -0.42, 0] },
    ];
    const m = mapHumanoid(createSkeletonDef(specs));
    expect(m.bones.hips).toBe('Body');
    expect(m.bones.spine).toBe('Spine');
    expect(m.unmapped).toContain('Hips');
    expect(m.diagnostics.some((d) => d.code === 'import/name-rejected' && d.message.includes('"Hips"'))).toBe(true);
  });

  it('lets the declared map win over names', () => {
    const m = mapHumanoid(renamed(CONVENTIONS.mixamoBare), { leftHand: 'LeftForeArm', leftLowerArm: 'LeftArm' });
    expect(m.bones.leftHand).toBe('LeftForeArm');
    expect(m.method.leftHand).toBe('declared');
  });
});

describe('the bone name table', () => {
  it('reads sides, prefixes and helper joints', () => {
    expect(parseBoneName('mixamorig:LeftForeArm')).toMatchObject({ kind: 'lowerArm', side: 'left' });
    expect(parseBoneName('DEF-upper_arm.R')).toMatchObject({ kind: 'upperArm', side: 'right' });
    expect(parseBoneName('CC_Base_R_Thigh')).toMatchObject({ kind: 'upperLeg', side: 'right' });
    expect(parseBoneName('rShldr')).toMatchObject({ kind: 'upperArm', side: 'right' });
    expect(parseBoneName('ball_r')).toMatchObject({ kind: 'toes', side: 'right' });
    expect(parseBoneName('HeadTop_End').kind).toBeNull();
    expect(parseBoneName('ik_foot_l').kind).toBeNull();
    expect(parseBoneName('upperarm_twist_01_l').kind).toBeNull();
    expect(parseBoneName('PoleTarget.L').kind).toBeNull();
  });

  it('is exported with an entry for every table key it documents', () => {
    for (const key of ['hips', 'pelvis', 'upleg', 'thigh', 'calf', 'shin', 'forearm', 'shldr', 'collar', 'clavicle', 'ball', 'toebase', 'abdomen', 'torso']) {
      expect(BONE_NAME_TABLE[key], key).toBeDefined();
    }
  });
});
