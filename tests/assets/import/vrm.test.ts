import { describe, expect, it } from 'vitest';
import { importGltf, importVrma } from '../../../src/assets/import/index.ts';
import { clipDuration } from '../../../src/core/clip/index.ts';
import { createReferenceHumanoid, type HumanoidBoneName } from '../../../src/core/skeleton/index.ts';
import { humanoidSpec, toGlb } from './gltf-builder.ts';

const REF = createReferenceHumanoid();

/** The reference humanoid under opaque joint names, so that only a declared map can map it. */
function opaque(): ReturnType<typeof humanoidSpec> {
  const names: Partial<Record<HumanoidBoneName, string>> = {};
  REF.jointNames.forEach((bone, j) => { names[bone as HumanoidBoneName] = `bone_${j}`; });
  return humanoidSpec({ names });
}

describe('VRM humanoid maps', () => {
  it('reads a VRM 1.0 map (VRMC_vrm) and takes it as declared', async () => {
    const { spec, jointNode } = opaque();
    const humanBones: Record<string, { node: number }> = {};
    for (const bone of REF.jointNames) humanBones[bone] = { node: jointNode(bone as HumanoidBoneName) };
    const r = await importGltf(toGlb({ ...spec, extensions: { VRMC_vrm: { specVersion: '1.0', humanoid: { humanBones } } }, extensionsUsed: ['VRMC_vrm'] }));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.report.format).toBe('vrm1');
    for (const bone of REF.jointNames) {
      expect(r.mapping.bones[bone as HumanoidBoneName]).toBe(`bone_${REF.jointNames.indexOf(bone)}`);
      expect(r.mapping.method[bone as HumanoidBoneName]).toBe('declared');
    }
    expect(r.mapping.confidence).toBe(1);
  });

  it("moves VRM 0.x thumb names to VRM 1.0's and adds declared nodes the skin left out", async () => {
    const { spec, jointNode } = opaque();
    const head = jointNode('head');
    spec.skins = [(spec.skins as number[][])[0].filter((n) => n !== head)];
    const humanBones = [
      ...(['hips', 'spine', 'chest', 'neck', 'head', 'leftUpperArm', 'leftLowerArm', 'leftHand', 'rightUpperArm', 'rightLowerArm', 'rightHand',
        'leftUpperLeg', 'leftLowerLeg', 'leftFoot', 'rightUpperLeg', 'rightLowerLeg', 'rightFoot'] as const).map((bone) => ({ bone, node: jointNode(bone) })),
      { bone: 'leftThumbProximal', node: jointNode('leftThumbProximal') },
      { bone: 'leftThumbIntermediate', node: jointNode('leftThumbDistal') },
    ];
    const r = await importGltf(toGlb({ ...spec, extensions: { VRM: { humanoid: { humanBones } } } }));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.mapping.bones.head).toBe(`bone_${REF.jointNames.indexOf('head')}`);
    expect(r.skeleton.humanoid.head).toBeDefined();
    expect(r.mapping.bones.leftThumbMetacarpal).toBe(`bone_${REF.jointNames.indexOf('leftThumbProximal')}`);
    expect(r.mapping.bones.leftThumbProximal).toBe(`bone_${REF.jointNames.indexOf('leftThumbDistal')}`);
  });
});

describe('VRM animation', () => {
  it('keys its clip on canonical bones and bakes nodes between them', async () => {
    const { spec, jointNode } = opaque();
    const humanBones: Record<string, { node: number }> = {};
    for (const bone of ['hips', 'spine', 'head', 'leftUpperLeg', 'leftLowerLeg', 'leftFoot', 'rightUpperLeg', 'rightLowerLeg', 'rightFoot', 'leftUpperArm', 'rightUpperArm']) {
      humanBones[bone] = { node: jointNode(bone as HumanoidBoneName) };
    }
    const times = [0, 0.5, 1, 1.5, 2];
    const s = Math.sin(Math.PI / 12), c = Math.cos(Math.PI / 12);
    const chest = jointNode('chest'); // not declared: its motion lands on the head
    const r = await importVrma(toGlb({
      ...spec, skins: [],
      extensions: { VRMC_vrm_animation: { specVersion: '1.0', humanoid: { humanBones } } },
      animations: [{ name: 'nod', channels: [
        { node: chest, path: 'rotation', times, values: [0, 0, 0, 1, s, 0, 0, c, 0, 0, 0, 1, s, 0, 0, c, 0, 0, 0, 1] },
        { node: jointNode('hips'), path: 'translation', times, values: [0, 0.99, 0, 0, 0.97, 0, 0, 0.99, 0, 0, 0.97, 0, 0, 0.99, 0] },
      ] }],
    }));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.report.format).toBe('vrma');
    expect(r.skeleton.jointNames).toEqual(expect.arrayContaining(Object.keys(humanBones)));
    expect(r.skeleton.jointNames).toHaveLength(Object.keys(humanBones).length);
    const clip = r.clips[0];
    expect(clip.name).toBe('nod');
    expect([...clip.joints].sort()).toEqual(['head', 'hips', 'leftUpperArm', 'rightUpperArm']);
    expect(clipDuration(clip)).toBeCloseTo(2, 6);
    expect(clip.loop).toBe(true);
  });
});
