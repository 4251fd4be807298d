/**
 * The ragdoll's layout on a skeleton, worked out once at create time: which joints carry a
 * body (the canonical trunk, head, arm and leg bones present), each body's parent body, its
 * capsule (along the bone, in the joint's frame), its mass, its joint kind (spherical, or a
 * revolute hinge for elbows and knees with the hinge axis in the child's frame) and whether
 * it is dynamic in the chosen mode. Plain numbers and typed arrays; no physics here.
 */
import { qConjugate, qRotateVec3 } from '../../core/math/index.ts';
import { computeWorldTransforms, type HumanoidBoneName, type SkeletonDef } from '../../core/skeleton/index.ts';

/** The bones that get a body, with their share of the body mass (approximate segment masses). */
const BODY_BONES: readonly (readonly [HumanoidBoneName, number])[] = [
  ['hips', 0.14], ['spine', 0.1], ['chest', 0.1], ['upperChest', 0.12], ['neck', 0.02], ['head', 0.07],
  ['leftUpperArm', 0.028], ['leftLowerArm', 0.016], ['leftHand', 0.006],
  ['rightUpperArm', 0.028], ['rightLowerArm', 0.016], ['rightHand', 0.006],
  ['leftUpperLeg', 0.1], ['leftLowerLeg', 0.0465], ['leftFoot', 0.0145],
  ['rightUpperLeg', 0.1], ['rightLowerLeg', 0.0465], ['rightFoot', 0.0145],
];

/** Where each bone's capsule ends: the first of these joints present, else a fallback. */
const BONE_ENDS: Partial<Record<HumanoidBoneName, readonly HumanoidBoneName[]>> = {
  hips: ['spine'], spine: ['chest', 'upperChest', 'neck'], chest: ['upperChest', 'neck'], upperChest: ['neck'], neck: ['head'],
  leftUpperArm: ['leftLowerArm'], leftLowerArm: ['leftHand'], leftHand: ['leftMiddleProximal', 'leftIndexProximal'],
  rightUpperArm: ['rightLowerArm'], rightLowerArm: ['rightHand'], rightHand: ['rightMiddleProximal', 'rightIndexProximal'],
  leftUpperLeg: ['leftLowerLeg'], leftLowerLeg: ['leftFoot'], leftFoot: ['leftToes'],
  rightUpperLeg: ['rightLowerLeg'], rightLowerLeg: ['rightFoot'], rightFoot: ['rightToes'],
};

/** Joint kinds of a body's joint to its parent body. */
export const JOINT_ROOT = 0, JOINT_SPHERICAL = 1, JOINT_REVOLUTE = 2;

/** The ragdoll's bodies, indexed by body (parents before children). */
export interface RagdollLayout {
  readonly nBodies: number;
  /** Skeleton joint of each body. */
  readonly joint: Int16Array;
  /** Parent body of each body, -1 for the root body. */
  readonly parentBody: Int16Array;
  /** Body index of each skeleton joint, -1 where the joint has none. */
  readonly bodyOfJoint: Int16Array;
  /** JOINT_ROOT / JOINT_SPHERICAL / JOINT_REVOLUTE. */
  readonly kind: Uint8Array;
  /** Unit bone direction in the joint's frame (3 per body) and bone length (m). */
  readonly dir: Float64Array;
  readonly length: Float64Array;
  /** Mass share of each body (of the total mass). */
  readonly massShare: Float64Array;
  /** For a revolute body, the hinge axis in its own frame (3 per body; flexion positive). */
  readonly hinge: Float64Array;
  /** 1 for the legs (upper leg, lower leg, foot), the feet marked 2. */
  readonly leg: Uint8Array;
  /** The chest body used by tests and as the default impulse target, or -1. */
  readonly chest: number;
}

/** Works out the ragdoll layout on `skeleton`. Bind-time: allocates. */
export function createRagdollLayout(skeleton: SkeletonDef): RagdollLayout {
  const n = skeleton.parents.length;
  const h = skeleton.humanoid;
  const wt = new Float64Array(3 * n), wr = new Float64Array(4 * n);
  computeWorldTransforms(skeleton, skeleton.restT, skeleton.restR, wt, wr);
  const bones: { j: number; bone: HumanoidBoneName; share: number }[] = [];
  for (const [bone, share] of BODY_BONES) {
    const j = h[bone];
    if (j !== undefined) bones.push({ j, bone, share });
  }
  bones.sort((a, b) => a.j - b.j);
  const nb = bones.length;
  const layout = {
    nBodies: nb, joint: new Int16Array(nb), parentBody: new Int16Array(nb), bodyOfJoint: new Int16Array(n).fill(-1),
    kind: new Uint8Array(nb), dir: new Float64Array(3 * nb), length: new Float64Array(nb), massShare: new Float64Array(nb),
    hinge: new Float64Array(3 * nb), leg: new Uint8Array(nb), chest: -1,
  };
  bones.forEach((b, i) => { layout.joint[i] = b.j; layout.bodyOfJoint[b.j] = i; layout.massShare[i] = b.share; });
  const conj = new Float64Array(4), v = new Float64Array(3), out = new Float64Array(3);
  for (let i = 0; i < nb; i++) {
    const { j, bone } = bones[i];
    let p = skeleton.parents[j];
    while (p >= 0 && layout.bodyOfJoint[p] < 0) p = skeleton.parents[p];
    layout.parentBody[i] = p >= 0 ? layout.bodyOfJoint[p] : -1;
    if (/Leg$|Foot$/.test(bone)) layout.leg[i] = bone.endsWith('Foot') ? 2 : 1;
    // The bone vector in model space at rest, then in the joint's frame.
    const end = (BONE_ENDS[bone] ?? []).map((e) => h[e]).find((e) => e !== undefined);
    if (end !== undefined) {
      v[0] = wt[3 * end] - wt[3 * j]; v[1] = wt[3 * end + 1] - wt[3 * j + 1]; v[2] = wt[3 * end + 2] - wt[3 * j + 2];
    } else if (bone === 'head') {
      const neckLen = p >= 0 ? Math.hypot(wt[3 * j] - wt[3 * p], wt[3 * j + 1] - wt[3 * p + 1], wt[3 * j + 2] - wt[3 * p + 2]) : 0.1;
      v[0] = 0; v[1] = Math.max(0.12, 1.6 * neckLen); v[2] = 0;
    } else if (bone.endsWith('Foot')) {
      v[0] = 0; v[1] = 0; v[2] = 0.12;
    } else {
      // A hand without fingers (or any other end-less bone) continues its parent's bone.
      const pj = p >= 0 ? p : j;
      v[0] = 0.4 * (wt[3 * j] - wt[3 * pj]); v[1] = 0.4 * (wt[3 * j + 1] - wt[3 * pj + 1]); v[2] = 0.4 * (wt[3 * j + 2] - wt[3 * pj + 2]);
    }
    let len = Math.hypot(v[0], v[1], v[2]);
    if (!(len > 1e-4)) { v[0] = 0; v[1] = 0.05; v[2] = 0; len = 0.05; }
    qConjugate(conj, 0, wr, 4 * j);
    qRotateVec3(out, 0, conj, 0, v, 0);
    layout.dir[3 * i] = out[0] / len; layout.dir[3 * i + 1] = out[1] / len; layout.dir[3 * i + 2] = out[2] / len;
    layout.length[i] = len;
    // Elbows and knees are hinges: flexion brings the forearm forward (+Z) and the shin back (-Z).
    const isElbow = bone === 'leftLowerArm' || bone === 'rightLowerArm';
    const isKnee = bone === 'leftLowerLeg' || bone === 'rightLowerLeg';
    if (layout.parentBody[i] < 0) layout.kind[i] = JOINT_ROOT;
    else if (isElbow || isKnee) {
      layout.kind[i] = JOINT_REVOLUTE;
      const fz = isElbow ? 1 : -1;
      // axis = bone direction (model, rest) x flexion direction, in the joint's rest frame.
      const dx = v[0] / len, dy = v[1] / len;
      v[0] = dy * fz; v[1] = -dx * fz; v[2] = 0;
      const al = Math.hypot(v[0], v[1], v[2]) || 1;
      v[0] /= al; v[1] /= al; v[2] /= al;
      qRotateVec3(out, 0, conj, 0, v, 0);
      layout.hinge[3 * i] = out[0]; layout.hinge[3 * i + 1] = out[1]; layout.hinge[3 * i + 2] = out[2];
    } else layout.kind[i] = JOINT_SPHERICAL;
    if (bone === 'chest' || (layout.chest < 0 && bone === 'upperChest')) layout.chest = i;
  }
  if (layout.chest < 0) layout.chest = layout.bodyOfJoint[h.spine ?? 0] ?? -1;
  return layout;
}
