/**
 * Name candidates for the bone mapping: for every canonical bone, the joints whose names
 * say they are it, best first (table priority, then nearest the root). A side missing from
 * a name is taken from the joint's rest position. A name shared by three or more joints in
 * one chain (CesiumMan's `leg_joint_L_1`..`_5`) says nothing about which is which and is
 * dropped, leaving those bones to the topology.
 */
import type { HumanoidBoneName } from '../../core/skeleton/index.ts';
import { estimateBodyFrame, type BoneIndices } from './body-frame.ts';
import { isPairedKind, parseBoneName, sidedBone, type BoneKind, type ParsedBoneName } from './bone-names.ts';
import { isAncestor, MAX_SHAPE_JOINTS, type Rig } from './rig.ts';

/** Finger kinds. */
export const FINGER_KINDS = ['thumb', 'index', 'middle', 'ring', 'little'] as const;
type FingerKind = (typeof FINGER_KINDS)[number];

/** Candidates by bone, plus finger and torso candidates kept apart for their own steps. */
export interface NameCandidates {
  readonly parsed: readonly ParsedBoneName[];
  /** Canonical bone -> joints, best first. */
  readonly bones: Map<HumanoidBoneName, number[]>;
  /** `${side}:${finger}` -> joints named as that finger (any segment), nearest the root first. */
  readonly fingers: Map<string, number[]>;
  /** The side each joint was given (from its name, else its position), or null. */
  readonly side: readonly ('left' | 'right' | null)[];
}

/** True when the joints (three or more) all lie on one ancestor chain. */
function oneChain(rig: Rig, joints: readonly number[]): boolean {
  if (joints.length < 3) return false;
  const byDepth = [...joints].sort((a, b) => rig.depth[a] - rig.depth[b]);
  for (let k = 1; k < byDepth.length; k++) if (!isAncestor(rig, byDepth[k - 1], byDepth[k])) return false;
  return true;
}

/** True when the subtree of j holds a joint named as a middle finger. */
function holdsMiddleFinger(rig: Rig, parsed: readonly ParsedBoneName[], j: number): boolean {
  const stack = [...rig.children[j]];
  while (stack.length > 0) {
    const v = stack.pop() as number;
    if (parsed[v].kind === 'middle') return true;
    for (const c of rig.children[v]) stack.push(c);
  }
  return false;
}

/** Builds the candidates. `shape` (a topology guess) gives the body frame for unnamed sides. */
export function buildNameCandidates(rig: Rig, shape: BoneIndices): NameCandidates {
  const parsed = rig.names.map(parseBoneName);
  const side: ('left' | 'right' | null)[] = parsed.map((p) => p.side);
  const hips = shape.hips;
  if (hips !== undefined && rig.n <= MAX_SHAPE_JOINTS) {
    const f = estimateBodyFrame(rig, shape);
    const u = f.up, fw = f.forward;
    const left = [u[1] * fw[2] - u[2] * fw[1], u[2] * fw[0] - u[0] * fw[2], u[0] * fw[1] - u[1] * fw[0]];
    for (let j = 0; j < rig.n; j++) {
      if (side[j] !== null || parsed[j].kind === null || !isPairedKind(parsed[j].kind as BoneKind)) continue;
      const d = (rig.w[3 * j] - rig.w[3 * hips]) * left[0] + (rig.w[3 * j + 1] - rig.w[3 * hips + 1]) * left[1] + (rig.w[3 * j + 2] - rig.w[3 * hips + 2]) * left[2];
      if (Math.abs(d) > 1e-3 * rig.size) side[j] = d > 0 ? 'left' : 'right';
    }
  }
  const bones = new Map<HumanoidBoneName, number[]>();
  const fingers = new Map<string, number[]>();
  const push = <K>(map: Map<K, number[]>, key: K, j: number): void => {
    const list = map.get(key);
    if (list) list.push(j); else map.set(key, [j]);
  };
  for (let j = 0; j < rig.n; j++) {
    const p = parsed[j];
    if (p.canonical) { push(bones, p.canonical, j); continue; }
    if (p.kind === null || p.torso !== null) continue; // torso names go through the torso step
    if ((FINGER_KINDS as readonly string[]).includes(p.kind)) {
      if (side[j]) push(fingers, `${side[j]}:${p.kind as FingerKind}`, j);
      continue;
    }
    if (!isPairedKind(p.kind)) { push(bones, p.kind as HumanoidBoneName, j); continue; }
    const s = side[j];
    if (s) push(bones, sidedBone(p.kind, s), j);
  }
  const depth = rig.depth;
  for (const [bone, list] of bones) {
    const nonCanonical = list.filter((j) => !parsed[j].canonical);
    if (oneChain(rig, nonCanonical)) {
      const keep = list.filter((j) => parsed[j].canonical);
      if (keep.length > 0) bones.set(bone, keep); else bones.delete(bone);
      continue;
    }
    const isHand = bone === 'leftHand' || bone === 'rightHand';
    const middle = isHand ? new Map(list.map((j) => [j, holdsMiddleFinger(rig, parsed, j)])) : null;
    list.sort((a, b) => (parsed[b].priority - parsed[a].priority)
      || (middle ? Number(middle.get(b)) - Number(middle.get(a)) : 0)
      || depth[a] - depth[b] || a - b);
  }
  for (const list of fingers.values()) list.sort((a, b) => depth[a] - depth[b] || a - b);
  return { parsed, bones, fingers, side };
}
