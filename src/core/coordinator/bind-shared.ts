/**
 * What the coordinators of one world share, so that a character costs only its own state:
 * bind-time data made once per skeleton and key (blend spaces, layouts, tables, sampled
 * clips), scratch poses every choreographer of every character may use inside its update
 * (characters update one at a time in a thread), and blenders over the coordinator's
 * kernel. A world (or a pose worker's world) makes one and passes it to every coordinator;
 * a coordinator made without one gets its own (nothing shared, same results).
 */
import type { SkeletonDef } from '../skeleton/index.ts';
import type { BindContext } from './choreographer.ts';
import {
  blendPoses, blendPosesWasm, createBlendScratch, createPose,
  type BlendLayout, type BlendScratch, type Pose, type WasmBlendLayout, type WasmPoseArena,
} from '../pose/index.ts';

/** Blends poses with a coordinator's kernel. Made at bind time; `blend` allocates nothing. */
export interface PoseBlender {
  readonly layout: BlendLayout;
  /**
   * Blends `inputs` (ordered as the layout) with `weights` into `out`, as `blendPoses`:
   * `refValid` says whether `out.r` holds the hemisphere reference. With the WebAssembly
   * kernel, `out` and the inputs must be poses from `BindContext.scratchPoses`.
   */
  blend(out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, refValid: boolean): void;
}

class KernelBlender implements PoseBlender {
  private readonly scratch: BlendScratch;
  private readonly wl: WasmBlendLayout | null;

  constructor(readonly layout: BlendLayout, private readonly skeleton: SkeletonDef, private readonly arena: WasmPoseArena | undefined) {
    this.scratch = createBlendScratch(skeleton.parents.length);
    this.wl = arena ? arena.bindLayout(layout, skeleton) : null;
  }

  blend(out: Pose, inputs: readonly Pose[], weights: ArrayLike<number>, refValid: boolean): void {
    if (this.wl !== null) blendPosesWasm(this.arena!, this.wl, out, inputs, weights, this.layout, this.scratch, this.skeleton, refValid);
    else blendPoses(out, inputs, weights, this.layout, this.scratch, this.skeleton, refValid);
  }
}

/** The shared data of one world's coordinators (see the file header). */
export class CoordinatorShared {
  private readonly bySkeleton = new Map<SkeletonDef, Map<string, unknown>>();

  /** @param arena the world's pose arena, when its kernel is WebAssembly. */
  constructor(readonly arena?: WasmPoseArena) {}

  /** The value for `key` on `skeleton`, made by `make` the first time. Bind-time. */
  get<T>(skeleton: SkeletonDef, key: string, make: () => T): T {
    let m = this.bySkeleton.get(skeleton);
    if (m === undefined) {
      m = new Map();
      this.bySkeleton.set(skeleton, m);
    }
    if (!m.has(key)) m.set(key, make());
    return m.get(key) as T;
  }

  /** `count` scratch poses for `key` on `skeleton`, in the kernel's memory. Bind-time. */
  scratchPoses(skeleton: SkeletonDef, key: string, count: number): readonly Pose[] {
    return this.get(skeleton, `scratch:${key}:${count}`, () => Array.from({ length: count }, () => (this.arena ? this.arena.allocPose(skeleton) : createPose(skeleton))));
  }

  /** A blender over `layout` with this world's kernel (not cached: wrap it in `get`). Bind-time. */
  blender(skeleton: SkeletonDef, layout: BlendLayout): PoseBlender {
    return new KernelBlender(layout, skeleton, this.arena);
  }
}

/**
 * Arena bytes a world reserves per bound character type (a skeleton) for shared data: room for
 * 48 scratch poses and 16 bound blend layouts of up to 12 inputs over `nJoints` joints (the
 * standard choreographers use 12 poses and one layout; each default-graph blend binds one
 * more), plus 16 KiB. Reserved, not touched: pages no pose uses never become resident.
 */
export function sharedArenaBytes(nJoints: number): number {
  return 48 * (32 * nJoints + 64) + 16 * (64 + nJoints * (16 + 4 * 15)) + 16384;
}

/** The BindContext services over `shared` for a choreographer of type `type` (its keys prefixed by the type). */
export function sharedBindServices(shared: CoordinatorShared, skeleton: SkeletonDef, type: string): Pick<BindContext, 'shared' | 'scratchPoses' | 'blender'> {
  return {
    shared: (key, make) => shared.get(skeleton, `${type}:${key}`, make),
    scratchPoses: (key, count) => shared.scratchPoses(skeleton, `${type}:${key}`, count),
    blender: (layout) => shared.blender(skeleton, layout),
  };
}
