/**
 * How thick each bone of a skeleton view is drawn, so a bare skeleton reads as a person.
 * Bind-time only.
 */
import type { HumanoidBoneName, SkeletonDef } from '../core/skeleton/index.ts';

/**
 * Radius in metres (for a 1.75 m figure) of the segment that ends at each canonical bone,
 * i.e. drawn from its parent joint to it. Bones not listed fall back to a length rule.
 */
const SEGMENT_RADIUS: Partial<Record<HumanoidBoneName, number>> = {
  // Torso: pelvis, belly, chest, rib cage (the segment ending at the neck), then the neck.
  spine: 0.1, chest: 0.1, upperChest: 0.11, neck: 0.115, head: 0.042,
  leftUpperLeg: 0.06, rightUpperLeg: 0.06, leftLowerLeg: 0.065, rightLowerLeg: 0.065,
  leftFoot: 0.05, rightFoot: 0.05, leftToes: 0.04, rightToes: 0.04,
  leftShoulder: 0.05, rightShoulder: 0.05, leftUpperArm: 0.05, rightUpperArm: 0.05,
  leftLowerArm: 0.045, rightLowerArm: 0.045, leftHand: 0.038, rightHand: 0.038,
};

/** Joint spheres are this much wider than the segments they join, hiding the seams. */
const JOINT_OVERSIZE = 1.04;

/** Joints that get no segment from their parent (drawn another way, or not at all). */
const NO_SEGMENT: ReadonlySet<string> = new Set<HumanoidBoneName>(['leftEye', 'rightEye', 'jaw']);

/** Per-joint drawing sizes for a skeleton view. */
export interface BoneRadii {
  /** Radius of the segment from the parent to joint j (metres); 0: draw no segment. */
  readonly segment: Float32Array;
  /** Radius of the sphere at joint j (metres): the widest segment end it joins; 0: no sphere. */
  readonly joint: Float32Array;
}

/**
 * Segment and joint-sphere radii for every joint of `skeleton`: the humanoid table above
 * scaled by the skeleton's height, or a length rule for joints with no canonical name.
 * `taper` is the end radius of a drawn segment as a fraction of its start radius (default 1).
 * Allocates its result.
 */
export function computeBoneRadii(skeleton: SkeletonDef, taper = 1): BoneRadii {
  const n = skeleton.parents.length;
  const boneOf: (HumanoidBoneName | undefined)[] = new Array<HumanoidBoneName | undefined>(n).fill(undefined);
  for (const [bone, index] of Object.entries(skeleton.humanoid)) {
    if (index !== undefined) boneOf[index] = bone as HumanoidBoneName;
  }
  const scale = jointSpan(skeleton) / REFERENCE_JOINT_SPAN;
  const segment = new Float32Array(n);
  const joint = new Float32Array(n);
  for (let j = 0; j < n; j++) {
    const p = skeleton.parents[j];
    const bone = boneOf[j];
    if (bone !== undefined && NO_SEGMENT.has(bone)) continue;
    const len = Math.sqrt(restLengthSq(skeleton, j));
    const fallback = Math.min(0.05 * scale, Math.max(0.012 * scale, 0.15 * len));
    const listed = bone !== undefined ? SEGMENT_RADIUS[bone] : undefined;
    // Unlisted humanoid bones are fingers and thumbs: keep them thin.
    const r = listed !== undefined ? listed * scale : bone !== undefined ? Math.min(fallback, 0.018 * scale) : fallback;
    if (p >= 0 && len > 1e-6) segment[j] = r;
    // The end of the incoming segment (limbs taper to `taper` of their start radius).
    joint[j] = Math.max(joint[j], (p >= 0 ? r * taper : r) * JOINT_OVERSIZE);
    // A joint is at least as thick as the segments leaving it, so the body reads as continuous.
    if (p >= 0 && segment[j] > 0) joint[p] = Math.max(joint[p], r * JOINT_OVERSIZE);
  }
  return { segment, joint };
}

/** Squared rest length of the segment from joint j's parent to j (metres squared). */
function restLengthSq(skeleton: SkeletonDef, j: number): number {
  const t = skeleton.restT;
  return t[3 * j] * t[3 * j] + t[3 * j + 1] * t[3 * j + 1] + t[3 * j + 2] * t[3 * j + 2];
}

/** Height span of the reference humanoid's rest joints (toes to eyes), metres. */
const REFERENCE_JOINT_SPAN = 1.63;

/** Height span of the rest joints, lowest to highest (ignores rest rotations). */
function jointSpan(skeleton: SkeletonDef): number {
  const n = skeleton.parents.length;
  const y = new Float32Array(n);
  let lo = Infinity, hi = -Infinity;
  for (let j = 0; j < n; j++) {
    const p = skeleton.parents[j];
    y[j] = skeleton.restT[3 * j + 1] + (p >= 0 ? y[p] : 0);
    lo = Math.min(lo, y[j]);
    hi = Math.max(hi, y[j]);
  }
  const h = hi - lo;
  return h > 0.1 ? h : REFERENCE_JOINT_SPAN;
}
