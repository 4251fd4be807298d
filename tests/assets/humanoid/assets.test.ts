import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { NodeIO } from '@gltf-transform/core';
import { describe, expect, it } from 'vitest';
import type { ClipDef } from '../../../src/core/clip/index.ts';
import {
  BUILTIN_HUMANOID_KIND, BUILTIN_VARIANTS, buildHumanoidGlb, buildVariantAsset, CharacterManifestSchema,
  createBuiltinSkeleton, createCharacterManifest, serializeCharacterManifest,
} from '../../../src/assets/index.ts';

/** Where `npm run assets` writes (the committed files), from the project root vitest runs in. */
const DIR = join(process.cwd(), 'public/assets/characters');
const sha256 = (bytes: Uint8Array): string => createHash('sha256').update(bytes).digest('hex');
const built = await Promise.all(BUILTIN_VARIANTS.map(buildVariantAsset));

/** A two-frame clip on two joints, with translations on the hips and every kind of metadata. */
function makeClip(): ClipDef {
  const joints = ['hips', 'leftLowerArm'];
  const r = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0.5, Math.sqrt(0.75), 0, 0.3826834, 0, 0.9238795]);
  const t = new Float32Array([0, 0.96, 0, 0.1, 0.2, 0.3, 0, 0.95, 0.02, 0.4, 0.5, 0.6]);
  return {
    name: 'testWalk', fps: 30, nFrames: 2, joints, r, t, loop: true,
    events: [{ name: 'footstep', time: 0.02 }], speed: 1.3, velocity: [0, 0, 1.3],
    footContacts: [{ foot: 'left', start: 0, end: 0.02 }],
  };
}

describe('the committed character files (public/assets/characters)', () => {
  it.each(BUILTIN_VARIANTS.map((v, i) => [v.id, i] as const))('hold %s.glb exactly as the generator makes it (run `npm run assets` after changing it)', (id, i) => {
    const committed = readFileSync(join(DIR, `${id}.glb`));
    expect(sha256(built[i].glb)).toBe(sha256(committed));
  });

  it('hold the manifest the generator makes, listing every variant with its height and clips', () => {
    const text = readFileSync(join(DIR, 'manifest.json'), 'utf8');
    expect(text).toBe(serializeCharacterManifest(createCharacterManifest(built.map((b) => b.entry))));
    const manifest = CharacterManifestSchema.parse(JSON.parse(text));
    expect(manifest.characters.map((c) => c.id)).toEqual(BUILTIN_VARIANTS.map((v) => v.id));
    expect(manifest.characters.map((c) => c.height)).toEqual(BUILTIN_VARIANTS.map((v) => v.height));
  });
});

describe('buildHumanoidGlb', () => {
  it('gives byte-identical files for the same variant and clips', async () => {
    const a = await buildHumanoidGlb(BUILTIN_VARIANTS[1], [makeClip()]);
    const b = await buildHumanoidGlb(BUILTIN_VARIANTS[1], [makeClip()]);
    expect(sha256(a)).toBe(sha256(b));
  });

  it('re-reads with NodeIO as one skinned mesh on 36 joint nodes named by canonical bones', async () => {
    const doc = await new NodeIO().readBinary(built[0].glb);
    const root = doc.getRoot();
    const skeleton = createBuiltinSkeleton({ height: BUILTIN_VARIANTS[0].height, build: BUILTIN_VARIANTS[0].build, headRatio: BUILTIN_VARIANTS[0].headRatio });
    const [skin] = root.listSkins();
    expect(root.listSkins()).toHaveLength(1);
    expect(skin.listJoints().map((n) => n.getName())).toEqual(skeleton.jointNames);
    expect(skin.getInverseBindMatrices()!.getCount()).toBe(36);
    const hips = skin.listJoints()[0];
    expect(hips.getTranslation()[1]).toBeCloseTo(skeleton.restT[1], 6);
    const [mesh] = root.listMeshes();
    const prim = mesh.listPrimitives()[0];
    for (const a of ['POSITION', 'NORMAL', 'COLOR_0', 'JOINTS_0', 'WEIGHTS_0']) expect(prim.getAttribute(a)).not.toBeNull();
    const body = root.listNodes().find((n) => n.getMesh() === mesh)!;
    expect(body.getSkin()).toBe(skin);
    const max = prim.getAttribute('POSITION')!.getMax([0, 0, 0]);
    expect(Math.abs(max[1] - BUILTIN_VARIANTS[0].height)).toBeLessThan(0.01);
    expect((root.getExtras() as { adapt: { kind: string } }).adapt.kind).toBe(BUILTIN_HUMANOID_KIND);
  });

  it('writes one LINEAR animation per clip, rotations and translations at k / fps, metadata in extras', async () => {
    const clip = makeClip();
    const doc = await new NodeIO().readBinary(await buildHumanoidGlb(BUILTIN_VARIANTS[0], [clip]));
    const [animation] = doc.getRoot().listAnimations();
    expect(doc.getRoot().listAnimations()).toHaveLength(1);
    expect(animation.getName()).toBe('testWalk');
    const channels = animation.listChannels().map((c) => `${c.getTargetNode()!.getName()}.${c.getTargetPath()}`);
    expect(channels).toEqual(['hips.rotation', 'hips.translation', 'leftLowerArm.rotation', 'leftLowerArm.translation']);
    const sampler = animation.listChannels()[2].getSampler()!;
    expect(sampler.getInterpolation()).toBe('LINEAR');
    expect([...sampler.getInput()!.getArray()!]).toEqual([0, Math.fround(1 / 30)]);
    expect([...sampler.getOutput()!.getArray()!.slice(4, 8)]).toEqual([...clip.r.slice(12, 16)]);
    expect(animation.getExtras()).toEqual({
      fps: 30, nFrames: 2, loop: true, joints: ['hips', 'leftLowerArm'],
      events: [{ name: 'footstep', time: 0.02 }], footContacts: [{ foot: 'left', start: 0, end: 0.02 }],
      speed: 1.3, velocity: [0, 0, 1.3],
    });
  });

  it('leaves out a translation track that holds the rest offset in every frame', async () => {
    const skeleton = createBuiltinSkeleton();
    const elbow = skeleton.humanoid.leftLowerArm!;
    const clip = makeClip();
    const t = clip.t!.slice();
    for (const k of [0, 1]) t.set(skeleton.restT.subarray(3 * elbow, 3 * elbow + 3), (k * 2 + 1) * 3);
    const doc = await new NodeIO().readBinary(await buildHumanoidGlb(BUILTIN_VARIANTS[0], [{ ...clip, t }]));
    const channels = doc.getRoot().listAnimations()[0].listChannels().map((c) => `${c.getTargetNode()!.getName()}.${c.getTargetPath()}`);
    expect(channels).toEqual(['hips.rotation', 'hips.translation', 'leftLowerArm.rotation']);
  });

  it('leaves out the channels of joints the skeleton lacks', async () => {
    const clip = { ...makeClip(), joints: ['hips', 'leftRingProximal'] };
    const doc = await new NodeIO().readBinary(await buildHumanoidGlb(BUILTIN_VARIANTS[0], [clip]));
    const names = doc.getRoot().listAnimations()[0].listChannels().map((c) => c.getTargetNode()!.getName());
    expect(names).toEqual(['hips', 'hips']);
  });
});
