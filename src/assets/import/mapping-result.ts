/**
 * The last step of the bone mapping: is this a humanoid at all, what does it lack, how
 * sure is the mapping, and the result in joint names. A skeleton whose spine runs sideways
 * from its legs (a quadruped: the Fox) is not a humanoid: it maps no bones.
 */
import { diagnostic, type Diagnostic } from '../../core/diagnostics/index.ts';
import { HUMANOID_BONES, type HumanoidBoneName, type SkeletonDef } from '../../core/skeleton/index.ts';
import type { BoneIndices } from './body-frame.ts';
import type { Rig } from './rig.ts';
import { CORE_BONES, type HumanoidMapping, type MappingMethod } from './types.ts';

/** Largest angle between hips-to-head and feet-to-hips for a standing humanoid, degrees. */
const MAX_SPINE_TILT_DEG = 40;
const METHOD_WEIGHT: Readonly<Record<MappingMethod, number>> = { declared: 1, name: 1, topology: 0.8 };

function unitBetween(rig: Rig, a: number, b: number): [number, number, number] {
  const dx = rig.w[3 * b] - rig.w[3 * a], dy = rig.w[3 * b + 1] - rig.w[3 * a + 1], dz = rig.w[3 * b + 2] - rig.w[3 * a + 2];
  const l = Math.sqrt(dx * dx + dy * dy + dz * dz) || 1;
  return [dx / l, dy / l, dz / l];
}

/** Why the mapped shape is no humanoid's, or null when it is one. */
function notHumanoidReason(rig: Rig, b: BoneIndices): string | null {
  if (b.hips === undefined) return 'no joint holds both the legs and the spine (no hips)';
  const top = b.head ?? b.neck;
  if (top === undefined) return 'no head or neck was found above the hips';
  const feet = [b.leftFoot ?? b.leftLowerLeg, b.rightFoot ?? b.rightLowerLeg].filter((j): j is number => j !== undefined);
  if (feet.length === 0) {
    return b.leftUpperArm !== undefined && b.rightUpperArm !== undefined ? null : 'it has neither legs nor two arms';
  }
  const spine = unitBetween(rig, b.hips, top);
  const legs: [number, number, number] = [0, 0, 0];
  for (const f of feet) { const u = unitBetween(rig, b.hips, f); legs[0] += u[0]; legs[1] += u[1]; legs[2] += u[2]; }
  const l = Math.sqrt(legs[0] ** 2 + legs[1] ** 2 + legs[2] ** 2) || 1;
  const down: [number, number, number] = [legs[0] / l, legs[1] / l, legs[2] / l];
  const cos = -(spine[0] * down[0] + spine[1] * down[1] + spine[2] * down[2]);
  const angle = (Math.acos(Math.max(-1, Math.min(1, cos))) * 180) / Math.PI;
  if (angle > MAX_SPINE_TILT_DEG) return `its spine runs ${angle.toFixed(0)} degrees away from the line of its legs (a quadruped?)`;
  // Hands as low as the feet are front paws: a quadruped standing on four legs.
  const hips = b.hips;
  const height = (j: number): number => {
    let h = 0;
    for (let k = 0; k < 3; k++) h -= (rig.w[3 * j + k] - rig.w[3 * hips + k]) * down[k];
    return h;
  };
  const hands = [b.leftHand ?? b.leftLowerArm, b.rightHand ?? b.rightLowerArm].filter((j): j is number => j !== undefined);
  const footLevel = Math.min(...feet.map(height)), headLevel = height(top);
  if (hands.length > 0 && headLevel > footLevel) {
    const handLevel = Math.max(...hands.map(height));
    if ((handLevel - footLevel) / (headLevel - footLevel) < 0.2) return 'its arms reach down to its feet (front legs: a quadruped?)';
  }
  return null;
}

/** Capabilities a mapping lacks, in words. */
function lacksOf(b: BoneIndices): string[] {
  const out: string[] = [];
  const has = (bone: HumanoidBoneName): boolean => b[bone] !== undefined;
  for (const bone of ['hips', 'spine', 'chest', 'neck', 'head'] as const) if (!has(bone)) out.push(`no ${bone}`);
  const pair = (l: HumanoidBoneName, r: HumanoidBoneName, word: string, words: string): void => {
    if (!has(l) && !has(r)) out.push(`no ${words}`);
    else if (!has(l)) out.push(`no left ${word}`);
    else if (!has(r)) out.push(`no right ${word}`);
  };
  pair('leftUpperArm', 'rightUpperArm', 'arm', 'arms');
  pair('leftHand', 'rightHand', 'hand', 'hands');
  pair('leftUpperLeg', 'rightUpperLeg', 'leg', 'legs');
  pair('leftFoot', 'rightFoot', 'foot', 'feet');
  pair('leftShoulder', 'rightShoulder', 'shoulder', 'shoulders');
  pair('leftToes', 'rightToes', 'toe joint', 'toes');
  const fingers = HUMANOID_BONES.some((bone) => /(Thumb|Index|Middle|Ring|Little)/.test(bone) && has(bone));
  if (!fingers) out.push('no fingers');
  pair('leftEye', 'rightEye', 'eye', 'eyes');
  if (!has('jaw')) out.push('no jaw');
  return out;
}

/** The finished mapping in joint names (see {@link HumanoidMapping}). */
export function composeMapping(
  rig: Rig, bones: BoneIndices, method: Partial<Record<HumanoidBoneName, MappingMethod>>,
  diagnostics: Diagnostic[], rejected: number, hasDeclared: boolean,
): HumanoidMapping {
  const reason = hasDeclared ? null : notHumanoidReason(rig, bones);
  const names = rig.names;
  if (reason !== null) {
    diagnostics.push(diagnostic('import/not-humanoid', [], `Not a humanoid: ${reason}. The skeleton keeps its own joints and clips; no humanoid bones are mapped.`));
    const found = CORE_BONES.filter((b) => bones[b] !== undefined).length;
    return {
      bones: {}, method: {}, unmapped: [...names], missing: [...CORE_BONES],
      confidence: Math.round(Math.min(0.1, found / CORE_BONES.length / 10) * 1000) / 1000, isHumanoid: false, lacks: ['not a humanoid'], diagnostics,
    };
  }
  const out: Partial<Record<HumanoidBoneName, string>> = {};
  const outMethod: Partial<Record<HumanoidBoneName, MappingMethod>> = {};
  const mapped = new Set<number>();
  for (const bone of HUMANOID_BONES) {
    const j = bones[bone];
    if (j === undefined) continue;
    out[bone] = names[j];
    outMethod[bone] = method[bone] ?? 'topology';
    mapped.add(j);
  }
  const missing = CORE_BONES.filter((b) => bones[b] === undefined);
  let score = 0;
  for (const b of CORE_BONES) if (bones[b] !== undefined) score += METHOD_WEIGHT[method[b] ?? 'topology'];
  const confidence = Math.max(0, Math.min(1, score / CORE_BONES.length - 0.03 * rejected));
  if (missing.length > 0) {
    diagnostics.push(diagnostic('import/humanoid-incomplete', [], `Core humanoid bones not found: ${missing.join(', ')}.`));
  }
  return {
    bones: out, method: outMethod, unmapped: names.filter((_, j) => !mapped.has(j)), missing,
    confidence: Math.round(confidence * 1000) / 1000, isHumanoid: true, lacks: lacksOf(bones), diagnostics,
  };
}

/** The mapping as a SkeletonDef `humanoid` field: bone -> joint index (absent joints skipped). */
export function humanoidIndices(skeleton: SkeletonDef, mapping: HumanoidMapping): Partial<Record<HumanoidBoneName, number>> {
  const out: Partial<Record<HumanoidBoneName, number>> = {};
  for (const bone of HUMANOID_BONES) {
    const name = mapping.bones[bone];
    if (name === undefined) continue;
    const j = skeleton.jointNames.indexOf(name);
    if (j >= 0) out[bone] = j;
  }
  return out;
}
