/**
 * The parsed form of a BVH file, before any conversion: joints in file order (parents before
 * children), their offsets and channels in the file's own units and axes, and the motion
 * data as one flat array.
 */

/** Channel kinds: 0..2 position X Y Z, 3..5 rotation about X Y Z. */
export type BvhChannel = 0 | 1 | 2 | 3 | 4 | 5;

/** Position channels are 0..2; rotation channels 3..5 (axis = channel - 3). */
export const BVH_CHANNEL_NAMES: readonly string[] = [
  'Xposition', 'Yposition', 'Zposition', 'Xrotation', 'Yrotation', 'Zrotation',
];

/** One ROOT, JOINT or End Site of the hierarchy. */
export interface BvhNode {
  /** The name from the file; End Sites get `<parent>_end`. */
  readonly name: string;
  /** Index of the parent node, -1 for a ROOT. */
  readonly parent: number;
  /** OFFSET, in the file's units and axes. */
  readonly offset: readonly [number, number, number];
  /** CHANNELS in file order (empty for an End Site). */
  readonly channels: readonly BvhChannel[];
  /** Index of this node's first channel within a frame's values. */
  readonly firstChannel: number;
  readonly isEndSite: boolean;
  /** 1-based line of the ROOT / JOINT / End Site keyword. */
  readonly line: number;
}

/**
 * A whole BVH file. Layout of `data`: frame k, channel c at `data[k * nChannels + c]`, in
 * the file's units (degrees for rotations).
 */
export interface BvhDocument {
  readonly nodes: readonly BvhNode[];
  readonly nChannels: number;
  readonly nFrames: number;
  /** Seconds per frame, > 0. */
  readonly frameTime: number;
  readonly data: Float64Array;
}
