/**
 * Joint masks: which joints a shadow owns. A mask is a Uint8Array with one entry per joint
 * (1 = in the mask). Built at bind time from the humanoid map or from joint lists.
 */
import type { HumanoidBoneName } from './humanoid-bones.ts';
import type { SkeletonDef } from './skeleton-def.ts';

/** The named masks that every humanoid skeleton has. */
export const MASK_NAMES = ['fullBody', 'upperBody', 'lowerBody', 'head', 'leftArm', 'rightArm', 'hands'] as const;
/** One of {@link MASK_NAMES}. */
export type MaskName = (typeof MASK_NAMES)[number];

/** A mask of every joint in the subtrees rooted at `roots` (joint indices; -1 entries skipped). */
export function subtreeMask(skeleton: SkeletonDef, roots: readonly number[]): Uint8Array {
  const n = skeleton.parents.length;
  const mask = new Uint8Array(n);
  for (const r of roots) if (r >= 0 && r < n) mask[r] = 1;
  // parents precede children, so one forward pass propagates membership down.
  for (let j = 0; j < n; j++) {
    const p = skeleton.parents[j];
    if (p >= 0 && mask[p] === 1) mask[j] = 1;
  }
  return mask;
}

function bone(skeleton: SkeletonDef, name: HumanoidBoneName): number {
  return skeleton.humanoid[name] ?? -1;
}

function firstBone(skeleton: SkeletonDef, names: readonly HumanoidBoneName[]): number {
  for (const name of names) {
    const j = bone(skeleton, name);
    if (j >= 0) return j;
  }
  return -1;
}

/**
 * The named mask on this skeleton, from its humanoid map. fullBody: every joint. upperBody:
 * the spine's subtree (torso, arms, head). lowerBody: the hips themselves and both legs.
 * head: the head's subtree (head, eyes, jaw). leftArm/rightArm: from the shoulder (or the
 * upper arm) down, fingers included. hands: both hands and their fingers.
 */
export function namedMask(skeleton: SkeletonDef, name: MaskName): Uint8Array {
  const n = skeleton.parents.length;
  switch (name) {
    case 'fullBody':
      return new Uint8Array(n).fill(1);
    case 'upperBody':
      return subtreeMask(skeleton, [bone(skeleton, 'spine')]);
    case 'lowerBody': {
      const mask = subtreeMask(skeleton, [bone(skeleton, 'leftUpperLeg'), bone(skeleton, 'rightUpperLeg')]);
      const hips = bone(skeleton, 'hips');
      if (hips >= 0) mask[hips] = 1;
      return mask;
    }
    case 'head':
      return subtreeMask(skeleton, [bone(skeleton, 'head')]);
    case 'leftArm':
      return subtreeMask(skeleton, [firstBone(skeleton, ['leftShoulder', 'leftUpperArm'])]);
    case 'rightArm':
      return subtreeMask(skeleton, [firstBone(skeleton, ['rightShoulder', 'rightUpperArm'])]);
    case 'hands':
      return subtreeMask(skeleton, [bone(skeleton, 'leftHand'), bone(skeleton, 'rightHand')]);
  }
}

/**
 * A mask from a list of joint names, canonical bone names, or named masks (`"@upperBody"`).
 * Unknown names are returned in `unknown` rather than thrown, so callers can report them.
 */
export function maskFromList(skeleton: SkeletonDef, names: readonly string[]): { mask: Uint8Array; unknown: string[] } {
  const mask = new Uint8Array(skeleton.parents.length);
  const unknown: string[] = [];
  for (const name of names) {
    if (name.startsWith('@')) {
      const named = name.slice(1) as MaskName;
      if ((MASK_NAMES as readonly string[]).includes(named)) {
        const m = namedMask(skeleton, named);
        for (let j = 0; j < m.length; j++) mask[j] |= m[j];
        continue;
      }
      unknown.push(name);
      continue;
    }
    let j = skeleton.jointNames.indexOf(name);
    if (j < 0) j = (skeleton.humanoid as Record<string, number | undefined>)[name] ?? -1;
    if (j < 0) unknown.push(name);
    else mask[j] = 1;
  }
  return { mask, unknown };
}

/** The joint indices in a mask, ascending (parents before children). */
export function maskJointList(mask: Uint8Array): Int16Array {
  let count = 0;
  for (let j = 0; j < mask.length; j++) count += mask[j];
  const list = new Int16Array(count);
  let k = 0;
  for (let j = 0; j < mask.length; j++) if (mask[j] === 1) list[k++] = j;
  return list;
}

/** Coverage: the number of joints in the mask. */
export function maskCoverage(mask: Uint8Array): number {
  let count = 0;
  for (let j = 0; j < mask.length; j++) count += mask[j];
  return count;
}

/**
 * The number of parent links from `root` (the hips by default, else joint 0) down to j, or
 * -1 when j is not below root.
 */
export function jointDepth(skeleton: SkeletonDef, j: number, root = skeleton.humanoid.hips ?? 0): number {
  let depth = 0;
  let k = j;
  while (k >= 0 && k !== root) {
    k = skeleton.parents[k];
    depth++;
  }
  return k === root ? depth : -1;
}

/** Depth of a mask: the largest {@link jointDepth} of any joint in it (0 for an empty mask). */
export function maskDepth(skeleton: SkeletonDef, mask: Uint8Array): number {
  let depth = 0;
  for (let j = 0; j < mask.length; j++) {
    if (mask[j] === 1) {
      const d = jointDepth(skeleton, j);
      if (d > depth) depth = d;
    }
  }
  return depth;
}
