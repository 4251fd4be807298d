/**
 * A three.js view of a bare skeleton: one tapered limb per bone, a sphere per joint and a
 * head, drawn with two InstancedMeshes and one Mesh so it reads as a person.
 */
import * as THREE from 'three';
import { computeWorldTransforms, type SkeletonDef } from '../core/skeleton/index.ts';
import { computeBoneRadii } from './bone-radii.ts';

/** Options for {@link createSkeletonView}. */
export interface SkeletonViewOptions {
  /** Limb and head colour (sRGB hex). Default 0x4f7bd9. */
  color?: number;
  /** Joint colour (sRGB hex). Default 0xe8e2d4. */
  jointColor?: number;
  /** Whether the meshes cast shadows. Default true. */
  castShadow?: boolean;
}

/** A skeleton drawn in three.js; created by {@link createSkeletonView}. */
export interface SkeletonView {
  /** Add this to a scene; place the character by setting its position and rotation. */
  readonly object: THREE.Object3D;
  /**
   * Poses the view from model-space transforms (3 floats per joint in `worldT`, metres;
   * 4 per joint in `worldR`, x y z w). Allocates: no.
   */
  update(worldT: Float32Array, worldR: Float32Array): void;
  /** Frees the geometries and materials. The view must not be used afterwards. */
  dispose(): void;
}

const DEFAULTS = { color: 0x4f7bd9, jointColor: 0xe8e2d4, castShadow: true };
/** Limb end radius as a fraction of its start radius. */
const TAPER = 0.78;
const EYE_COLOR = 0x1d2230;
/** Joints drawn in the body colour, so the trunk reads as one piece rather than beads. */
const TORSO = ['hips', 'spine', 'chest', 'upperChest'] as const;

// Scratch for update(): never allocate per frame.
const _m = new THREE.Matrix4();
const _p = new THREE.Vector3();
const _d = new THREE.Vector3();
const _s = new THREE.Vector3();
const _q = new THREE.Quaternion();
const _qParent = new THREE.Quaternion();
const _qParentInv = new THREE.Quaternion();
const _qAlign = new THREE.Quaternion();
const _up = new THREE.Vector3(0, 1, 0);

/** A cylinder from y = 0 (radius 1) to y = 1 (radius TAPER): one limb before scaling. */
function createLimbGeometry(): THREE.BufferGeometry {
  const g = new THREE.CylinderGeometry(TAPER, 1, 1, 10, 1, false);
  g.translate(0, 0.5, 0);
  return g;
}

/**
 * Builds the view of `skeleton` in its rest pose. Bind-time: allocates; the per-frame
 * {@link SkeletonView.update} does not.
 */
export function createSkeletonView(skeleton: SkeletonDef, options: SkeletonViewOptions = {}): SkeletonView {
  const { color, jointColor, castShadow } = { ...DEFAULTS, ...options };
  const n = skeleton.parents.length;
  const radii = computeBoneRadii(skeleton, TAPER);
  const eyes = new Set<number>();
  for (const bone of ['leftEye', 'rightEye'] as const) {
    const index = skeleton.humanoid[bone];
    if (index !== undefined) eyes.add(index);
  }

  // Which joints get a limb (segment from the parent) and a sphere, as index lists.
  const limbJoints: number[] = [];
  const sphereJoints: number[] = [];
  for (let j = 0; j < n; j++) {
    if (radii.segment[j] > 0) limbJoints.push(j);
    if (radii.joint[j] > 0 || eyes.has(j)) sphereJoints.push(j);
  }
  const limbIndex = Int16Array.from(limbJoints);
  const sphereIndex = Int16Array.from(sphereJoints);
  const sphereRadius = Float32Array.from(sphereJoints, (j) => (eyes.has(j) ? 0.018 : radii.joint[j]));

  const limbMaterial = new THREE.MeshStandardMaterial({ color, roughness: 0.6, metalness: 0 });
  const jointMaterial = new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.5, metalness: 0 });
  const limbGeometry = createLimbGeometry();
  const sphereGeometry = new THREE.SphereGeometry(1, 12, 8);

  const limbs = new THREE.InstancedMesh(limbGeometry, limbMaterial, Math.max(1, limbIndex.length));
  limbs.count = limbIndex.length;
  const spheres = new THREE.InstancedMesh(sphereGeometry, jointMaterial, Math.max(1, sphereIndex.length));
  spheres.count = sphereIndex.length;
  const jointCol = new THREE.Color(jointColor);
  const eyeCol = new THREE.Color(EYE_COLOR);
  const bodyCol = new THREE.Color(color);
  const torso = new Set<number>();
  for (const bone of TORSO) {
    const index = skeleton.humanoid[bone];
    if (index !== undefined) torso.add(index);
  }
  for (let i = 0; i < sphereIndex.length; i++) {
    const j = sphereIndex[i];
    spheres.setColorAt(i, eyes.has(j) ? eyeCol : torso.has(j) ? bodyCol : jointCol);
  }

  const headIndex = skeleton.humanoid.head ?? -1;
  // The neck segment's radius carries the skeleton's scale: 0.045 m on a 1.75 m figure.
  const headRadius = headIndex >= 0 ? Math.max(0.05, radii.segment[headIndex] * 2.2) : 0;
  const head = new THREE.Mesh(sphereGeometry, limbMaterial);
  head.visible = headIndex >= 0;
  head.scale.set(headRadius * 0.88, headRadius, headRadius * 0.95);
  // The head sphere sits above the head joint, in the head's frame.
  const headOffset = new THREE.Vector3(0, headRadius * 0.85, 0.005);

  const object = new THREE.Group();
  object.name = 'skeleton-view';
  for (const mesh of [limbs, spheres, head]) {
    // The instance bounds move every frame; the figure is small, so skip culling.
    mesh.frustumCulled = false;
    mesh.castShadow = castShadow;
    object.add(mesh);
  }

  const limbArray = limbs.instanceMatrix.array as Float32Array;
  const sphereArray = spheres.instanceMatrix.array as Float32Array;

  function update(worldT: Float32Array, worldR: Float32Array): void {
    const parents = skeleton.parents;
    for (let i = 0; i < limbIndex.length; i++) {
      const j = limbIndex[i];
      const p = parents[j];
      _p.fromArray(worldT, 3 * p);
      _d.fromArray(worldT, 3 * j).sub(_p);
      const len = _d.length();
      // The limb moves with its parent joint; carrying the parent's twist keeps it steady.
      _qParent.fromArray(worldR, 4 * p);
      _qParentInv.copy(_qParent).invert();
      _d.applyQuaternion(_qParentInv);
      if (len > 1e-6) _d.multiplyScalar(1 / len); else _d.copy(_up);
      _qAlign.setFromUnitVectors(_up, _d);
      _q.multiplyQuaternions(_qParent, _qAlign);
      const r = radii.segment[j];
      _s.set(r, len, r);
      _m.compose(_p, _q, _s);
      _m.toArray(limbArray, 16 * i);
    }
    limbs.instanceMatrix.needsUpdate = true;
    for (let i = 0; i < sphereIndex.length; i++) {
      const j = sphereIndex[i];
      const r = sphereRadius[i];
      _p.fromArray(worldT, 3 * j);
      _q.identity();
      _s.set(r, r, r);
      _m.compose(_p, _q, _s);
      _m.toArray(sphereArray, 16 * i);
    }
    spheres.instanceMatrix.needsUpdate = true;
    if (headIndex >= 0) {
      head.quaternion.fromArray(worldR, 4 * headIndex);
      head.position.copy(headOffset).applyQuaternion(head.quaternion);
      _p.fromArray(worldT, 3 * headIndex);
      head.position.add(_p);
    }
  }

  function dispose(): void {
    object.removeFromParent();
    limbs.dispose();
    spheres.dispose();
    limbGeometry.dispose();
    sphereGeometry.dispose();
    limbMaterial.dispose();
    jointMaterial.dispose();
  }

  // Start in the rest pose, so a view shows something before the first update.
  const restWorldT = new Float32Array(3 * n);
  const restWorldR = new Float32Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, skeleton.restR, restWorldT, restWorldR);
  update(restWorldT, restWorldR);

  return { object, update, dispose };
}
