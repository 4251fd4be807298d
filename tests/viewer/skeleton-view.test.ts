import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { computeWorldTransforms, createReferenceHumanoid } from '../../src/core/skeleton/index.ts';
import { computeBoneRadii, createSkeletonView } from '../../src/viewer/index.ts';

const skeleton = createReferenceHumanoid();
const n = skeleton.parents.length;

/** World transforms of the rest pose with the left elbow bent 90 degrees about +Y. */
function bentPose(): { worldT: Float32Array; worldR: Float32Array } {
  const localR = skeleton.restR.slice();
  const elbow = skeleton.humanoid.leftLowerArm!;
  localR.set([0, Math.SQRT1_2, 0, Math.SQRT1_2], 4 * elbow);
  const worldT = new Float32Array(3 * n);
  const worldR = new Float32Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, localR, worldT, worldR);
  return { worldT, worldR };
}

function meshes(object: THREE.Object3D): THREE.InstancedMesh[] {
  return object.children.filter((c): c is THREE.InstancedMesh => c instanceof THREE.InstancedMesh);
}

describe('createSkeletonView', () => {
  it('draws one limb per bone except the eyes, and a sphere per joint', () => {
    const view = createSkeletonView(skeleton);
    const [limbs, spheres] = meshes(view.object);
    // 32 joints: one root and two eyes get no limb.
    expect(limbs.count).toBe(n - 3);
    expect(spheres.count).toBe(n);
    view.dispose();
  });

  it('puts each limb from its parent joint to its joint after update', () => {
    const view = createSkeletonView(skeleton);
    const { worldT, worldR } = bentPose();
    view.update(worldT, worldR);
    const [limbs] = meshes(view.object);
    const hand = skeleton.humanoid.leftHand!;
    const elbow = skeleton.parents[hand];
    // Find the limb ending at the hand: its matrix maps (0,0,0) to the elbow and (0,1,0) to the hand.
    const m = new THREE.Matrix4();
    let found = false;
    for (let i = 0; i < limbs.count; i++) {
      limbs.getMatrixAt(i, m);
      const base = new THREE.Vector3(0, 0, 0).applyMatrix4(m);
      const tip = new THREE.Vector3(0, 1, 0).applyMatrix4(m);
      const elbowPos = new THREE.Vector3().fromArray(worldT, 3 * elbow);
      const handPos = new THREE.Vector3().fromArray(worldT, 3 * hand);
      if (base.distanceTo(elbowPos) < 1e-5 && tip.distanceTo(handPos) < 1e-5) found = true;
    }
    expect(found).toBe(true);
    view.dispose();
  });

  it('keeps every limb finite when two joints coincide', () => {
    const view = createSkeletonView(skeleton);
    const { worldT, worldR } = bentPose();
    const hand = skeleton.humanoid.leftHand!;
    worldT.copyWithin(3 * hand, 3 * skeleton.parents[hand], 3 * skeleton.parents[hand] + 3);
    view.update(worldT, worldR);
    const [limbs] = meshes(view.object);
    expect(Array.from(limbs.instanceMatrix.array).every(Number.isFinite)).toBe(true);
    view.dispose();
  });
});

describe('computeBoneRadii', () => {
  it('draws the thigh thicker than the forearm and scales with height', () => {
    const radii = computeBoneRadii(skeleton);
    const thigh = radii.segment[skeleton.humanoid.leftLowerLeg!];
    const forearm = radii.segment[skeleton.humanoid.leftHand!];
    expect(thigh).toBeGreaterThan(forearm);
    const child = computeBoneRadii(createReferenceHumanoid({ height: 0.875 }));
    expect(Math.abs(child.segment[skeleton.humanoid.leftLowerLeg!] - thigh / 2)).toBeLessThan(1e-4);
  });
});

describe('SkeletonView.update allocations', () => {
  it('allocates nothing in src/viewer per frame (measured with the sampling heap profiler)', async () => {
    const { sampleAllocations } = await import('../helpers/allocation.ts');
    const view = createSkeletonView(skeleton);
    const { worldT, worldR } = bentPose();
    for (let i = 0; i < 3000; i++) { worldT[1] = 1 + (i % 7) * 1e-3; view.update(worldT, worldR); } // warm up the JIT
    let best = Infinity;
    for (let round = 0; round < 3 && best > 0; round++) {
      const sites = await sampleAllocations(() => {
        for (let i = 0; i < 5000; i++) { worldT[1] = 1 + (i % 7) * 1e-3; view.update(worldT, worldR); }
      }, 128);
      best = Math.min(best, sites.filter((s) => s.url.includes('/src/viewer/')).reduce((sum, s) => sum + s.bytes, 0));
    }
    // Under a byte per frame (a stray sample); the three.js-object version boxed about 1 KB.
    expect(best).toBeLessThan(5000);
    view.dispose();
  });
});
