/**
 * What the FBX adapter reads out of three.js's FBXLoader, as plain data: the nodes that are
 * bones or hold bones (local TRS, parents first), the skin, the clips as keyframe tracks,
 * and the file's unit. No three.js types, so everything past the adapter is ordinary data.
 */

/** One node: a bone, or a node above bones (an armature, the file's root). */
export interface FbxNode {
  /** The node's name as FBXLoader gives it (`mixamorig:Hips` becomes `mixamorigHips`). */
  readonly name: string;
  /** Index of the parent node, or -1; parents come before their children. */
  readonly parent: number;
  readonly isBone: boolean;
  /** Local rest translation (file units), rotation (x y z w) and scale. */
  readonly t: readonly [number, number, number];
  readonly r: readonly [number, number, number, number];
  readonly s: readonly [number, number, number];
}

/** One keyframe track: a node's translation, rotation (x y z w) or scale, linear keys. */
export interface FbxTrack {
  readonly node: number;
  readonly path: 'translation' | 'rotation' | 'scale';
  /** Key times, seconds. */
  readonly times: Float32Array;
  /** 3 (translation, scale) or 4 (rotation) floats per key. */
  readonly values: Float32Array;
}

/** One animation stack of the file. */
export interface FbxClip {
  readonly name: string;
  readonly tracks: readonly FbxTrack[];
}

/** The scene read from an FBX file. */
export interface FbxScene {
  readonly nodes: readonly FbxNode[];
  /** The joints of the skin: the bones of the skinned mesh with most bones, else every bone. */
  readonly skinJoints: readonly number[];
  readonly clips: readonly FbxClip[];
  /**
   * The file's `UnitScaleFactor` (centimetres per file unit; FBX's default, 1, is
   * centimetres, as Mixamo writes), or null where the file does not say.
   */
  readonly unitScaleFactor: number | null;
  /** Textures the file references (not loaded: import reads the skeleton and clips). */
  readonly nTextures: number;
  /** Morph-target and other tracks left out (they animate no node). */
  readonly nSkippedTracks: number;
}

/** What the adapter gives: the scene, or why FBXLoader could not read the file. */
export type FbxSceneResult = { readonly ok: true; readonly scene: FbxScene } | { readonly ok: false; readonly message: string };
