import type { HumanoidBoneName } from './humanoid-bones.ts';

/**
 * A skeleton: joint names, parents and rest pose (DESIGN.md section 2).
 *
 * Layout: `parents[j]` is -1 for a root and otherwise smaller than j, so forward kinematics
 * is one forward loop. `restT` holds 3 floats per joint (local translation, metres),
 * `restR` 4 per joint (local rotation, x y z w). `humanoid` maps canonical bone names to
 * joint indices (absent bones are absent keys).
 */
export interface SkeletonDef {
  readonly jointNames: readonly string[];
  readonly parents: Int16Array;
  readonly restT: Float32Array;
  readonly restR: Float32Array;
  readonly humanoid: Readonly<Partial<Record<HumanoidBoneName, number>>>;
}

/** One joint for {@link createSkeletonDef}: a name, its parent's name (or null) and its rest. */
export interface JointSpec {
  name: string;
  parent: string | null;
  /** Local rest translation in metres. */
  t: readonly [number, number, number];
  /** Local rest rotation, x y z w; identity when omitted. */
  r?: readonly [number, number, number, number];
  /** The canonical bone this joint is, when it is one. */
  bone?: HumanoidBoneName;
}

/**
 * Builds a SkeletonDef from joint specs listed parents first. Throws on a parent listed
 * after its child, an unknown parent or a duplicate name (programmer errors).
 */
export function createSkeletonDef(joints: readonly JointSpec[]): SkeletonDef {
  const n = joints.length;
  const parents = new Int16Array(n);
  const restT = new Float32Array(3 * n);
  const restR = new Float32Array(4 * n);
  const index = new Map<string, number>();
  const humanoid: Partial<Record<HumanoidBoneName, number>> = {};
  for (let j = 0; j < n; j++) {
    const spec = joints[j];
    if (index.has(spec.name)) throw new Error(`[skeleton] duplicate joint name "${spec.name}"`);
    let p = -1;
    if (spec.parent !== null) {
      const found = index.get(spec.parent);
      if (found === undefined) throw new Error(`[skeleton] joint "${spec.name}" lists parent "${spec.parent}" before it is defined`);
      p = found;
    }
    parents[j] = p;
    restT.set(spec.t, 3 * j);
    restR.set(spec.r ?? [0, 0, 0, 1], 4 * j);
    index.set(spec.name, j);
    if (spec.bone) humanoid[spec.bone] = j;
  }
  return { jointNames: joints.map((s) => s.name), parents, restT, restR, humanoid };
}

/** The index of the joint called `name`, or -1. Bind-time only: never per frame. */
export function jointIndex(skeleton: SkeletonDef, name: string): number {
  return skeleton.jointNames.indexOf(name);
}

/** Number of joints. */
export function jointCount(skeleton: SkeletonDef): number {
  return skeleton.parents.length;
}
