import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { qFromAxisAngle } from '../../src/core/math/index.ts';
import { computeWorldTransforms, createReferenceHumanoid } from '../../src/core/skeleton/index.ts';
import { BUILTIN_VARIANTS, createBuiltinSkeleton } from '../../src/assets/index.ts';
import { loadCharacterView } from '../../src/viewer/index.ts';
import { sampleAllocations } from '../helpers/allocation.ts';

const variant = BUILTIN_VARIANTS[0];
const skeleton = createBuiltinSkeleton({ height: variant.height, build: variant.build, headRatio: variant.headRatio });
const n = skeleton.parents.length;

/** The committed GLB of the first variant, as an ArrayBuffer of its own. */
function glbBytes(): ArrayBuffer {
  const b = readFileSync(join(process.cwd(), 'public/assets/characters', `${variant.id}.glb`));
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
}

/** Rest translations, with the left elbow bent 90 degrees about +Y. */
function bentPose(): { t: Float32Array; r: Float32Array } {
  const r = skeleton.restR.slice();
  qFromAxisAngle(r, 4 * skeleton.humanoid.leftLowerArm!, 0, 1, 0, Math.PI / 2);
  return { t: skeleton.restT.slice(), r };
}

describe('loadCharacterView', () => {
  it('binds every joint of the skeleton to the bone of the same name', async () => {
    const view = await loadCharacterView(glbBytes(), skeleton);
    expect(view.jointBones).toHaveLength(n);
    view.jointBones.forEach((bone, j) => expect(bone?.name).toBe(skeleton.jointNames[j]));
    expect(view.bones.size).toBe(n);
    view.dispose();
  });

  it('poses the bones from a core pose: the hand lands where forward kinematics puts it', async () => {
    const view = await loadCharacterView(glbBytes(), skeleton);
    const { t, r } = bentPose();
    view.setPose(t, r);
    view.object.updateMatrixWorld(true);
    const worldT = new Float32Array(3 * n), worldR = new Float32Array(4 * n);
    computeWorldTransforms(skeleton, t, r, worldT, worldR);
    const hand = skeleton.humanoid.leftHand!;
    const p = view.jointBones[hand]!.getWorldPosition(new THREE.Vector3());
    expect(p.distanceTo(new THREE.Vector3(worldT[3 * hand], worldT[3 * hand + 1], worldT[3 * hand + 2]))).toBeLessThan(1e-5);
    // the hand swung from +X to -Z about the elbow
    expect(p.z).toBeLessThan(-0.2);
    view.dispose();
  });

  it('moves the skinned mesh with the bones', async () => {
    const view = await loadCharacterView(glbBytes(), skeleton);
    let mesh: THREE.SkinnedMesh | null = null;
    view.object.traverse((o) => { if ((o as THREE.SkinnedMesh).isSkinnedMesh) mesh = o as THREE.SkinnedMesh; });
    const body = mesh as unknown as THREE.SkinnedMesh;
    const { t, r } = bentPose();
    view.setPose(t, r);
    view.object.updateMatrixWorld(true);
    body.skeleton.update();
    // the vertex furthest out along +X at rest (a fingertip) must have moved towards -Z
    const pos = body.geometry.getAttribute('position');
    let tip = 0;
    for (let v = 0; v < pos.count; v++) if (pos.getX(v) > pos.getX(tip)) tip = v;
    const posed = body.getVertexPosition(tip, new THREE.Vector3());
    expect(posed.z).toBeLessThan(-0.3);
    view.dispose();
  });

  it('writes only root translations with translations: roots, keeping the file offsets elsewhere', async () => {
    const reference = createReferenceHumanoid();
    const view = await loadCharacterView(glbBytes(), reference, { translations: 'roots' });
    const t = reference.restT.slice();
    t[1] = 0.5;
    view.setPose(t, reference.restR);
    const hips = view.jointBones[reference.humanoid.hips!]!;
    const knee = view.jointBones[reference.humanoid.leftLowerLeg!]!;
    expect(hips.position.y).toBeCloseTo(0.5, 6);
    expect(knee.position.y).toBeCloseTo(skeleton.restT[3 * skeleton.humanoid.leftLowerLeg! + 1], 6);
    view.dispose();
  });

  it('sets poses without allocating', async () => {
    const view = await loadCharacterView(glbBytes(), skeleton);
    const { t, r } = bentPose();
    for (let i = 0; i < 20_000; i++) view.setPose(t, r);
    const sites = await sampleAllocations(() => {
      for (let i = 0; i < 100_000; i++) view.setPose(t, r);
    }, 128);
    const ours = sites.filter((s) => s.url.includes('src/viewer/character-view'));
    // 3.6 million bone writes: one boxed double per write would sample as about 57 MB; a
    // few KB is the optimizer's warm-up noise
    expect(ours.reduce((sum, s) => sum + s.bytes, 0), JSON.stringify(ours)).toBeLessThan(64_000);
    view.dispose();
  });

  it('leaves its parent and frees its geometry on dispose', async () => {
    const view = await loadCharacterView(glbBytes(), skeleton);
    const scene = new THREE.Scene();
    scene.add(view.object);
    let disposed = 0;
    view.object.traverse((o) => { if ((o as THREE.Mesh).isMesh) (o as THREE.Mesh).geometry.addEventListener('dispose', () => { disposed++; }); });
    view.dispose();
    expect(view.object.parent).toBeNull();
    expect(disposed).toBe(1);
  });
});
