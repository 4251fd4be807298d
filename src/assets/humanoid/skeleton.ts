/**
 * The built-in humanoid's skeleton: 36 joints on the canonical (VRM 1.0) bone names, a
 * T-pose facing +Z with Y up, in metres, the soles at y = 0. Every rest rotation is the
 * identity (the rest pose is offsets only), so a clip written as local rotations means the
 * same on this skeleton as on the reference humanoid (createReferenceHumanoid).
 */
import type { HumanoidBoneName } from '../../core/skeleton/index.ts';
import { createSkeletonDef, type JointSpec, type SkeletonDef } from '../../core/skeleton/index.ts';
import { computeLandmarks, resolveProportions, type Landmarks, type ProportionOptions, type V3 } from './proportions.ts';

/** Options for {@link createBuiltinSkeleton}: height, build and head ratio (see ProportionOptions). */
export type BuiltinSkeletonOptions = ProportionOptions;

/** A left-side (or middle) joint: its bone, its parent's bone and the landmark it sits on. */
type JointRow = readonly [HumanoidBoneName, HumanoidBoneName | null, keyof Landmarks];

const SPINE: readonly JointRow[] = [
  ['hips', null, 'hips'],
  ['spine', 'hips', 'spine'],
  ['chest', 'spine', 'chest'],
  ['upperChest', 'chest', 'upperChest'],
  ['neck', 'upperChest', 'neck'],
  ['head', 'neck', 'head'],
  ['leftEye', 'head', 'eye'],
];

const LEFT_LEG: readonly JointRow[] = [
  ['leftUpperLeg', 'hips', 'upperLeg'],
  ['leftLowerLeg', 'leftUpperLeg', 'lowerLeg'],
  ['leftFoot', 'leftLowerLeg', 'foot'],
  ['leftToes', 'leftFoot', 'toes'],
];

const LEFT_ARM: readonly JointRow[] = [
  ['leftShoulder', 'upperChest', 'shoulder'],
  ['leftUpperArm', 'leftShoulder', 'upperArm'],
  ['leftLowerArm', 'leftUpperArm', 'lowerArm'],
  ['leftHand', 'leftLowerArm', 'hand'],
];

const LEFT_FINGERS: readonly JointRow[] = [
  ['leftThumbProximal', 'leftHand', 'thumbProximal'],
  ['leftThumbDistal', 'leftThumbProximal', 'thumbDistal'],
  ['leftIndexProximal', 'leftHand', 'indexProximal'],
  ['leftIndexIntermediate', 'leftIndexProximal', 'indexIntermediate'],
  ['leftMiddleProximal', 'leftHand', 'middleProximal'],
  ['leftMiddleIntermediate', 'leftMiddleProximal', 'middleIntermediate'],
];

/**
 * The landmark each canonical bone of the built-in skeleton sits on, with its side:
 * `[bone, landmark, mirrored]`. The mesh builder reads joint positions through it.
 */
export const BUILTIN_JOINT_LANDMARKS: readonly (readonly [HumanoidBoneName, keyof Landmarks, boolean])[] = jointOrder();

function toRight(bone: HumanoidBoneName): HumanoidBoneName {
  return bone.replace(/^left/, 'right') as HumanoidBoneName;
}

/** The joint order: spine and eyes, legs, arms, fingers; each left side then its mirror. */
function jointOrder(): (readonly [HumanoidBoneName, keyof Landmarks, boolean])[] {
  const out: (readonly [HumanoidBoneName, keyof Landmarks, boolean])[] = [];
  const groups = [SPINE, LEFT_LEG, LEFT_ARM, LEFT_FINGERS];
  for (const group of groups) {
    for (const [bone, , mark] of group) out.push([bone, mark, false]);
    for (const [bone, , mark] of group) {
      if (bone.startsWith('left')) out.push([toRight(bone), mark, true]);
    }
  }
  return out;
}

/** Parent bone of every joint (left rows and their mirrors). */
const PARENT = new Map<HumanoidBoneName, HumanoidBoneName | null>();
for (const [bone, parent] of [...SPINE, ...LEFT_LEG, ...LEFT_ARM, ...LEFT_FINGERS]) {
  PARENT.set(bone, parent);
  if (bone.startsWith('left')) PARENT.set(toRight(bone), parent === null ? null : (parent.startsWith('left') ? toRight(parent) : parent));
}

/** The model-space rest position of a landmark on one side (mirrored: x negated). */
function landmarkOnSide(marks: Landmarks, mark: keyof Landmarks, mirrored: boolean): V3 {
  const p = marks[mark];
  return mirrored ? [-p[0], p[1], p[2]] : p;
}

/**
 * Builds the built-in humanoid skeleton (36 joints, identity rest rotations, soles at y = 0,
 * crown at `height`). Bind-time: allocates. Throws on out-of-range options.
 */
export function createBuiltinSkeleton(options: BuiltinSkeletonOptions = {}): SkeletonDef {
  const marks = computeLandmarks(resolveProportions(options));
  const world = new Map<HumanoidBoneName, V3>();
  const specs: JointSpec[] = [];
  for (const [bone, mark, mirrored] of BUILTIN_JOINT_LANDMARKS) {
    const p = landmarkOnSide(marks, mark, mirrored);
    world.set(bone, p);
    const parent = PARENT.get(bone) ?? null;
    const base = parent === null ? ([0, 0, 0] as const) : (world.get(parent) as V3);
    specs.push({ name: bone, parent, t: [p[0] - base[0], p[1] - base[1], p[2] - base[2]], bone });
  }
  return createSkeletonDef(specs);
}
