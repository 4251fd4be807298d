/**
 * Native and JS scratch objects for the recast navigator's per-frame and query calls, made
 * once per navigator so that those calls allocate nothing, and freed by destroy().
 */
import { FloatArray, Raw, UnsignedCharArray, UnsignedIntArray, type RawModule } from '@recast-navigation/core';

/** The scratch set. JS arrays (p0, p1, ext, vel3, path3) are 3 numbers each. */
export interface RecastScratch {
  readonly p0: number[];
  readonly p1: number[];
  readonly ext: number[];
  readonly vel3: number[];
  readonly path3: number[];
  readonly ref: RawModule.UnsignedIntRef;
  readonly vec: RawModule.Vec3;
  readonly over: RawModule.BoolRef;
  readonly count: RawModule.IntRef;
  readonly hit: RawModule.dtRaycastHit;
  readonly polys: UnsignedIntArray;
  readonly visited: UnsignedIntArray;
  readonly straight: FloatArray;
  readonly straightFlags: UnsignedCharArray;
  readonly straightRefs: UnsignedIntArray;
  /** Longest polygon corridor a path query returns. */
  readonly maxPolys: number;
  /** Most corners a path query returns. */
  readonly maxCorners: number;
  destroy(): void;
}

/** Makes the scratch set (init() must have run). */
export function createRecastScratch(maxPolys = 2048, maxCorners = 512): RecastScratch {
  const polys = new UnsignedIntArray();
  polys.resize(maxPolys);
  const visited = new UnsignedIntArray();
  visited.resize(16);
  const straight = new FloatArray();
  straight.resize(3 * maxCorners);
  const straightFlags = new UnsignedCharArray();
  straightFlags.resize(maxCorners);
  const straightRefs = new UnsignedIntArray();
  straightRefs.resize(maxCorners);
  const ref = new Raw.UnsignedIntRef();
  const vec = new Raw.Vec3();
  const over = new Raw.BoolRef();
  const count = new Raw.IntRef();
  const hit = new Raw.Module.dtRaycastHit();
  return {
    p0: [0, 0, 0], p1: [0, 0, 0], ext: [1, 1, 1], vel3: [0, 0, 0], path3: [0, 0, 0],
    ref, vec, over, count, hit, polys, visited, straight, straightFlags, straightRefs, maxPolys, maxCorners,
    destroy() {
      polys.destroy(); visited.destroy(); straight.destroy(); straightFlags.destroy(); straightRefs.destroy();
      Raw.destroy(ref); Raw.destroy(vec); Raw.destroy(over); Raw.destroy(count); Raw.destroy(hit);
    },
  };
}
