/**
 * A THREE.Bone hierarchy built from a SkeletonDef at its rest pose, shared by the three.js
 * adapters (three-mixer, three-ccdik): not a choreographer, a helper they both stand on.
 */
import { Bone, Object3D } from 'three';
import type { SkeletonDef } from '../../core/skeleton/index.ts';

/** One THREE.Bone per joint (same order), the roots under one container object. */
export interface ThreeBones {
  readonly root: Object3D;
  readonly bones: Bone[];
}

/** The bone hierarchy of `skeleton` at its rest pose. */
export function createThreeBones(skeleton: SkeletonDef): ThreeBones {
  const root = new Object3D();
  root.name = '__skeletonRoot';
  const bones: Bone[] = [];
  for (let j = 0; j < skeleton.parents.length; j++) {
    const bone = new Bone();
    bone.name = skeleton.jointNames[j];
    const t = skeleton.restT, r = skeleton.restR;
    bone.position.set(t[3 * j], t[3 * j + 1], t[3 * j + 2]);
    bone.quaternion.set(r[4 * j], r[4 * j + 1], r[4 * j + 2], r[4 * j + 3]);
    const p = skeleton.parents[j];
    (p >= 0 ? bones[p] : root).add(bone);
    bones.push(bone);
  }
  root.updateMatrixWorld(true);
  return { root, bones };
}
