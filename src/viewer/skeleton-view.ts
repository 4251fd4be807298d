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

// Scratch for the head in update(): never allocate per frame.
const _p = new THREE.Vector3();

/** Matrix4.compose(position, quaternion, scale) written into `out` at `o` (column-major), as three.js does it. */
function composeInto(out: Float32Array, o: number, px: number, py: number, pz: number, x: number, y: number, z: number, w: number, sx: number, sy: number, sz: number): void {
  const x2 = x + x, y2 = y + y, z2 = z + z;
  const xx = x * x2, xy = x * y2, xz = x * z2;
  const yy = y * y2, yz = y * z2, zz = z * z2;
  const wx = w * x2, wy = w * y2, wz = w * z2;
  out[o] = (1 - (yy + zz)) * sx; out[o + 1] = (xy + wz) * sx; out[o + 2] = (xz - wy) * sx; out[o + 3] = 0;
  out[o + 4] = (xy - wz) * sy; out[o + 5] = (1 - (xx + zz)) * sy; out[o + 6] = (yz + wx) * sy; out[o + 7] = 0;
  out[o + 8] = (xz + wy) * sz; out[o + 9] = (yz - wx) * sz; out[o + 10] = (1 - (xx + yy)) * sz; out[o + 11] = 0;
  out[o + 12] = px; out[o + 13] = py; out[o + 14] = pz; out[o + 15] = 1;
}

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
    // Plain arithmetic on locals, the same operations in the same order as three.js's
    // Vector3 / Quaternion / Matrix4.compose (so the same bits), without their objects: a
    // double stored into a three.js vector field can box, and this runs for every limb of
    // every character each frame.
    const parents = skeleton.parents;
    for (let i = 0; i < limbIndex.length; i++) {
      const j = limbIndex[i];
      const p = parents[j];
      const px = worldT[3 * p], py = worldT[3 * p + 1], pz = worldT[3 * p + 2];
      let dx = worldT[3 * j] - px, dy = worldT[3 * j + 1] - py, dz = worldT[3 * j + 2] - pz;
      const len = Math.sqrt(dx * dx + dy * dy + dz * dz);
      // The limb moves with its parent joint; carrying the parent's twist keeps it steady.
      const ax = worldR[4 * p], ay = worldR[4 * p + 1], az = worldR[4 * p + 2], aw = worldR[4 * p + 3];
      // d in the parent's frame: d rotated by the parent's inverse (its conjugate)
      {
        const qx = -ax, qy = -ay, qz = -az, qw = aw;
        const tx = 2 * (qy * dz - qz * dy), ty = 2 * (qz * dx - qx * dz), tz = 2 * (qx * dy - qy * dx);
        const rx = dx + qw * tx + qy * tz - qz * ty, ry = dy + qw * ty + qz * tx - qx * tz, rz = dz + qw * tz + qx * ty - qy * tx;
        dx = rx; dy = ry; dz = rz;
      }
      if (len > 1e-6) { const k = 1 / len; dx *= k; dy *= k; dz *= k; } else { dx = 0; dy = 1; dz = 0; }
      // the rotation taking +Y to d (setFromUnitVectors), normalized
      let bx: number, by: number, bz: number, bw = dy + 1;
      // (pointing down: a half turn about +Z, as three.js does)
      if (bw < 1e-8) { bw = 0; bx = 0; by = 0; bz = 1; } else { bx = dz; by = 0; bz = -dx; }
      const bl = Math.sqrt(bx * bx + by * by + bz * bz + bw * bw);
      if (bl === 0) { bx = 0; by = 0; bz = 0; bw = 1; } else { const k = 1 / bl; bx *= k; by *= k; bz *= k; bw *= k; }
      // parent * align
      const x = ax * bw + aw * bx + ay * bz - az * by;
      const y = ay * bw + aw * by + az * bx - ax * bz;
      const z = az * bw + aw * bz + ax * by - ay * bx;
      const w = aw * bw - ax * bx - ay * by - az * bz;
      const r = radii.segment[j];
      composeInto(limbArray, 16 * i, px, py, pz, x, y, z, w, r, len, r);
    }
    limbs.instanceMatrix.needsUpdate = true;
    for (let i = 0; i < sphereIndex.length; i++) {
      const j = sphereIndex[i];
      const r = sphereRadius[i];
      composeInto(sphereArray, 16 * i, worldT[3 * j], worldT[3 * j + 1], worldT[3 * j + 2], 0, 0, 0, 1, r, r, r);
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
