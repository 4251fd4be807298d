/**
 * A skinned glTF character in three.js (the built-in humanoid's GLBs, or any glTF whose
 * joint nodes carry the skeleton's joint or canonical bone names), posed from core poses.
 */
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { SkeletonDef } from '../core/skeleton/index.ts';

/** Options for {@link loadCharacterView}. */
export interface CharacterViewOptions {
  /**
   * Which joints {@link CharacterView.setPose} moves: `'all'` writes every joint's
   * translation (the pose's skeleton has the file's rest offsets, as the built-in humanoid's
   * does), `'roots'` only the roots' (hips height and sway; the other bones keep the file's
   * offsets, for a pose from a skeleton with other bone lengths). Rotations are always written.
   * Default `'all'`.
   */
  translations?: 'all' | 'roots';
  /** Whether the meshes cast shadows. Default true. */
  castShadow?: boolean;
}

/** A character in three.js; made by {@link loadCharacterView}. */
export interface CharacterView {
  /** The glTF scene: add it to a scene; place the character by its position and rotation. */
  readonly object: THREE.Object3D;
  /** The bones by node name, as the file names them. */
  readonly bones: ReadonlyMap<string, THREE.Object3D>;
  /** For joint j of the skeleton given at load, its bone, or null where the file lacks it. */
  readonly jointBones: readonly (THREE.Object3D | null)[];
  /** The file's animations, as three.js clips (for an AnimationMixer; core poses do not need them). */
  readonly animations: readonly THREE.AnimationClip[];
  /**
   * Writes a local pose into the bones: `localT` 3 floats per joint (metres), `localR` 4 per
   * joint (x y z w), in the joint order of the skeleton given at load. Matrices update when
   * the scene renders. Allocates: no.
   */
  setPose(localT: Float32Array, localR: Float32Array): void;
  /**
   * The model's morph target names (every mesh's, each name once), in the order
   * {@link CharacterView.setMorphWeights} takes them: give these to the world
   * (`WorldEnv.morphTargets`) so the face choreographer can drive them.
   */
  readonly morphTargets: readonly string[];
  /**
   * Writes morph weights (one per name of {@link CharacterView.morphTargets}, e.g. the
   * coordinator's `morphWeights`) into every mesh that has a target of that name. Allocates: no.
   */
  setMorphWeights(weights: Float32Array): void;
  /** Frees the geometries, materials and textures, and removes the object from its parent. */
  dispose(): void;
}

/** Parses GLB bytes, or loads a URL, with three's GLTFLoader. */
function loadGltf(source: string | ArrayBuffer): Promise<{ scene: THREE.Group; animations: THREE.AnimationClip[] }> {
  const loader = new GLTFLoader();
  if (typeof source === 'string') return loader.loadAsync(source);
  return new Promise((resolve, reject) => loader.parse(source, '', resolve, reject));
}

/**
 * Loads a character (a GLB URL or its bytes) and binds its bones to `skeleton`'s joints, by
 * joint name and then by canonical bone name. Load-time: allocates; `setPose` does not.
 */
export async function loadCharacterView(source: string | ArrayBuffer, skeleton: SkeletonDef, options: CharacterViewOptions = {}): Promise<CharacterView> {
  const gltf = await loadGltf(source);
  const object = gltf.scene;
  const castShadow = options.castShadow ?? true;
  const bones = new Map<string, THREE.Object3D>();
  object.traverse((o) => {
    if ((o as THREE.Bone).isBone) bones.set(o.name, o);
    const mesh = o as THREE.SkinnedMesh;
    if (mesh.isMesh) {
      mesh.castShadow = castShadow;
      // bounds follow the rest pose, not the animated one: culling would clip posed limbs
      mesh.frustumCulled = false;
    }
  });
  const byBone = new Map<number, string>();
  for (const [bone, j] of Object.entries(skeleton.humanoid)) if (j !== undefined) byBone.set(j, bone);
  const n = skeleton.parents.length;
  const jointBones: (THREE.Object3D | null)[] = [];
  for (let j = 0; j < n; j++) {
    const canonical = byBone.get(j);
    jointBones.push(bones.get(skeleton.jointNames[j]) ?? (canonical === undefined ? undefined : bones.get(canonical)) ?? null);
  }
  // Which joints get translations, decided once here so setPose has no branch on the option.
  const moveT = Uint8Array.from(skeleton.parents, (p) => (options.translations === 'roots' ? (p < 0 ? 1 : 0) : 1));

  function setPose(localT: Float32Array, localR: Float32Array): void {
    for (let j = 0; j < n; j++) {
      const bone = jointBones[j];
      if (bone === null) continue;
      const j4 = 4 * j;
      bone.quaternion.set(localR[j4], localR[j4 + 1], localR[j4 + 2], localR[j4 + 3]);
      if (moveT[j] === 1) bone.position.set(localT[3 * j], localT[3 * j + 1], localT[3 * j + 2]);
    }
  }

  // Morph targets: one name list over all meshes, and per mesh the influence slot of each name.
  const morphMeshes: THREE.Mesh[] = [];
  object.traverse((o) => {
    const mesh = o as THREE.Mesh;
    if (mesh.isMesh && mesh.morphTargetDictionary && mesh.morphTargetInfluences) morphMeshes.push(mesh);
  });
  const morphTargets = [...new Set(morphMeshes.flatMap((m) => Object.keys(m.morphTargetDictionary!)))];
  const morphSlots = morphMeshes.map((m) => ({
    influences: m.morphTargetInfluences!,
    slot: Int16Array.from(morphTargets, (name) => m.morphTargetDictionary![name] ?? -1),
  }));

  function setMorphWeights(weights: Float32Array): void {
    for (let k = 0; k < morphSlots.length; k++) {
      const m = morphSlots[k];
      for (let i = 0; i < m.slot.length && i < weights.length; i++) if (m.slot[i] >= 0) m.influences[m.slot[i]] = weights[i];
    }
  }

  function dispose(): void {
    object.removeFromParent();
    object.traverse((o) => {
      const mesh = o as THREE.Mesh;
      if (!mesh.isMesh) return;
      mesh.geometry.dispose();
      const materials = Array.isArray(mesh.material) ? mesh.material : [mesh.material];
      for (const material of materials) {
        for (const value of Object.values(material)) if (value instanceof THREE.Texture) value.dispose();
        material.dispose();
      }
      if ((mesh as THREE.SkinnedMesh).isSkinnedMesh) (mesh as THREE.SkinnedMesh).skeleton.dispose();
    });
  }

  return { object, bones, jointBones, animations: gltf.animations, setPose, morphTargets, setMorphWeights, dispose };
}
